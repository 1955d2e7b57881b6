#include "vobc_node.hpp"

#include "ifom/common/log.hpp"

#include <sstream>

namespace ifom::vobc {
namespace {

constexpr std::chrono::milliseconds kAckTimeout{5000};

ifom::msg::ControlSource to_msg(ControlSource source) {
  switch (source) {
  case ControlSource::none:
    return ifom::msg::CONTROL_SOURCE_NONE;
  case ControlSource::speed_curve:
    return ifom::msg::CONTROL_SOURCE_SPEED_CURVE;
  case ControlSource::ato:
    return ifom::msg::CONTROL_SOURCE_ATO;
  case ControlSource::station_stop:
    return ifom::msg::CONTROL_SOURCE_STATION_STOP;
  case ControlSource::dwell:
    return ifom::msg::CONTROL_SOURCE_DWELL;
  case ControlSource::formation:
    return ifom::msg::CONTROL_SOURCE_FORMATION;
  case ControlSource::protection:
    return ifom::msg::CONTROL_SOURCE_PROTECTION;
  }
  return ifom::msg::CONTROL_SOURCE_NONE;
}

OperationCommand from_msg(const ifom::msg::OperationCommand &in) {
  OperationCommand out;
  out.revision = in.revision();
  switch (in.mode()) {
  case ifom::msg::OPERATION_MODE_INACTIVE:
    out.mode = OperationMode::inactive;
    break;
  case ifom::msg::OPERATION_MODE_SVOM:
    out.mode = OperationMode::svom;
    break;
  case ifom::msg::OPERATION_MODE_IFOM:
    out.mode = OperationMode::ifom;
    break;
  }
  out.profile = in.profile() == ifom::msg::DRIVING_PROFILE_SPEED_CURVE
                    ? config::DrivingProfile::speed_curve
                    : config::DrivingProfile::ato;
  out.destination_station = in.destination_station().to_string();
  out.departure_time_s = in.departure_time_s();
  out.formation_id = in.formation_id().to_string();
  out.position_in_formation = in.position_in_formation();
  out.formation_size = in.formation_size();
  out.vehicle_ahead_id = in.vehicle_ahead_id().to_string();
  out.standstill_distance_m = in.standstill_distance_m();
  out.time_gap_s = in.time_gap_s();
  out.formation_rear_id = in.formation_rear_id().to_string();
  return out;
}

FrontVehicle from_msg(const ifom::msg::V2VMessage &in) {
  FrontVehicle out;
  out.sim_time_s = in.sim_time_s();
  out.position_m = in.position_m();
  out.speed_mps = in.speed_mps();
  out.acceleration_mps2 = in.acceleration_mps2();
  out.demanded_acceleration_mps2 = in.demanded_acceleration_mps2();
  out.length_m = in.length_m();
  out.idle_time_s = in.brake_idle_time_s();
  out.emergency_deceleration_mps2 = in.emergency_deceleration_mps2();
  out.grade = in.grade();
  out.emergency_braking = in.emergency_braking();
  return out;
}

} // namespace

VobcNode::VobcNode(const dds::NodeOptions &options, const config::Scenario &scenario,
                   const std::string &participant_name)
    : options_(options), scenario_(scenario), vehicle_(scenario.vehicle(options.vehicle_id)),
      core_(scenario.controller, vehicle_.params, vehicle_.load_kg, scenario.line,
            vehicle_.speed_curve, scenario.environment),
      participant_(participant_name, options.domain_id, options.qos_file),
      reporter_(participant_, scenario.period_s, scenario.final_step()),
      command_writer_(participant_, dds::kTopicCommand, dds::QosKind::step_data, vehicle_.id),
      v2v_writer_(participant_, dds::kTopicV2V, dds::QosKind::step_data, vehicle_.id),
      own_state_(participant_, signal_, {vehicle_.id}), sensors_(signal_),
      sensor_reader_(participant_, dds::kTopicSensors, dds::QosKind::step_data,
                     [this](const ifom::msg::SensorData &sample) {
                       if (sample.vehicle_id().to_string() == vehicle_.id) {
                         sensors_.put(vehicle_.id, sample.step(), sample);
                       }
                     },
                     {}, {options.vehicle_id}),
      orders_(signal_), order_reader_(
                            participant_, dds::kTopicOperationCommand, dds::QosKind::durable_state,
                            [this](const ifom::msg::OperationCommand &sample) {
                              if (sample.vehicle_id().to_string() == vehicle_.id) {
                                orders_.put(vehicle_.id, sample);
                              }
                            },
                            dds::key_filter("vehicle_id", {options.vehicle_id})),
      v2v_(signal_) {}

VobcNode::~VobcNode() {
  // Every participant is closed before the readers it calls back go away.
  if (v2v_participant_) {
    v2v_participant_->close();
  }
  participant_.close();
}

void VobcNode::connect_v2v(const OperationCommand &command) {
  const bool follower = command.mode == OperationMode::ifom && command.position_in_formation > 0;
  const std::string ahead = follower ? command.vehicle_ahead_id : std::string();
  const std::string rear = follower ? std::string() : command.formation_rear_id;
  if (v2v_reader_) {
    if (ahead != ahead_id_ || rear != rear_id_) {
      log::warn("the formation changed (ahead '", ahead, "', rear '", rear,
                "'): regrouping during a run is not built; keeping ahead '", ahead_id_, "', rear '",
                rear_id_, "'");
    }
    return;
  }
  if (ahead.empty() && rear.empty()) {
    return;
  }
  ahead_id_ = ahead;
  rear_id_ = rear;
  std::vector<std::string> senders;
  for (const auto &id : {ahead, rear}) {
    if (!id.empty()) {
      senders.push_back(id);
    }
  }
  // Its own participant: never read a topic from the participant that writes it
  // (docs/performance.md).
  v2v_participant_ = std::make_unique<dds::Participant>(participant_.name() + ".v2v",
                                                        options_.domain_id, options_.qos_file);
  v2v_reader_ = std::make_unique<dds::Reader<ifom::msg::V2VMessagePubSubType>>(
      *v2v_participant_, dds::kTopicV2V, dds::QosKind::step_data,
      [this](const ifom::msg::V2VMessage &sample) {
        const std::string sender = sample.sender_id().to_string();
        if (sender == ahead_id_ || sender == rear_id_) {
          v2v_.put(sender, sample.step(), sample);
        }
      },
      dds::ContentFilter{}, senders);
  log::info("V2V from", ahead.empty() ? "" : " vehicle ahead " + ahead,
            rear.empty() ? "" : " formation rear " + rear);
}

dds::WaitResult VobcNode::wait_v2v(std::uint32_t step, std::chrono::duration<double> timeout,
                                   VobcInputs &inputs, std::string &missing) {
  if (step == 0 || !v2v_reader_) {
    return dds::WaitResult::ready; // nothing was broadcast before step 0
  }
  const std::uint32_t previous = step - 1;
  for (const std::string *id : {&ahead_id_, &rear_id_}) {
    if (id->empty()) {
      continue;
    }
    const auto result = signal_.wait([&] { return v2v_.has_locked(*id, previous); }, timeout);
    if (result != dds::WaitResult::ready) {
      missing = "vobc." + *id + " (V2V of step " + std::to_string(previous) + ")";
      return result;
    }
    const auto sample = v2v_.take(*id, previous);
    if (id == &ahead_id_) {
      inputs.front = from_msg(*sample);
    } else {
      const double age_s = inputs.sim_time_s - sample->sim_time_s();
      inputs.formation_rear_m =
          sample->position_m() + sample->speed_mps() * age_s - sample->length_m();
    }
  }
  return dds::WaitResult::ready;
}

std::optional<OperationCommand> VobcNode::command_in_force() {
  const auto order = orders_.get(vehicle_.id);
  if (!order) {
    return std::nullopt;
  }
  OperationCommand command = from_msg(*order);
  if (command.revision != applied_revision_) {
    applied_revision_ = command.revision;
    log::info("operation command revision ", command.revision, ": destination ",
              command.destination_station, ", departure ", command.departure_time_s, " s");
    formation_id_ = command.formation_id;
    position_in_formation_ = command.position_in_formation;
    connect_v2v(command);
  }
  return command;
}

void VobcNode::publish(std::uint32_t step, const ifom::msg::VehicleState &state,
                       const VobcOutput &out) {
  const double time_s = static_cast<double>(step) * scenario_.period_s;
  ifom::msg::TractionBrakeCommand command;
  command.vehicle_id(vehicle_.id);
  command.step(step);
  command.sim_time_s(time_s);
  command.traction_force_N(out.traction_force_N);
  command.brake_force_N(out.brake_force_N);
  command.emergency_brake(out.emergency_brake);
  command.source(to_msg(out.source));
  command.demanded_acceleration_mps2(out.demanded_acceleration_mps2);
  command.target_speed_mps(out.target_speed_mps);
  command.speed_limit_mps(out.speed_limit_mps);
  command.distance_to_stop_m(out.distance_to_stop_m);
  command_writer_.write(command);

  ifom::msg::V2VMessage v2v;
  v2v.sender_id(vehicle_.id);
  v2v.formation_id(formation_id_);
  v2v.position_in_formation(position_in_formation_);
  v2v.step(step);
  v2v.sim_time_s(time_s);
  v2v.position_m(state.position_m());
  v2v.speed_mps(state.speed_mps());
  v2v.acceleration_mps2(state.acceleration_mps2());
  v2v.demanded_acceleration_mps2(out.demanded_acceleration_mps2);
  v2v.length_m(vehicle_.params.length_m);
  v2v.brake_idle_time_s(vehicle_.params.emergency_brake_idle_time_s);
  v2v.emergency_deceleration_mps2(vehicle_.params.emergency_brake_deceleration_mps2);
  v2v.grade(state.grade());
  v2v.emergency_braking(out.emergency_brake);
  v2v_writer_.write(v2v);
}

void VobcNode::report_command_status(std::uint32_t step) {
  const CommandStatus &status = core_.command_status();
  if (!status.revision || status.revision == reported_revision_) {
    return;
  }
  reported_revision_ = *status.revision;
  if (!status.accepted) {
    const std::string text = vehicle_.id + " refuses operation command revision " +
                             std::to_string(*status.revision) + ": " + status.reason;
    log::error(text);
    reporter_.event(ifom::msg::EVENT_KIND_LOG, ifom::msg::EVENT_SEVERITY_WARNING, step, vehicle_.id,
                    text);
  }
}

int VobcNode::run() {
  const std::uint32_t final_step = scenario_.final_step();
  const auto first = signal_.wait([&] { return orders_.has_locked(vehicle_.id); },
                                  std::chrono::duration<double>(options_.startup_timeout_s));
  if (first == dds::WaitResult::stopped) {
    return dds::exit_interrupted;
  }
  if (first == dds::WaitResult::timeout) {
    return reporter_.fail(0, "no operation command from ats within " +
                                 std::to_string(options_.startup_timeout_s) + " s");
  }
  std::vector<ifom::msg::VehicleState> states;
  std::string missing;
  for (std::uint32_t step = 0; step < final_step; ++step) {
    const double timeout_s = dds::input_timeout_s(options_, step, dds::NodeRole::vehicle);
    const std::chrono::duration<double> timeout(timeout_s);
    auto result = own_state_.wait(step, timeout, states, missing);
    if (result == dds::WaitResult::ready) {
      result = signal_.wait([&] { return sensors_.has_locked(vehicle_.id, step); }, timeout);
      missing = "plant." + vehicle_.id + " (sensor data)";
    }
    const double time_s = static_cast<double>(step) * scenario_.period_s;
    VobcInputs inputs;
    inputs.sim_time_s = time_s;
    inputs.command = command_in_force();
    if (result == dds::WaitResult::ready) {
      result = wait_v2v(step, timeout, inputs, missing);
    }
    if (result == dds::WaitResult::stopped) {
      log::warn("stopped at step ", step);
      return dds::exit_interrupted;
    }
    if (result == dds::WaitResult::timeout) {
      std::ostringstream detail;
      detail << "no input for step " << step << " from " << missing << " within " << timeout_s
             << " s";
      return reporter_.fail(step, detail.str());
    }
    const auto sensors = sensors_.take(vehicle_.id, step);
    const auto &state = states.front();
    log::set_sim_time(time_s);
    inputs.own = {state.position_m(), state.speed_mps(), state.acceleration_mps2()};
    inputs.own_grade = state.grade();
    inputs.radar = {sensors->radar_target(), sensors->radar_gap_m(),
                    sensors->radar_closing_speed_mps()};
    const auto stop_at_s = vehicle_.emergency_stop_at_s;
    inputs.emergency_stop_request =
        stop_at_s && time_s >= *stop_at_s && time_s - scenario_.period_s < *stop_at_s;
    if (inputs.emergency_stop_request) {
      reporter_.event(ifom::msg::EVENT_KIND_PROTECTION, ifom::msg::EVENT_SEVERITY_WARNING, step,
                      vehicle_.id, vehicle_.id + " emergency stop requested (scenario)");
    }
    const VobcOutput out = core_.update(inputs, scenario_.period_s);
    report_command_status(step);
    const bool protecting = out.source == ControlSource::protection;
    if (protecting != protection_reported_) {
      protection_reported_ = protecting;
      const std::string text =
          vehicle_.id +
          (protecting
               ? " protection intervenes (" +
                     std::string(out.emergency_brake ? "emergency brake" : "service brake") + ")"
               : " protection released");
      log::warn(text);
      reporter_.event(ifom::msg::EVENT_KIND_PROTECTION, ifom::msg::EVENT_SEVERITY_WARNING, step,
                      vehicle_.id, text);
    }
    publish(step, state, out);
    reporter_.running(step);
  }
  reporter_.finished(final_step);
  command_writer_.wait_for_acknowledgments(kAckTimeout);
  v2v_writer_.wait_for_acknowledgments(kAckTimeout);
  reporter_.flush();
  return dds::exit_ok;
}

} // namespace ifom::vobc
