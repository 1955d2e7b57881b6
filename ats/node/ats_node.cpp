#include "ats_node.hpp"

#include "ifom/common/csv.hpp"
#include "ifom/common/log.hpp"
#include "ifom/common/operation_records.hpp"
#include "ifom/common/resistance.hpp"
#include "ifom/dds/process_faults.hpp"
#include "ifom/dds/step_loop.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace ifom::ats {
namespace {

ifom::msg::OperationMode to_msg(Mode mode) {
  switch (mode) {
  case Mode::inactive:
    return ifom::msg::OPERATION_MODE_INACTIVE;
  case Mode::svom:
    return ifom::msg::OPERATION_MODE_SVOM;
  case Mode::ifom:
    return ifom::msg::OPERATION_MODE_IFOM;
  }
  return ifom::msg::OPERATION_MODE_INACTIVE;
}

ifom::msg::EventKind to_msg(Notice::Kind kind) {
  switch (kind) {
  case Notice::Kind::log:
    return ifom::msg::EVENT_KIND_LOG;
  case Notice::Kind::departure:
    return ifom::msg::EVENT_KIND_DEPARTURE;
  case Notice::Kind::arrival:
    return ifom::msg::EVENT_KIND_ARRIVAL;
  case Notice::Kind::mode_decision:
    return ifom::msg::EVENT_KIND_MODE_DECISION;
  case Notice::Kind::forecast_rejected:
    return ifom::msg::EVENT_KIND_FORECAST_REJECTED;
  }
  return ifom::msg::EVENT_KIND_LOG;
}

PlannedRouteState to_planned(ifom::msg::RouteState state) {
  switch (state) {
  case ifom::msg::ROUTE_STATE_REQUESTED:
    return PlannedRouteState::requested;
  case ifom::msg::ROUTE_STATE_SET_AND_LOCKED:
    return PlannedRouteState::set_and_locked;
  case ifom::msg::ROUTE_STATE_REFUSED:
    return PlannedRouteState::refused;
  case ifom::msg::ROUTE_STATE_RELEASED:
    return PlannedRouteState::released;
  }
  return PlannedRouteState::refused;
}

Forecast from_msg(const ifom::msg::PassengerFlowForecast &sample) {
  Forecast forecast;
  forecast.direction = sample.direction() == ifom::msg::DIRECTION_UP ? "up" : "down";
  forecast.sequence = sample.sequence_number();
  forecast.kp = sample.kp();
  forecast.issued_time_s = sample.issued_time_s();
  forecast.valid_from_s = sample.valid_from_s();
  forecast.valid_until_s = sample.valid_until_s();
  forecast.issuer = sample.issuer().to_string();
  return forecast;
}

std::vector<RouteAnswer> to_answers(const std::vector<ifom::msg::RouteStatus> &statuses) {
  std::vector<RouteAnswer> answers;
  for (const auto &status : statuses) {
    answers.push_back({status.route_id().to_string(), status.vehicle_id().to_string(),
                       to_planned(status.state()), status.step()});
  }
  return answers;
}

} // namespace

