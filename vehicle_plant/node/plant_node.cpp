#include "plant_node.hpp"

#include "ifom/common/csv.hpp"
#include "ifom/common/log.hpp"
#include "ifom/common/param_spec.hpp"
#include "ifom/common/radar_neighbours.hpp"
#include "ifom/common/vehicle_records.hpp"
#include "ifom/dds/step_loop.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace ifom::plant {
namespace {

constexpr double kProgressInterval_s = 1.0;
constexpr std::uint32_t kCostReportSteps = 1000; // debug log of the wall time per step

// The ids of `candidates` (in their order) that are in `set`.
std::vector<std::string> within(const std::vector<std::string> &candidates,
                                const std::vector<std::string> &set) {
  std::vector<std::string> ids;
  for (const auto &id : candidates) {
    if (std::find(set.begin(), set.end(), id) != set.end()) {
      ids.push_back(id);
    }
  }
  return ids;
}

std::vector<std::string> ids_of(const ifom::msg::RadarNeighbours &sample) {
  std::vector<std::string> ids;
  for (const auto &id : sample.neighbour_ids()) {
    ids.push_back(id.to_string());
  }
  return ids;
}

std::uint32_t index_of(const config::Scenario &scenario, const std::string &id) {
  for (std::uint32_t i = 0; i < scenario.vehicles.size(); ++i) {
    if (scenario.vehicles[i].id == id) {
      return i;
    }
  }
  throw std::out_of_range("unknown vehicle " + id);
}

} // namespace

PlantNode::PlantNode(const dds::NodeOptions &options, const config::Scenario &scenario,
                     const std::string &participant_name)
    : options_(options), scenario_(scenario), vehicle_(scenario.vehicle(options.vehicle_id)),
      other_ids_(radar_targets(scenario, options.vehicle_id)),
      plant_(vehicle_.params, vehicle_.load_kg, scenario.line, scenario.environment,
             vehicle_.initial_position_m, running_surface_seed(scenario.seed),
             scenario.integration),
      sensors_(vehicle_.params, sensor_seed(scenario.seed, index_of(scenario, options.vehicle_id))),
      participant_(participant_name, options.domain_id, options.qos_file),
      reporter_(participant_, scenario.period_s, scenario.final_step()),
      state_writer_(participant_, dds::kTopicVehicleState, dds::QosKind::step_data, vehicle_.id),
      cycle_state_writer_(participant_, dds::kTopicCycleState, dds::QosKind::step_data,
                          vehicle_.id),
      sensor_writer_(participant_, dds::kTopicSensors, dds::QosKind::step_data, vehicle_.id),
      multibody_writer_(participant_, dds::kTopicMultibody, dds::QosKind::step_data, vehicle_.id),
      commands_(signal_), command_reader_(
                              participant_, dds::kTopicCommand, dds::QosKind::step_data,
                              [this](const ifom::msg::TractionBrakeCommand &command) {
                                if (command.vehicle_id().to_string() == vehicle_.id) {
                                  commands_.put(vehicle_.id, command.step(), command);
                                }
                              },
                              std::vector<std::string>{options.vehicle_id}),
      neighbour_sets_(signal_), oc_cycle_steps_(scenario.interlocking_cycle_steps()),
      switch_states_(signal_), pacer_(options.rate, scenario.period_s),
      process_faults_(participant_, signal_), vobc_process_("vobc." + vehicle_.id),
      deadline_steps_(static_cast<std::uint32_t>(
          std::lround(vehicle_.params.command_deadline_s / scenario.period_s))),
      injected_(dds::injected_fault(scenario, participant_name)) {
  if (!other_ids_.empty()) {
    // Until the OC's cycle 0 takes effect: the set from the start positions, computed
    // as the OC computes its sets (docs/design.md, "Radar neighbours").
    RadarNeighbours start(scenario, 2 * oc_cycle_steps_);
    radar_set_ = within(other_ids_, start.update(RadarNeighbours::at_start(
                                        scenario))[index_of(scenario, options.vehicle_id)]);
    // The radar reads through a participant of its own: in Fast DDS 2.9 a participant
    // that writes and reads the same topic slowed down over a run, also when partitions
    // keep the reader from matching its own writer (docs/performance.md).
    radar_participant_ = std::make_unique<dds::Participant>(participant_.name() + ".radar",
                                                            options.domain_id, options.qos_file);
    // Under DDS Security its partitions are those of every radar target for the whole
    // run, and the set only selects among them (FleetStates::follow).
    others_ = std::make_unique<dds::FleetStates>(
        *radar_participant_, signal_, radar_participant_->secure() ? other_ids_ : radar_set_);
    others_->follow(radar_set_);
    neighbour_reader_ = std::make_unique<dds::Reader<ifom::msg::RadarNeighboursPubSubType>>(
        participant_, dds::kTopicRadarNeighbours, dds::QosKind::step_data,
        [this](const ifom::msg::RadarNeighbours &sample) {
          neighbour_sets_.put(sample, sample.vehicle_id() == dds::kCycleCompleteId, sample.step());
        },
        std::vector<std::string>{options.vehicle_id}); // the OC writes per vehicle
  }
  if (options.recorder_lag_steps > 0) {
    recorder_gate_ = std::make_unique<dds::RecorderGate>(participant_, options.recorder_lag_steps);
  }
  track_id_ = vehicle_.initial_track_id;
  for (const auto &sw : scenario.line.switches) { // until the OC's cycle 0 takes effect
    lies_[sw.id] = sw.initially_reverse ? SwitchLie::reverse : SwitchLie::normal;
  }
  if (!scenario.line.routes.empty()) {
    switch_reader_ = std::make_unique<dds::Reader<ifom::msg::SwitchStatePubSubType>>(
        participant_, dds::kTopicSwitchState, dds::QosKind::step_data,
        [this](const ifom::msg::SwitchState &sample) {
          switch_states_.put(sample, sample.switch_id() == dds::kCycleCompleteId, sample.step());
        });
  }
  if (!options.output_dir.empty()) {
    recorder_ = std::make_unique<Recorder>(options.output_dir / (vehicle_.id + ".csv"),
                                           scenario.service_plan.has_value());
  }
}

