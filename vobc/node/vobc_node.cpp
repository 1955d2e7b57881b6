#include "vobc_node.hpp"

#include "ifom/common/log.hpp"
#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/step_loop.hpp"
#include "ifom/oc/interlocking.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ifom::vobc {
namespace {

std::string join_ids(const std::vector<std::string> &ids) {
  std::string list;
  for (const auto &id : ids) {
    list += (list.empty() ? "" : " ") + id;
  }
  return list;
}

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

OperationCommand from_msg(const ifom::msg::OperationCommand &in, double period_s) {
  OperationCommand out;
  out.revision = in.revision();
  out.effective_time_s = static_cast<double>(in.effective_step()) * period_s;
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
  out.mass_kg = in.mass_kg();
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
      core_(scenario.controller_of(vehicle_), vehicle_.params, vehicle_.load_kg, scenario.line,
            vehicle_.speed_curve, scenario.environment),
      participant_(participant_name, options.domain_id, options.qos_file),
      reporter_(participant_, scenario.period_s, scenario.final_step()),
      command_writer_(participant_, dds::kTopicCommand, dds::QosKind::step_data, vehicle_.id),
      v2v_writer_(participant_, dds::kTopicV2V, dds::QosKind::step_data, vehicle_.id),
      sensors_(signal_), sensor_reader_(
                             participant_, dds::kTopicSensors, dds::QosKind::step_data,
                             [this](const ifom::msg::SensorData &sample) {
                               if (sample.vehicle_id().to_string() == vehicle_.id) {
                                 sensors_.put(vehicle_.id, sample.step(), sample);
                               }
                             },
                             std::vector<std::string>{options.vehicle_id}),
      orders_(signal_),
      order_reader_(
          participant_, dds::kTopicOperationCommand, dds::QosKind::durable_state,
          [this](const ifom::msg::OperationCommand &sample) {
            const std::string id = sample.vehicle_id().to_string();
            if (id == vehicle_.id || id == dds::kOrdersCompleteId) {
              orders_.put(id, sample);
            }
          },
          std::vector<std::string>{options.vehicle_id}), // the ATS writes per vehicle
      authorities_(signal_),
      authority_reader_(
          participant_, dds::kTopicMovementAuthority, dds::QosKind::step_data,
          [this](const ifom::msg::MovementAuthority &sample) {
            const std::string id = sample.vehicle_id().to_string();
            if (id == vehicle_.id || id == dds::kCycleCompleteId) {
              authorities_.put(sample, id == dds::kCycleCompleteId, sample.step());
            }
          },
          std::vector<std::string>{options.vehicle_id}), // the OC writes per vehicle
      v2v_(signal_), ats_cycle_steps_(scenario.ats_cycle_steps()),
      oc_cycle_steps_(scenario.interlocking_cycle_steps()), process_faults_(participant_, signal_),
      injected_(dds::injected_fault(scenario, participant_name)) {
  if (scenario.v2v_channel) {
    channel_.emplace(*scenario.v2v_channel, vehicle_.id, scenario.period_s);
  }
  if (scenario.supervision) {
    lead_steps_ = static_cast<std::uint32_t>(
        std::llround(scenario.supervision->command_lead_s / scenario.period_s));
  }
}

VobcNode::~VobcNode() {
  // Every participant is closed before the readers it calls back go away.
  if (v2v_participant_) {
    v2v_participant_->close();
  }
  participant_.close();
}

void VobcNode::connect_v2v() {
  const std::vector<std::string> senders = schedule_.v2v_partitions();
  if (senders == v2v_partitions_) {
    return;
  }
  v2v_partitions_ = senders;
  if (v2v_reader_ && !v2v_participant_->secure()) {
    // The reader stays and its partitions change, as a radar's (FleetStates::follow): a
    // new sender's writer is matched and sends it its history (transient local). Not
    // deleted: Fast DDS 2.9.1 can deadlock deleting a reader (step_loop.hpp,
    // kTeardownTimeout). A secure reader must keep its partitions (docs/design.md,
    // "Security"): it is made anew.
    v2v_participant_->set_partitions(
        v2v_reader_->entity(),
        senders.empty() ? std::vector<std::string>{dds::kNoVehiclePartition} : senders);
    log::info("V2V from ", senders.empty() ? std::string("nobody") : join_ids(senders));
    return;
  }
  v2v_reader_.reset();
  if (senders.empty()) {
    return;
  }
  // Its own participant: never read a topic from the participant that writes it
  // (docs/performance.md). The step_data history (transient local, 1000 samples) gives
  // a new reader the steps it needs from a new sender.
  if (!v2v_participant_) {
    v2v_participant_ = std::make_unique<dds::Participant>(participant_.name() + ".v2v",
                                                          options_.domain_id, options_.qos_file);
  }
  v2v_reader_ = std::make_unique<dds::Reader<ifom::msg::V2VMessagePubSubType>>(
      *v2v_participant_, dds::kTopicV2V, dds::QosKind::step_data,
      [this](const ifom::msg::V2VMessage &sample) {
        v2v_.put(sample.sender_id().to_string(), sample.step(), sample);
      },
      senders);
  log::info("V2V from ", join_ids(senders));
}

dds::WaitResult VobcNode::wait_authority(std::uint32_t step,
                                         std::chrono::duration<double> timeout) {
  if (step < oc_cycle_steps_ || step % oc_cycle_steps_ != 0) {
    return dds::WaitResult::ready;
  }
  const auto result = authorities_.wait_complete(step - oc_cycle_steps_, timeout);
  if (result == dds::WaitResult::ready) {
    for (auto &authority : authorities_.take_effective(step)) {
      authority_ = std::move(authority);
    }
  }
  return result;
}

std::optional<double> VobcNode::end_of_authority_m(const std::string &track_id, double front_m) {
  if (!authority_) {
    return std::nullopt;
  }
  const oc::Authority limit{vehicle_.id, authority_->track_id().to_string(), authority_->limit_m()};
  const auto distance_m = oc::distance_to_limit_m(scenario_.line, track_id, front_m, limit);
  // No route onto the authority's track: nowhere to go, stop where it stands.
  return front_m + distance_m.value_or(0.0);
}

dds::WaitResult VobcNode::wait_orders_complete(std::uint32_t step,
                                               std::chrono::duration<double> timeout) {
  if (ats_cycle_steps_ == 0 || step < lead_steps_ || (step - lead_steps_) % ats_cycle_steps_ != 0) {
    return dds::WaitResult::ready;
  }
  const std::uint32_t judged = step - lead_steps_;
  return signal_.wait(
      [&] {
        const auto marker = orders_.get_locked(dds::kOrdersCompleteId);
        return marker && marker->issued_step() >= judged;
      },
      timeout);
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
    const std::string sender = "vobc." + *id;
    // A failed sender's V2V are all in (it is failed only after they were).
    const auto result = signal_.wait(
        [&] { return v2v_.has_locked(*id, previous) || process_faults_.failed_locked(sender); },
        timeout);
    if (result != dds::WaitResult::ready) {
      missing = sender + " (V2V of step " + std::to_string(previous) + ")";
      return result;
    }
    const auto sample = v2v_.take(*id, previous);
    if (!sample) {
      if (lost_senders_.insert(*id).second) {
        const std::string text = vehicle_.id + ": no V2V from " + sender + " from step " +
                                 std::to_string(previous) + " on (" +
                                 process_faults_.detail(sender) + ")";
        log::error(text);
        reporter_.event(ifom::msg::EVENT_KIND_PROTECTION, ifom::msg::EVENT_SEVERITY_WARNING, step,
                        vehicle_.id, text);
      }
      if (id == &ahead_id_) {
        const auto last = last_v2v_.find(*id);
        if (last != last_v2v_.end()) {
          inputs.front = last->second; // ageing: the core's v2v_timeout_s, then the radar
        }
      }
      continue;
    }
    const std::optional<FrontVehicle> seen =
        channel_ ? channel_->pass(*id, previous, from_msg(*sample)) : from_msg(*sample);
    if (seen) {
      last_v2v_[*id] = *seen;
    }
    const auto last = last_v2v_.find(*id);
    if (last == last_v2v_.end()) {
      continue; // nothing seen of it yet (the channel's delay or losses)
    }
    const FrontVehicle &v2v = last->second; // the latest seen, ageing while none comes
    if (id == &ahead_id_) {
      inputs.front = v2v;
    } else {
      const double age_s = inputs.sim_time_s - v2v.sim_time_s;
      inputs.formation_rear_m = v2v.position_m + v2v.speed_mps * age_s - v2v.length_m;
    }
  }
  return dds::WaitResult::ready;
}

void VobcNode::log_channel() const {
  if (!channel_) {
    return;
  }
  for (const auto &[sender, count] : channel_->counts()) {
    const double due = static_cast<double>(count.lost + count.delivered);
    log::info("V2V channel ", sender, "->", vehicle_.id, ": ", count.arrived, " samples arrived, ",
              count.lost, " lost (",
              due > 0.0 ? 100.0 * static_cast<double>(count.lost) / due : 0.0, " % of ",
              count.lost + count.delivered, " due), ", count.delivered, " seen ", count.delay_steps,
              " periods late");
  }
}

std::optional<OperationCommand> VobcNode::command_in_force(std::uint32_t step) {
  std::optional<ScheduledCommand> latest;
  if (const auto sample = orders_.get(vehicle_.id)) {
    latest = ScheduledCommand{sample->effective_step(), from_msg(*sample, scenario_.period_s)};
  }
  if (schedule_.advance(latest, step)) {
    connect_v2v(); // the senders follow the commands; nothing to do on the other steps
  }
  if (!schedule_.in_force()) {
    return std::nullopt;
  }
  const OperationCommand &command = *schedule_.in_force();
  if (command.revision != applied_revision_) {
    applied_revision_ = command.revision;
    log::info("operation command revision ", command.revision, " in force: ",
              command.destination_station.empty() ? std::string("inactive")
                                                  : "destination " + command.destination_station,
              ", formation '", command.formation_id, "' place ",
              static_cast<int>(command.position_in_formation), ", ahead '",
              command.vehicle_ahead_id, "', rear '", command.formation_rear_id, "'");
    formation_id_ = command.formation_id;
    position_in_formation_ = command.position_in_formation;
    const V2VSenders senders = v2v_senders(command);
    ahead_id_ = senders.ahead;
    rear_id_ = senders.rear;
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
  command.mass_kg(core_.mass_kg());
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
  v2v.emergency_deceleration_mps2(core_.emergency_deceleration_mps2()); // at its load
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
  for (std::uint32_t step = 0; step < final_step; ++step) {
    if (injected_ && step == injected_->step) {
      return dds::carry_out(*injected_, reporter_, &command_writer_, &v2v_writer_);
    }
    const double time_s = static_cast<double>(step) * scenario_.period_s;
    VobcInputs inputs;
    inputs.sim_time_s = time_s;
    dds::StepWaits waits(options_, dds::NodeRole::vehicle, step);
    waits
        .then([&] { return "plant." + vehicle_.id + " (state and sensor data)"; },
              [&](auto timeout) {
                return signal_.wait([&] { return sensors_.has_locked(vehicle_.id, step); },
                                    timeout);
              })
        .then(
            [&] {
              return "ats (orders of step " + std::to_string(step - std::min(step, lead_steps_)) +
                     ")";
            },
            [&](auto timeout) { return wait_orders_complete(step, timeout); });
    inputs.command = command_in_force(step);
    // The command's mass from its effective step on: the controller's now, the plant's
    // from this step's command on (TractionBrakeCommand.mass_kg).
    if (inputs.command && inputs.command->mass_kg > 0.0 &&
        inputs.command->mass_kg != core_.mass_kg()) {
      try {
        core_.set_mass_kg(inputs.command->mass_kg);
      } catch (const std::invalid_argument &e) {
        return reporter_.fail(step, e.what());
      }
      log::info("mass ", core_.mass_kg(), " kg from the operation command (revision ",
                inputs.command->revision, ")");
    }
    waits
        .then(
            [&] {
              return "oc (movement authorities of step " +
                     std::to_string(step - std::min(step, oc_cycle_steps_)) + ")";
            },
            [&](auto timeout) { return wait_authority(step, timeout); })
        .then_naming([&](auto timeout, std::string &missing) {
          return wait_v2v(step, timeout, inputs, missing);
        });
    if (const auto exit = waits.settle(reporter_)) {
      return *exit;
    }
    const auto sensors = sensors_.take(vehicle_.id, step);
    const ifom::msg::VehicleState &state = sensors->state();
    log::set_sim_time(time_s);
    // The core works in the own front's running chainage: on a circuit every position is
    // lifted to its lap (vobc.hpp, VobcInputs).
    const config::Line &line = scenario_.line;
    const double own_m = running_chainage_m(line, state.position_m(), state.lap());
    inputs.own = {own_m, state.speed_mps(), state.acceleration_mps2()};
    if (inputs.front) {
      inputs.front->position_m = running_chainage_near_m(line, own_m, inputs.front->position_m);
    }
    if (inputs.formation_rear_m) {
      inputs.formation_rear_m = running_chainage_near_m(line, own_m, *inputs.formation_rear_m);
    }
    inputs.own_grade = state.grade();
    inputs.end_of_authority_m = end_of_authority_m(state.track_id().to_string(), own_m);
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
  log_channel();
  return dds::finish_run(reporter_, final_step, &command_writer_, &v2v_writer_);
}

} // namespace ifom::vobc