AtsNode::AtsNode(const dds::NodeOptions &options, const config::Scenario &scenario,
                 const std::string &participant_name)
    : options_(options), scenario_(scenario), core_(scenario),
      participant_(participant_name, options.domain_id, options.qos_file),
      reporter_(participant_, scenario.period_s, scenario.final_step()),
      command_writer_(participant_, dds::kTopicOperationCommand, dds::QosKind::durable_state,
                      dds::vehicle_ids(scenario)),
      // With supervision the ATS is in the lock-step (the VOBCs and the OC wait for its
      // markers), so it never falls behind by a writer's history and never skips a step;
      // without, nothing waits for it and it only describes (FleetStates' observer).
      fleet_(participant_, signal_, dds::vehicle_ids(scenario), !core_.supervises(),
             dds::kTopicCycleState),
      forecast_reader_(participant_, dds::kTopicForecast, dds::QosKind::durable_state,
                       [this](const ifom::msg::PassengerFlowForecast &sample) {
                         std::lock_guard lock(forecasts_mutex_);
                         arrived_.push_back(sample);
                       }),
      statuses_(signal_),
      injected_(options.resume ? std::nullopt : dds::injected_fault(scenario, participant_name)) {
  if (!options.journal_file.empty()) {
    journal_ = std::make_unique<dds::Journal>(options.journal_file, options.resume);
  }
  if (!core_.supervises()) {
    log::info("no supervision parameters in the scenario: no mode decisions");
    if (!scenario.line.routes.empty()) {
      log::warn("no supervision parameters: no route setting either; a vehicle stops before "
                "the first switch on its way (the OC's movement authority)");
    }
    return;
  }
  capacity_writer_ = std::make_unique<dds::Writer<ifom::msg::CapacityStatusPubSubType>>(
      participant_, dds::kTopicCapacity, dds::QosKind::durable_state);
  if (core_.sets_routes()) {
    request_writer_ = std::make_unique<dds::Writer<ifom::msg::RouteRequestPubSubType>>(
        participant_, dds::kTopicRouteRequest, dds::QosKind::step_data);
    status_reader_ = std::make_unique<dds::Reader<ifom::msg::RouteStatusPubSubType>>(
        participant_, dds::kTopicRouteStatus, dds::QosKind::step_data,
        [this](const ifom::msg::RouteStatus &sample) {
          statuses_.put(sample, sample.route_id() == dds::kCycleCompleteId, sample.step());
        });
  }
  if (!options.output_dir.empty()) {
    std::filesystem::create_directories(options.output_dir);
    capacity_csv_.open(options.output_dir / "capacity.csv");
    decisions_csv_.open(options.output_dir / "decisions.csv");
    orders_csv_.open(options.output_dir / "orders.csv");
    if (!capacity_csv_ || !decisions_csv_ || !orders_csv_) {
      throw std::runtime_error("cannot write in " + options.output_dir.string());
    }
    capacity_csv_ << csv::header(records::kCapacityColumns) << '\n';
    decisions_csv_ << csv::header(records::kDecisionColumns) << '\n';
    orders_csv_ << csv::header(records::kOrderColumns) << '\n';
    if (core_.carries_passengers()) {
      stops_csv_.open(options.output_dir / "stops.csv");
      if (!stops_csv_) {
        throw std::runtime_error("cannot write in " + options.output_dir.string());
      }
      stops_csv_ << csv::header(records::kStopColumns) << '\n';
    }
  }
}

AtsNode::~AtsNode() {
  participant_.close();
}

std::vector<ifom::msg::PassengerFlowForecast> AtsNode::take_forecasts() {
  std::vector<ifom::msg::PassengerFlowForecast> arrived;
  {
    std::lock_guard lock(forecasts_mutex_);
    arrived.swap(arrived_);
  }
  std::erase_if(arrived, [this](const ifom::msg::PassengerFlowForecast &sample) {
    const auto found = std::find(replayed_forecasts_.begin(), replayed_forecasts_.end(), sample);
    if (found == replayed_forecasts_.end()) {
      return false;
    }
    replayed_forecasts_.erase(found);
    return true;
  });
  return arrived;
}

std::optional<int> AtsNode::take_route_answers(std::uint32_t step,
                                               std::vector<ifom::msg::RouteStatus> &answers) {
  answers.clear();
  const auto oc_step = core_.route_answers_needed(step);
  if (!oc_step) {
    return std::nullopt;
  }
  const double timeout_s = dds::input_timeout_s(options_, step, dds::NodeRole::observer);
  if (const auto exit = reporter_.settle(
          statuses_.wait_complete(*oc_step, std::chrono::duration<double>(timeout_s)), step,
          "no route answers of step " + std::to_string(*oc_step) + " from oc within " +
              std::to_string(timeout_s) + " s")) {
    return exit;
  }
  for (auto &status : statuses_.take_effective(step)) {
    if (!answers_through_ || status.effective_step() > *answers_through_) {
      answers.push_back(std::move(status));
    }
  }
  return std::nullopt;
}

