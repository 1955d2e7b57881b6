#include "ats_node.hpp"

#include "ifom/common/csv.hpp"
#include "ifom/common/log.hpp"
#include "ifom/common/operation_records.hpp"
#include "ifom/dds/step_loop.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace ifom::ats {
namespace {

// A leaving member stops at the first station beyond its comfortable stopping distance
// plus this margin [m].
constexpr double kLeaverStopMargin_m = 30.0;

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

} // namespace

AtsNode::AtsNode(const dds::NodeOptions &options, const config::Scenario &scenario,
                 const std::string &participant_name)
    : options_(options), scenario_(scenario),
      participant_(participant_name, options.domain_id, options.qos_file),
      reporter_(participant_, scenario.period_s, scenario.final_step()),
      command_writer_(participant_, dds::kTopicOperationCommand, dds::QosKind::durable_state),
      // With supervision the ATS is in the lock-step (the VOBCs and the OC wait for its
      // markers), so it never falls behind by a writer's history and never skips a step;
      // without, nothing waits for it and it only describes (FleetStates' observer).
      fleet_(participant_, signal_, dds::vehicle_ids(scenario), !scenario.supervision,
             dds::kTopicCycleState),
      describer_(scenario.line), forecasts_(forecast_limits(scenario)),
      forecast_reader_(participant_, dds::kTopicForecast, dds::QosKind::durable_state,
                       [this](const ifom::msg::PassengerFlowForecast &sample) {
                         std::lock_guard lock(forecasts_mutex_);
                         arrived_.push_back(sample);
                       }),
      orders_(initial_orders(scenario)), oc_cycle_steps_(scenario.interlocking_cycle_steps()),
      statuses_(signal_) {
  if (!scenario.supervision) {
    log::info("no supervision parameters in the scenario: no mode decisions");
    if (!scenario.line.routes.empty()) {
      log::warn("no supervision parameters: no route setting either; a vehicle stops before "
                "the first switch on its way (the OC's movement authority)");
    }
    return;
  }
  planner_ = std::make_unique<CapacityPlanner>(*scenario.supervision,
                                               static_cast<int>(scenario.vehicles.size()));
  regrouper_ = std::make_unique<Regrouper>(scenario, scenario.controller.stopping_deceleration_mps2,
                                           kLeaverStopMargin_m);
  command_lead_steps_ = static_cast<std::uint32_t>(
      std::llround(scenario.supervision->command_lead_s / scenario.period_s));
  evaluation_steps_ = static_cast<std::uint32_t>(
      std::llround(scenario.supervision->evaluation_interval_s / scenario.period_s));
  cycle_steps_ = scenario.ats_cycle_steps();
  capacity_writer_ = std::make_unique<dds::Writer<ifom::msg::CapacityStatusPubSubType>>(
      participant_, dds::kTopicCapacity, dds::QosKind::durable_state);
  if (!scenario.line.routes.empty()) {
    routes_ = std::make_unique<RoutePlanner>(scenario.line,
                                             scenario.supervision->route_request_distance_m,
                                             scenario.supervision->route_retry_s);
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
  }
}

namespace {

const char *adjustment_name(Adjustment adjustment) {
  switch (adjustment) {
  case Adjustment::keep:
    return "keep";
  case Adjustment::add_vehicles:
    return "add";
  case Adjustment::withdraw_vehicles:
    return "withdraw";
  case Adjustment::hold:
    return "hold";
  }
  return "keep";
}

std::string optional_number(const std::optional<double> &value) {
  return value ? std::to_string(*value) : std::string();
}

} // namespace