PlantNode::~PlantNode() {
  // Every participant is closed before the readers it calls back go away.
  if (radar_participant_) {
    radar_participant_->close();
  }
  participant_.close();
}

std::uint32_t PlantNode::track_index() const {
  const auto &tracks = scenario_.line.tracks;
  for (std::uint32_t i = 0; i < tracks.size(); ++i) {
    if (tracks[i].id == track_id_) {
      return i;
    }
  }
  return 0;
}

dds::WaitResult PlantNode::wait_switches(std::uint32_t step,
                                         std::chrono::duration<double> timeout) {
  if (!switch_reader_ || step < oc_cycle_steps_ || step % oc_cycle_steps_ != 0) {
    return dds::WaitResult::ready;
  }
  const auto result = switch_states_.wait_complete(step - oc_cycle_steps_, timeout);
  if (result == dds::WaitResult::ready) {
    for (const auto &sample : switch_states_.take_effective(step)) {
      lies_[sample.switch_id().to_string()] =
          sample.position() == ifom::msg::SWITCH_POSITION_REVERSE  ? SwitchLie::reverse
          : sample.position() == ifom::msg::SWITCH_POSITION_MOVING ? SwitchLie::moving
                                                                   : SwitchLie::normal;
    }
  }
  return result;
}

void PlantNode::follow_switches(std::uint32_t step, double prev_front_m) {
  if (!switch_reader_) {
    return;
  }
  const TrackMove move =
      follow_track(scenario_.line, track_id_, prev_front_m, plant_.state().position_m, lies_);
  if (move.track_id != track_id_) {
    log::info("front onto track ", move.track_id, " at ", plant_.state().position_m, " m");
  }
  if (!move.fault.empty()) {
    log::error(move.fault);
    reporter_.event(ifom::msg::EVENT_KIND_LOG, ifom::msg::EVENT_SEVERITY_FAULT, step, vehicle_.id,
                    move.fault);
  }
  track_id_ = move.track_id;
}