void AtsNode::publish(const OperationOrder &order, bool publishing) {
  if (orders_csv_.is_open()) {
    orders_csv_ << order_row(order, scenario_.period_s) << '\n';
    orders_csv_.flush();
  }
  if (!publishing) {
    return;
  }
  ifom::msg::OperationCommand command;
  command.vehicle_id(order.vehicle_id);
  command.revision(order.revision);
  command.issued_step(order.issued_step);
  command.effective_step(order.effective_step);
  command.mode(to_msg(order.mode));
  command.profile(order.profile == config::DrivingProfile::speed_curve
                      ? ifom::msg::DRIVING_PROFILE_SPEED_CURVE
                      : ifom::msg::DRIVING_PROFILE_ATO);
  command.formation_id(order.formation_id);
  command.position_in_formation(order.position_in_formation);
  command.formation_size(order.formation_size);
  command.vehicle_ahead_id(order.vehicle_ahead_id);
  command.formation_rear_id(order.formation_rear_id);
  command.standstill_distance_m(order.standstill_distance_m);
  command.time_gap_s(order.time_gap_s);
  command.destination_station(order.destination_station);
  command.departure_time_s(order.departure_time_s);
  // 0: the scenario's load, unchanged (docs/topics.md)
  command.mass_kg(order.load_kg ? vehicle::loaded_mass_kg(
                                      scenario_.vehicle(order.vehicle_id).params, *order.load_kg)
                                : 0.0);
  command_writer_.write(command);
  log::info(describe(order));
}

void AtsNode::publish(std::uint32_t step, const AtsStepOutput &out, bool publishing) {
  const double now_s = static_cast<double>(step) * scenario_.period_s;
  for (const CapacityRecord &r : out.capacity) {
    if (capacity_csv_.is_open()) {
      capacity_csv_ << capacity_row(r) << '\n';
    }
    if (!publishing) {
      continue;
    }
    ifom::msg::CapacityStatus status;
    status.direction(r.direction == Direction::up ? ifom::msg::DIRECTION_UP
                                                  : ifom::msg::DIRECTION_DOWN);
    status.step(step);
    status.sim_time_s(now_s);
    status.kc(r.kc);
    status.kp(r.kp.value_or(-1.0)); // -1: no forecast in force (docs/topics.md)
    status.kq(r.kq);
    status.vehicles_in_service(static_cast<std::uint16_t>(r.fleet.vehicles_in_service));
    status.formations(static_cast<std::uint16_t>(r.fleet.formations));
    status.capacity_pax_per_h(r.capacity_pph);
    capacity_writer_->write(status);
  }
  for (const OperationOrder &order : out.orders) {
    publish(order, publishing);
  }
  for (const StopRow &row : out.stops) {
    if (stops_csv_.is_open()) {
      stops_csv_ << stop_row(row) << '\n';
    }
  }
  if (!out.stops.empty() && stops_csv_.is_open()) {
    stops_csv_.flush();
  }
  for (const DecisionRow &row : out.decisions) {
    if (decisions_csv_.is_open()) {
      decisions_csv_ << decision_row(row) << '\n';
    }
  }
  if (!out.capacity.empty()) {
    capacity_csv_.flush();
    decisions_csv_.flush();
  }
  if (!publishing) {
    return;
  }
  for (const Notice &notice : out.notices) {
    const bool warning = notice.severity == Notice::Severity::warning;
    const std::string line =
        notice.kind == Notice::Kind::mode_decision ? "mode decision: " + notice.text : notice.text;
    if (warning) {
      log::warn(line);
    } else {
      log::info(line);
    }
    reporter_.event(to_msg(notice.kind),
                    warning ? ifom::msg::EVENT_SEVERITY_WARNING : ifom::msg::EVENT_SEVERITY_INFO,
                    step, notice.vehicle_id, notice.text);
  }
  for (const PlannedRequest &r : out.route_requests) {
    ifom::msg::RouteRequest request;
    request.route_id(r.route_id);
    request.request_step(step);
    request.vehicle_id(r.vehicle_id);
    request.action(ifom::msg::ROUTE_ACTION_SET);
    request.from_track(r.from_track);
    request.to_track(r.to_track);
    request_writer_->write(request);
    log::info("route request ", r.route_id, " for ", r.vehicle_id);
  }
  if (out.cycle_step) {
    if (request_writer_) {
      ifom::msg::RouteRequest marker;
      marker.route_id(dds::kCycleCompleteId);
      marker.request_step(step);
      request_writer_->write(marker);
    }
    // Every order of this cycle step has been written (docs/design.md).
    ifom::msg::OperationCommand marker;
    marker.vehicle_id(dds::kOrdersCompleteId);
    marker.issued_step(step);
    marker.effective_step(step + core_.command_lead_steps());
    command_writer_.write_to_every_vehicle(marker);
  }
}

