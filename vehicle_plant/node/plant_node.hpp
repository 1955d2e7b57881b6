// The vehicle plant node: owns one vehicle's physics core (longitudinal and multibody)
// and sensors, integrates one control period per command in lock-step, publishes its
// state, multibody state and sensor data every step and records them.
#pragma once

#include "ifom/common/track_following.hpp"
#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/node_options.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/process_faults.hpp"
#include "ifom/dds/recorder_gate.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "ifom/plant/plant.hpp"
#include "ifom/plant/sensors.hpp"
#include "recorder.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace ifom::plant {

class PlantNode {
public:
  PlantNode(const dds::NodeOptions &options, const config::Scenario &scenario,
            const std::string &participant_name);
  ~PlantNode();
  int run();
  // The states of vehicle `id` the radar's reader received so far (component tests).
  std::uint64_t radar_states_received(const std::string &id) const {
    return others_ ? others_->received(id) : 0;
  }

private:
  void publish_state(std::uint32_t step);
  // Waits for the radar targets' states of `step` and publishes the sensor data;
  // returns the exit status when an input did not come.
  std::optional<int> publish_sensors(std::uint32_t step, double timeout_s);
  // The radar's set at `step` (docs/design.md, "Radar neighbours"): at a step where an OC
  // cycle's sets take effect, waits for the OC's marker of that cycle and takes the set
  // that holds; follows the set in force and the sets announced for later steps.
  std::optional<int> update_radar_set(std::uint32_t step, double timeout_s);
  void write_progress(std::uint32_t step) const;
  // Lines with routes, at every step where the OC's outputs of a cycle take effect: waits
  // for the OC's switch marker of that cycle and takes the switch states that hold from
  // `step` on (docs/design.md, "Time").
  dds::WaitResult wait_switches(std::uint32_t step, std::chrono::duration<double> timeout);
  // The front moved from prev_front_m to the plant's position in `step`: follows the
  // switches as they lie in force (track_following.hpp); a fault is an event.
  void follow_switches(std::uint32_t step, double prev_front_m);
  std::uint32_t track_index() const; // of track_id_ in the line's tracks
  // The command of `step` once the VOBC failed (docs/design.md, "Faults"): with k the
  // first step without its command and d = command_deadline_s / period_s, the last
  // command for steps k..k+d-1, the emergency brake from k+d on; reported and recorded
  // (<id>.fail_safe.csv) at k.
  ifom::msg::TractionBrakeCommand fail_safe_command(std::uint32_t step);

  dds::NodeOptions options_;
  const config::Scenario &scenario_;
  const config::ScenarioVehicle &vehicle_;
  std::vector<std::string> other_ids_; // radar targets: the member ahead, or every non-member
  VehiclePlant plant_;                 // longitudinal and multibody
  Sensors sensors_;
  dds::Participant participant_;
  dds::Signal signal_;
  dds::RunReporter reporter_;
  dds::Writer<ifom::msg::VehicleStatePubSubType> state_writer_;       // every step
  dds::Writer<ifom::msg::VehicleStatePubSubType> cycle_state_writer_; // the OC's cycle steps
  dds::Writer<ifom::msg::SensorDataPubSubType> sensor_writer_;
  dds::Writer<ifom::msg::MultibodyStatePubSubType> multibody_writer_;
  dds::StepInbox<ifom::msg::TractionBrakeCommand> commands_;
  dds::Reader<ifom::msg::TractionBrakeCommandPubSubType> command_reader_;
  std::unique_ptr<dds::Participant> radar_participant_; // the radar's view of the others
  std::unique_ptr<dds::FleetStates> others_;            // null when it has no radar target
  std::vector<std::string> radar_set_; // of other_ids_, the ones the radar reads now
  dds::CycleInbox<ifom::msg::RadarNeighbours> neighbour_sets_; // the OC's, own and marker
  std::unique_ptr<dds::Reader<ifom::msg::RadarNeighboursPubSubType>> neighbour_reader_;
  std::string track_id_;                                  // track the front is on
  std::uint32_t oc_cycle_steps_;                          // the OC's cycle [steps]
  dds::CycleInbox<ifom::msg::SwitchState> switch_states_; // taken at their effective step
  std::map<std::string, SwitchLie> lies_;                 // switch positions in force
  std::unique_ptr<dds::Reader<ifom::msg::SwitchStatePubSubType>>
      switch_reader_; // lines with routes
  ifom::msg::VehicleState last_state_;
  ifom::msg::MultibodyState last_multibody_;
  std::unique_ptr<Recorder> recorder_;
  std::unique_ptr<dds::RecorderGate> recorder_gate_; // --recorder-lag: ifom_record's bound
  dds::Pacer pacer_;
  dds::ProcessFaults process_faults_;             // the launcher's notices of dead processes
  std::string vobc_process_;                      // "vobc.<id>", whose commands it takes
  std::uint32_t deadline_steps_;                  // command_deadline_s / period_s [steps]
  std::optional<std::uint32_t> lost_from_;        // first step without a command of the VOBC
  ifom::msg::TractionBrakeCommand last_command_;  // the latest command received
  std::optional<config::InjectedFault> injected_; // the scenario's fault of this process
};

} // namespace ifom::plant