void PlantNode::publish_state(std::uint32_t step) {
  const PlantState &s = plant_.state();
  ifom::msg::VehicleState &out = last_state_;
  out.vehicle_id(vehicle_.id);
  out.step(step);
  out.sim_time_s(static_cast<double>(step) * scenario_.period_s);
  out.track_id(track_id_);
  out.position_m(s.position_m);
  out.lap(s.lap);
  out.speed_mps(s.speed_mps);
  out.acceleration_mps2(s.acceleration_mps2);
  out.mass_kg(s.mass_kg);
  out.length_m(s.length_m);
  out.traction_force_N(s.traction_force_N);
  out.brake_force_N(s.brake_force_N);
  out.emergency_brake_active(s.emergency_brake_active);
  out.commands_lost(lost_from_.has_value());
  auto &r = out.resistance();
  r.rolling_N(s.resistance.rolling_N);
  r.air_N(s.resistance.air_N);
  r.grade_N(s.resistance.grade_N);
  r.curve_running_N(s.resistance.curve_running_N);
  r.curve_horizontal_N(s.resistance.curve_horizontal_N);
  r.tunnel_N(s.resistance.tunnel_N);
  r.total_N(s.resistance.total_N);
  out.grade(s.track.grade);
  out.curve_radius_m(s.track.curve_radius_m);
  out.superelevation_rad(s.track.superelevation_rad);
  out.in_tunnel(s.track.in_tunnel);
  out.battery_soc(s.battery_soc);
  out.battery_energy_J(s.battery_energy_J);
  out.regenerated_energy_J(s.regenerated_energy_J);
  out.traction_energy_J(s.traction_energy_J);
  state_writer_.write(out);
  if (step % oc_cycle_steps_ == 0) {
    cycle_state_writer_.write(out);
  }

  const MultibodyOutputs &m = s.multibody;
  ifom::msg::MultibodyState &mb = last_multibody_;
  mb.vehicle_id(vehicle_.id);
  mb.step(step);
  mb.sim_time_s(out.sim_time_s());
  mb.wheel_load_left_N(m.left_load_N[m.governing_bogie]);
  mb.wheel_load_right_N(m.right_load_N[m.governing_bogie]);
  mb.overturning_coefficient(m.overturning_coefficient);
  mb.overturning_front(m.overturning[0]);
  mb.overturning_rear(m.overturning[1]);
  mb.body_lateral_acceleration_mps2(m.body_lateral_acceleration_mps2);
  mb.body_vertical_acceleration_mps2(m.body_vertical_acceleration_mps2);
  mb.body_roll_rad(m.body_roll_rad);
  multibody_writer_.write(mb);
}

std::optional<int> PlantNode::update_radar_set(std::uint32_t step, double timeout_s) {
  if (step >= oc_cycle_steps_ && step % oc_cycle_steps_ == 0) {
    const std::uint32_t cycle = step - oc_cycle_steps_;
    if (const auto exit = reporter_.settle(
            neighbour_sets_.wait_complete(cycle, std::chrono::duration<double>(timeout_s)), step,
            "no radar neighbours of step " + std::to_string(cycle) + " from oc within " +
                std::to_string(timeout_s) + " s")) {
      return exit;
    }
    for (const auto &sample : neighbour_sets_.take_effective(step)) {
      radar_set_ = within(other_ids_, ids_of(sample));
    }
  }
  // The sets announced for later steps are followed already, so that their vehicles'
  // writers are matched (and replay what the reader missed) before they are needed.
  std::vector<std::string> followed = radar_set_;
  for (const auto &sample : neighbour_sets_.pending()) {
    const auto ids = ids_of(sample);
    followed.insert(followed.end(), ids.begin(), ids.end());
  }
  others_->follow(within(other_ids_, followed));
  return std::nullopt;
}

std::optional<int> PlantNode::publish_sensors(std::uint32_t step, double timeout_s) {
  const PlantState &s = plant_.state();
  std::vector<OtherVehicle> ahead;
  if (others_) {
    if (const auto exit = update_radar_set(step, timeout_s)) {
      return exit;
    }
    std::vector<ifom::msg::VehicleState> states;
    if (!radar_set_.empty()) {
      if (const auto exit = others_->wait_or_fail(step, timeout_s, reporter_, states, radar_set_)) {
        return exit;
      }
    }
    for (const auto &other : states) {
      if (other.track_id() == last_state_.track_id()) {
        // On a circuit the other's front in the own front's lap (across the wrap).
        ahead.push_back({running_chainage_near_m(scenario_.line, s.position_m, other.position_m()),
                         other.speed_mps(), other.length_m()});
      }
    }
  }
  const RadarMeasurement radar = sensors_.radar(s.position_m, s.speed_mps, ahead);
  const OdometryMeasurement odometry =
      sensors_.odometry(s.position_m, s.speed_mps, scenario_.period_s);
  ifom::msg::SensorData out;
  out.vehicle_id(vehicle_.id);
  out.step(step);
  out.sim_time_s(static_cast<double>(step) * scenario_.period_s);
  out.radar_target(radar.target);
  out.radar_gap_m(radar.gap_m);
  out.radar_closing_speed_mps(radar.closing_speed_mps);
  out.radar_range_m(radar.range_m);
  out.odometry_position_m(odometry.position_m);
  out.odometry_speed_mps(odometry.speed_mps);
  out.state(last_state_); // published by publish_state(step) just before
  sensor_writer_.write(out);
  return std::nullopt;
}