void AtsNode::run_cycle(std::uint32_t step, const std::vector<ifom::msg::VehicleState> &states,
                        const std::vector<ifom::msg::PassengerFlowForecast> &forecasts,
                        const std::vector<ifom::msg::RouteStatus> &answers, bool publishing) {
  log::set_sim_time(static_cast<double>(step) * scenario_.period_s);
  std::vector<FleetVehicle> fleet;
  for (const auto &state : states) {
    fleet.push_back({state.vehicle_id().to_string(), state.track_id().to_string(),
                     state.position_m(), state.speed_mps(), state.length_m(),
                     state.commands_lost()});
  }
  std::vector<Forecast> taken;
  for (const auto &sample : forecasts) {
    taken.push_back(from_msg(sample));
  }
  publish(step, core_.step(step, fleet, taken, to_answers(answers)), publishing);
}

std::uint32_t AtsNode::resume_from_journal() {
  const std::uint32_t next = dds::Journal::replay(
      options_.journal_file, core_.grid_steps(),
      [this](std::uint32_t step, dds::CycleRecord &record) {
        const auto states = record.take<ifom::msg::VehicleStatePubSubType>();
        const auto forecasts = record.take<ifom::msg::PassengerFlowForecastPubSubType>();
        const auto answers = record.take<ifom::msg::RouteStatusPubSubType>();
        if (core_.route_answers_needed(step)) {
          answers_through_ = step;
        }
        replayed_forecasts_.insert(replayed_forecasts_.end(), forecasts.begin(), forecasts.end());
        run_cycle(step, states, forecasts, answers, false);
      });
  log::warn("resumed from ", options_.journal_file.string(), ": ", next / core_.grid_steps(),
            " cycle(s) computed again; the run goes on at step ", next);
  return next;
}

int AtsNode::run() {
  for (const auto &order : core_.orders()) {
    publish(order, !options_.resume);
  }
  const std::uint32_t final_step = scenario_.final_step();
  std::vector<ifom::msg::VehicleState> states;
  std::vector<ifom::msg::RouteStatus> answers;
  const std::uint32_t first_step = options_.resume ? resume_from_journal() : 0;
  // On the OC's cycle grid 0, N, 2N, ...: the plants write the states the wayside reads
  // at those steps only (kTopicCycleState); the ATS's cycle is a whole multiple of N
  // (the scenario loader checks it), so its cycle steps are grid steps.
  for (std::uint32_t step = first_step; step <= final_step; step += core_.grid_steps()) {
    if (injected_ && step >= injected_->step) { // at the first grid step at or after it
      return dds::carry_out(*injected_, reporter_, &command_writer_, capacity_writer_.get(),
                            request_writer_.get());
    }
    const double timeout_s = dds::input_timeout_s(options_, step, dds::NodeRole::observer);
    if (const auto exit = fleet_.wait_or_fail(step, timeout_s, reporter_, states)) {
      return *exit;
    }
    if (const auto exit = take_route_answers(step, answers)) {
      return *exit;
    }
    auto forecasts = take_forecasts();
    run_cycle(step, states, forecasts, answers, true);
    if (journal_) {
      dds::CycleRecord record;
      record.put<ifom::msg::VehicleStatePubSubType>(states);
      record.put<ifom::msg::PassengerFlowForecastPubSubType>(forecasts);
      record.put<ifom::msg::RouteStatusPubSubType>(answers);
      journal_->append(step, record);
    }
    reporter_.running(step);
  }
  if (core_.carries_passengers() && !options_.output_dir.empty()) {
    std::ofstream platforms(options_.output_dir / "platforms.csv");
    platforms << csv::header(records::kPlatformColumns) << '\n';
    for (const std::string &row : core_.platform_rows()) {
      platforms << row << '\n';
    }
    if (!platforms) {
      return reporter_.fail(final_step,
                            "cannot write " + (options_.output_dir / "platforms.csv").string());
    }
  }
  return dds::finish_run(reporter_, final_step, &command_writer_, request_writer_.get());
}

} // namespace ifom::ats
