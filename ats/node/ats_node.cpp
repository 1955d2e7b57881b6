#include "ats_node.hpp"

#include "ifom/common/log.hpp"

#include <sstream>

namespace ifom::ats {
namespace {

constexpr std::chrono::milliseconds kAckTimeout{5000};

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
      fleet_(participant_, signal_, dds::vehicle_ids(scenario), true), describer_(scenario.line),
      forecast_reader_(participant_, dds::kTopicForecast, dds::QosKind::durable_state,
                       [this](const ifom::msg::PassengerFlowForecast &sample) {
                         std::lock_guard lock(forecasts_mutex_);
                         arrived_.push_back(sample);
                       }) {}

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
    if (forecast.issued_time_s < 0.0) { // "now" (ifom_forecast without --at)
      const double validity_s = forecast.valid_until_s - forecast.valid_from_s;
      forecast.issued_time_s = now_s;
      forecast.valid_from_s = now_s;
      forecast.valid_until_s = now_s + validity_s;
    }
    std::ostringstream text;
    text << "forecast " << forecast.direction << " Kp " << forecast.kp << " from "
         << forecast.issuer << " (sequence " << forecast.sequence << ", valid "
         << forecast.valid_from_s << "-" << forecast.valid_until_s << " s)";
    const std::string problem = forecasts_.offer(forecast);
    if (problem.empty()) {
      text << " accepted; mode decisions from forecasts are not built yet";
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

AtsNode::~AtsNode() {
  participant_.close();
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
  for (const auto &order : initial_orders(scenario_)) {
    publish(order);
  }
  const std::uint32_t final_step = scenario_.final_step();
  std::vector<ifom::msg::VehicleState> states;
  for (std::uint32_t step = 0; step <= final_step; ++step) {
    const double timeout_s = dds::input_timeout_s(options_, step, dds::NodeRole::observer);
    if (const auto exit = fleet_.wait_or_fail(step, timeout_s, reporter_, states)) {
      return *exit;
    }
    log::set_sim_time(static_cast<double>(step) * scenario_.period_s);
    take_forecasts(step);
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
  reporter_.finished(final_step);
  command_writer_.wait_for_acknowledgments(kAckTimeout);
  reporter_.flush();
  return dds::exit_ok;
}

} // namespace ifom::ats