void AtsNode::judge_capacity(std::uint32_t step,
                             const std::vector<ifom::msg::VehicleState> &states) {
  const double now_s = static_cast<double>(step) * scenario_.period_s;
  const auto judgment = planner_->update(now_s, forecasts_, fleet_in_service(scenario_, orders_));
  for (const CapacityRecord &r : judgment.capacity) {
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
    if (capacity_csv_.is_open()) {
      capacity_csv_ << now_s << ',' << direction_name(r.direction) << ',' << optional_number(r.kp)
                    << ',' << r.kc << ',' << r.kq << ',' << r.fleet.vehicles_in_service << ','
                    << r.fleet.formations << ',' << r.capacity_pph << ','
                    << optional_number(r.demand_pph) << '\n';
    }
  }
  std::map<std::string, VehicleView> views;
  for (const auto &state : states) {
    views[state.vehicle_id().to_string()] = {state.position_m(), state.speed_mps(),
                                             state.length_m(), state.track_id().to_string()};
  }
  const std::uint32_t effective_step = step + command_lead_steps_;
  for (const DecisionRecord &d : judgment.decisions) {
    const bool adjustment = d.decision.adjustment == Adjustment::add_vehicles ||
                            d.decision.adjustment == Adjustment::withdraw_vehicles;
    std::string text = d.decision.reason;
    std::string carried_out;
    if (adjustment) {
      const RegroupResult r = regrouper_->regroup(d.decision.vehicle_change, orders_, views, step,
                                                  effective_step, d.direction);
      for (const OperationOrder &order : r.changed) {
        publish(order);
      }
      carried_out = std::to_string(r.done);
      if (r.done == 0) {
        planner_->not_carried_out(d.direction);
      }
      for (const std::string &note : r.notes) {
        text += "; " + note;
      }
    }
    log::info("mode decision: " + text);
    reporter_.event(ifom::msg::EVENT_KIND_MODE_DECISION, ifom::msg::EVENT_SEVERITY_INFO, step, "",
                    text);
    if (decisions_csv_.is_open()) {
      decisions_csv_ << now_s << ',' << direction_name(d.direction) << ','
                     << (d.has_forecast ? adjustment_name(d.decision.adjustment) : "no_forecast")
                     << ',' << d.decision.vehicle_change << ','
                     << (d.has_forecast ? std::to_string(d.decision.kp) : std::string()) << ','
                     << d.decision.kc << ',' << carried_out << ',' << csv::quoted(text) << '\n';
    }
  }
  const RegroupResult parked = regrouper_->park(orders_, views, step, effective_step);
  for (const OperationOrder &order : parked.changed) {
    publish(order);
  }
  for (const std::string &note : parked.notes) {
    log::info(note);
    reporter_.event(ifom::msg::EVENT_KIND_LOG, ifom::msg::EVENT_SEVERITY_INFO, step, "", note);
  }
  capacity_csv_.flush();
  decisions_csv_.flush();
}

void AtsNode::take_forecasts(std::uint32_t step) {
  std::vector<ifom::msg::PassengerFlowForecast> arrived;
  {
    std::lock_guard lock(forecasts_mutex_);
    arrived.swap(arrived_);
  }
  const double now_s = static_cast<double>(step) * scenario_.period_s;
  for (const auto &sample : arrived) {
    Forecast forecast;
    forecast.direction = sample.direction() == ifom::msg::DIRECTION_UP ? "up" : "down";
    forecast.sequence = sample.sequence_number();
    forecast.kp = sample.kp();
    forecast.issued_time_s = sample.issued_time_s();
    forecast.valid_from_s = sample.valid_from_s();
    forecast.valid_until_s = sample.valid_until_s();
    forecast.issuer = sample.issuer().to_string();
    const Arrival arrival = on_arrival(forecast, now_s);
    forecast = arrival.forecast;
    std::ostringstream text;
    text << "forecast " << forecast.direction << " Kp " << forecast.kp << " from "
         << forecast.issuer << " (sequence " << forecast.sequence << ", valid "
         << forecast.valid_from_s << "-" << forecast.valid_until_s << " s)";
    const std::string problem = forecasts_.offer(forecast, now_s);
    if (problem.empty()) {
      text << " accepted";
      if (!arrival.clamped.empty()) {
        text << " (" << arrival.clamped << ")";
      }
      log::info(text.str());
      reporter_.event(ifom::msg::EVENT_KIND_LOG, ifom::msg::EVENT_SEVERITY_INFO, step, "",
                      text.str());
    } else {
      text << " refused: " << problem << "; the last good one stays in force";
      log::warn(text.str());
      reporter_.event(ifom::msg::EVENT_KIND_FORECAST_REJECTED, ifom::msg::EVENT_SEVERITY_WARNING,
                      step, "", text.str());
    }
  }
}

namespace {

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

} // namespace

std::optional<int> AtsNode::wait_route_statuses(std::uint32_t step) {
  if (step < oc_cycle_steps_) {
    return std::nullopt; // no OC output holds yet
  }
  // The OC's last cycle whose outputs hold by `step`: its step + one cycle <= step.
  const std::uint32_t oc_step =
      (step - oc_cycle_steps_) - (step - oc_cycle_steps_) % oc_cycle_steps_;
  const double timeout_s = dds::input_timeout_s(options_, step, dds::NodeRole::observer);
  return reporter_.settle(
      statuses_.wait_complete(oc_step, std::chrono::duration<double>(timeout_s)), step,
      "no route answers of step " + std::to_string(oc_step) + " from oc within " +
          std::to_string(timeout_s) + " s");
}