void PlantNode::write_progress(std::uint32_t step) const {
  if (options_.output_dir.empty()) {
    return;
  }
  const auto file = options_.output_dir / (vehicle_.id + ".progress");
  const auto partial = options_.output_dir / (vehicle_.id + ".progress.part");
  {
    std::ofstream out(partial);
    out << static_cast<double>(step) * scenario_.period_s << " s of " << scenario_.duration_s
        << " s\n";
  }
  std::filesystem::rename(partial, file);
}

ifom::msg::TractionBrakeCommand PlantNode::fail_safe_command(std::uint32_t step) {
  if (!lost_from_) {
    lost_from_ = step;
    const std::uint32_t brake_step = step + deadline_steps_;
    const std::string text =
        vehicle_.id + ": no command from " + vobc_process_ + " from step " + std::to_string(step) +
        " on (" + process_faults_.detail(vobc_process_) + "): the last command holds to step " +
        std::to_string(brake_step - 1) + ", the emergency brake from step " +
        std::to_string(brake_step) + " (command_deadline_s " +
        config::number_text(vehicle_.params.command_deadline_s) + " s)";
    log::error(text);
    reporter_.event(ifom::msg::EVENT_KIND_PROTECTION, ifom::msg::EVENT_SEVERITY_FAULT, step,
                    vehicle_.id, text);
    if (!options_.output_dir.empty()) {
      std::ofstream out(options_.output_dir /
                        (vehicle_.id + std::string(records::kFailSafeSuffix)));
      out << csv::header(records::kFailSafeColumns) << '\n'
          << csv::join({vehicle_.id, vobc_process_, std::to_string(step),
                        config::number_text(static_cast<double>(step) * scenario_.period_s),
                        std::to_string(brake_step),
                        config::number_text(static_cast<double>(brake_step) * scenario_.period_s)})
          << '\n';
    }
  }
  ifom::msg::TractionBrakeCommand command = last_command_;
  command.step(step);
  command.sim_time_s(static_cast<double>(step) * scenario_.period_s);
  if (step >= *lost_from_ + deadline_steps_) {
    command.traction_force_N(0.0);
    command.brake_force_N(0.0);
    command.emergency_brake(true);
    command.source(ifom::msg::CONTROL_SOURCE_PROTECTION);
    command.demanded_acceleration_mps2(0.0);
    command.target_speed_mps(0.0);
  }
  return command;
}