void AtsNode::set_routes(std::uint32_t step, const std::vector<ifom::msg::VehicleState> &states) {
  for (const auto &status : statuses_.take_effective(step)) {
    // The OC's step, not the arrival: the retry times do not depend on the delivery.
    routes_->on_status(status.route_id().to_string(), status.vehicle_id().to_string(),
                       to_planned(status.state()),
                       static_cast<double>(status.step()) * scenario_.period_s);
  }
  std::vector<PlannedVehicle> vehicles;
  for (const auto &state : states) {
    const std::string id = state.vehicle_id().to_string();
    const auto order = std::find_if(orders_.begin(), orders_.end(),
                                    [&](const OperationOrder &o) { return o.vehicle_id == id; });
    PlannedVehicle v;
    v.id = id;
    v.track_id = state.track_id().to_string();
    v.front_m = state.position_m();
    v.speed_mps = state.speed_mps();
    v.moving_on = order != orders_.end() && order->mode != Mode::inactive;
    if (v.moving_on) {
      v.destination_track = scenario_.line.main_track_id;
      for (const auto &point : scenario_.line.stabling_points) {
        if (point.id == order->destination_station) {
          v.destination_track = point.track_id;
        }
      }
      v.destination_m = destination_stopping_point_m(scenario_.line, order->destination_station)
                            .value_or(scenario_.line.length_m);
    }
    vehicles.push_back(v);
  }
  const double now_s = static_cast<double>(step) * scenario_.period_s;
  for (const PlannedRequest &r : routes_->step(now_s, vehicles)) {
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
  ifom::msg::RouteRequest marker;
  marker.route_id(dds::kCycleCompleteId);
  marker.request_step(step);
  request_writer_->write(marker);
  for (const std::string &note : routes_->notes()) {
    log::warn(note);
    reporter_.event(ifom::msg::EVENT_KIND_LOG, ifom::msg::EVENT_SEVERITY_WARNING, step, "", note);
  }
}

AtsNode::~AtsNode() {
  participant_.close();
}

void AtsNode::publish_orders_complete(std::uint32_t step) {
  ifom::msg::OperationCommand marker;
  marker.vehicle_id(dds::kOrdersCompleteId);
  marker.issued_step(step);
  marker.effective_step(step + command_lead_steps_);
  command_writer_.write(marker);
}

void AtsNode::publish(const OperationOrder &order) {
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
  command_writer_.write(command);
  if (orders_csv_.is_open()) {
    orders_csv_ << static_cast<double>(order.effective_step) * scenario_.period_s << ','
                << order.vehicle_id << ',' << order.revision << ','
                << (order.mode == Mode::ifom   ? "ifom"
                    : order.mode == Mode::svom ? "svom"
                                               : "inactive")
                << ',' << order.formation_id << ',' << static_cast<int>(order.position_in_formation)
                << ',' << order.vehicle_ahead_id << ',' << order.destination_station << '\n';
    orders_csv_.flush();
  }
  const std::string mode = order.mode == Mode::ifom
                               ? "IFOM in " + order.formation_id + " (place " +
                                     std::to_string(order.position_in_formation) + " of " +
                                     std::to_string(order.formation_size) + ")"
                               : "SVOM";
  log::info("operation command for " + order.vehicle_id + ": revision " +
            std::to_string(order.revision) + ", " + mode + " to " + order.destination_station +
            ", departure " + std::to_string(order.departure_time_s) + " s");
}

int AtsNode::run() {
  for (const auto &order : orders_) {
    publish(order);
  }
  const std::uint32_t final_step = scenario_.final_step();
  std::vector<ifom::msg::VehicleState> states;
  // On the OC's cycle grid 0, N, 2N, ...: the plants write the states the wayside reads
  // at those steps only (kTopicCycleState); the ATS's cycle is a whole multiple of N
  // (the scenario loader checks it), so its cycle steps are grid steps.
  for (std::uint32_t step = 0; step <= final_step; step += oc_cycle_steps_) {
    const double timeout_s = dds::input_timeout_s(options_, step, dds::NodeRole::observer);
    if (const auto exit = fleet_.wait_or_fail(step, timeout_s, reporter_, states)) {
      return *exit;
    }
    log::set_sim_time(static_cast<double>(step) * scenario_.period_s);
    if (step % cycle_steps_ == 0) {
      take_forecasts(step);
    }
    if (planner_ && step % cycle_steps_ == 0) {
      if (step % evaluation_steps_ == 0) {
        judge_capacity(step, states);
      }
      if (routes_) {
        if (const auto exit = wait_route_statuses(step)) {
          return *exit;
        }
        set_routes(step, states);
      }
      publish_orders_complete(step);
    }
    for (const auto &state : states) {
      for (const auto &seen : describer_.update(state.vehicle_id().to_string(), step,
                                                state.position_m(), state.speed_mps())) {
        std::ostringstream text;
        const bool arrival = seen.kind == DescriberEvent::Kind::arrival;
        text << seen.vehicle_id << (arrival ? " arrived at " : " departed from ")
             << seen.station_id;
        if (arrival) {
          text << " (front " << seen.stopping_error_m << " m from the stopping point)";
        }
        log::info(text.str());
        reporter_.event(arrival ? ifom::msg::EVENT_KIND_ARRIVAL : ifom::msg::EVENT_KIND_DEPARTURE,
                        ifom::msg::EVENT_SEVERITY_INFO, step, seen.vehicle_id, text.str());
      }
    }
    reporter_.running(step);
  }
  return dds::finish_run(reporter_, final_step, &command_writer_, request_writer_.get());
}

} // namespace ifom::ats