int PlantNode::run() {
  const std::uint32_t final_step = scenario_.final_step();
  const auto steps_per_progress = static_cast<std::uint32_t>(
      std::max(1L, std::lround(kProgressInterval_s / scenario_.period_s)));
  // Per-step cost is timed from the first command on, so discovery is not in it.
  auto loop_start = std::chrono::steady_clock::now();
  auto window_start = loop_start;
  // Paced from the step after the wayside's first cycle: its command needed the OC's
  // answer to every plant's state of step 0, so all plants start their clocks together
  // (within a delivery), whichever was through discovery first.
  const std::uint32_t pace_from = oc_cycle_steps_ < final_step ? oc_cycle_steps_ : 0;
  publish_state(0);
  if (const auto exit = publish_sensors(0, options_.startup_timeout_s)) {
    return *exit;
  }
  for (std::uint32_t step = 0; step < final_step; ++step) {
    if (injected_ && step == injected_->step) { // the run ends (docs/design.md, "Faults")
      return dds::carry_out(*injected_, reporter_, &state_writer_, &cycle_state_writer_,
                            &sensor_writer_, &multibody_writer_);
    }
    if (recorder_gate_) { // at most half a step timeout, so the others do not time out first
      recorder_gate_->hold(step,
                           std::chrono::duration<double>(
                               0.5 * dds::input_timeout_s(options_, step, dds::NodeRole::vehicle)));
    }
    dds::StepWaits waits(options_, dds::NodeRole::vehicle, step);
    waits
        .then([&] { return vobc_process_ + " (command)"; },
              [&](auto timeout) {
                // A failed VOBC's commands are all in (it is failed only after they
                // were): the first step without one is where the fail-safe rule starts.
                return signal_.wait(
                    [&] {
                      return commands_.has_locked(vehicle_.id, step) ||
                             process_faults_.failed_locked(vobc_process_);
                    },
                    timeout);
              })
        .then(
            [&] {
              return "oc (switch states of step " +
                     std::to_string(step - std::min(step, oc_cycle_steps_)) + ")";
            },
            [&](auto timeout) { return wait_switches(step, timeout); });
    if (const auto exit = waits.settle(reporter_)) {
      return *exit;
    }
    const auto received = commands_.take(vehicle_.id, step);
    if (received) {
      last_command_ = *received;
    }
    const auto command = received ? *received : fail_safe_command(step);
    if (step == 0) {
      loop_start = std::chrono::steady_clock::now();
      window_start = loop_start;
    }
    if (step == pace_from) {
      pacer_.start(std::chrono::steady_clock::now(), pace_from);
    }
    if (recorder_ && !recorder_->write(last_state_, command, last_multibody_, track_index())) {
      return reporter_.fail(step, recorder_->failure());
    }
    // The mass the VOBC's command carries from this step on (the ATS's, at a stop).
    if (command.mass_kg() > 0.0 && command.mass_kg() != plant_.state().mass_kg) {
      try {
        plant_.set_mass_kg(command.mass_kg());
      } catch (const std::invalid_argument &e) {
        return reporter_.fail(step, e.what());
      }
      log::info("mass ", command.mass_kg(), " kg from the command of step ", step);
    }
    const double prev_front_m = plant_.state().position_m;
    plant_.step({command.traction_force_N(), command.brake_force_N(), command.emergency_brake()},
                scenario_.period_s);
    const std::uint32_t next = step + 1;
    follow_switches(next, prev_front_m);
    log::set_sim_time(static_cast<double>(next) * scenario_.period_s);
    pacer_.hold_until_step(next);
    publish_state(next);
    if (next < final_step) {
      // as every lock-step wait: the step timeout plus what is left of the startup window
      // (the OC may still be discovering the plants that were slower through step 0)
      if (const auto exit =
              publish_sensors(next, dds::input_timeout_s(options_, next, dds::NodeRole::vehicle))) {
        return *exit;
      }
    }
    reporter_.running(next);
    if (next % steps_per_progress == 0 || next == final_step) {
      write_progress(next);
    }
    if (next % kCostReportSteps == 0) {
      const auto now = std::chrono::steady_clock::now();
      const std::chrono::duration<double> wall = now - window_start;
      const VehiclePlant::Cost &cost = plant_.cost();
      log::debug("steps ", next - kCostReportSteps, "..", next, ": ",
                 1e6 * wall.count() / kCostReportSteps, " us per step; plant since the start: ",
                 1e6 * cost.longitudinal_s / static_cast<double>(cost.steps), " us longitudinal, ",
                 1e6 * cost.multibody_s / static_cast<double>(cost.steps),
                 " us multibody per step");
      window_start = now;
    }
  }
  if (recorder_ && !recorder_->close()) {
    return reporter_.fail(final_step, recorder_->failure());
  }
  const std::chrono::duration<double> loop_wall = std::chrono::steady_clock::now() - loop_start;
  const std::uint32_t timed_steps = std::max<std::uint32_t>(1, final_step - 1);
  log::info("step loop: ", timed_steps, " steps in ", loop_wall.count(), " s wall time (",
            1e6 * loop_wall.count() / timed_steps, " us per step, real-time factor ",
            timed_steps * scenario_.period_s / loop_wall.count(), ")");
  if (recorder_gate_) {
    log::info("held ", recorder_gate_->held_s(), " s wall time for the recorder (lag ",
              options_.recorder_lag_steps, " steps)");
  }
  if (pacer_.paced()) {
    log::info("paced at ", options_.rate, " x real time from step ", pacer_.first_step(),
              ": largest lag behind the wall clock ", 1e3 * pacer_.largest_lag_s(), " ms (step ",
              pacer_.largest_lag_step(), "), ", pacer_.late_steps(), " of ",
              pacer_.recorded_steps(), " steps late");
  }
  const auto &stats = plant_.integrator_statistics();
  log::info("finished: front at ", plant_.state().position_m, " m, speed ",
            plant_.state().speed_mps, " m/s; integrator ", stats.steps, " steps, ",
            stats.rhs_evaluations, " right-hand-side evaluations");
  const auto &mb_stats = plant_.multibody().stepper_statistics();
  const VehiclePlant::Cost &cost = plant_.cost();
  log::info(
      "multibody: ", mb_stats.substeps, " substeps, ", mb_stats.mode_changes,
      " contact mode changes, ", mb_stats.discretisations, " discretisations; wall time per step ",
      1e6 * cost.longitudinal_s / static_cast<double>(std::max(1L, cost.steps)),
      " us longitudinal, ", 1e6 * cost.multibody_s / static_cast<double>(std::max(1L, cost.steps)),
      " us multibody");
  return dds::finish_run(reporter_, final_step, &state_writer_, &cycle_state_writer_,
                         &sensor_writer_, &multibody_writer_);
}

} // namespace ifom::plant
