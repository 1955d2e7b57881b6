// The VOBC node: owns one vehicle's on-board controller core; every step it takes the
// plant's sensor data of that step (with its state: one sample) and the operation
// command in force, and publishes the traction/brake command and the V2V broadcast of
// the step.
#pragma once

#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/node_options.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/process_faults.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "ifom/vobc/command_schedule.hpp"
#include "ifom/vobc/v2v_channel.hpp"
#include "ifom/vobc/vobc.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ifom::vobc {

class VobcNode {
public:
  VobcNode(const dds::NodeOptions &options, const config::Scenario &scenario,
           const std::string &participant_name);
  ~VobcNode();
  int run();

private:
  void publish(std::uint32_t step, const ifom::msg::VehicleState &state, const VobcOutput &out);
  // The command in force at `step` (CommandSchedule: the last one received whose
  // effective_step has come; a later one waits as pending); subscribes to the V2V both
  // need.
  std::optional<OperationCommand> command_in_force(std::uint32_t step);
  // With supervision, at every step where orders of an ATS cycle would take effect, waits
  // for the ATS's "orders complete" marker of that cycle (docs/design.md).
  dds::WaitResult wait_orders_complete(std::uint32_t step, std::chrono::duration<double> timeout);
  // At every step where the OC's outputs of a cycle take effect, waits for the OC's
  // authority marker of that cycle and takes this vehicle's authority of it, if any
  // (docs/design.md, "Time").
  dds::WaitResult wait_authority(std::uint32_t step, std::chrono::duration<double> timeout);
  // The end of the OC's movement authority ahead of front_m [m]; none before the first.
  std::optional<double> end_of_authority_m(const std::string &track_id, double front_m);
  // Logs and publishes a refusal of the last command once.
  void report_command_status(std::uint32_t step);
  // Subscribes to the V2V broadcasts of the commands in force and pending, in their
  // partitions, through a participant of its own (a new reader when they change).
  void connect_v2v();
  // Waits for the V2V samples of `step` - 1 the vehicle needs; fills the inputs. A
  // timeout result names the silent sender in `missing`. A sender whose VOBC failed
  // (ProcessFaults) is not waited for: the vehicle ahead's last V2V is given as it is,
  // ageing (the core's v2v_timeout_s, then the radar), the formation's rear is left out.
  // With the scenario's v2v_channel every sample passes the V2VChannel core: a lost one
  // (or one not due yet) leaves the sender's last one seen, ageing.
  dds::WaitResult wait_v2v(std::uint32_t step, std::chrono::duration<double> timeout,
                           VobcInputs &inputs, std::string &missing);
  // The end log of what the V2V channel did on each link (nothing without one).
  void log_channel() const;

  dds::NodeOptions options_;
  const config::Scenario &scenario_;
  const config::ScenarioVehicle &vehicle_;
  Vobc core_;
  dds::Participant participant_;
  dds::Signal signal_;
  dds::RunReporter reporter_;
  dds::Writer<ifom::msg::TractionBrakeCommandPubSubType> command_writer_;
  dds::Writer<ifom::msg::V2VMessagePubSubType> v2v_writer_;
  dds::StepInbox<ifom::msg::SensorData> sensors_;
  dds::Reader<ifom::msg::SensorDataPubSubType> sensor_reader_;
  dds::LatestBox<ifom::msg::OperationCommand> orders_;
  dds::Reader<ifom::msg::OperationCommandPubSubType> order_reader_;
  dds::CycleInbox<ifom::msg::MovementAuthority> authorities_; // taken at their effective step
  std::optional<ifom::msg::MovementAuthority> authority_;     // the one in force
  dds::Reader<ifom::msg::MovementAuthorityPubSubType> authority_reader_;
  std::unique_ptr<dds::Participant> v2v_participant_; // never read a topic one writes
  dds::StepInbox<ifom::msg::V2VMessage> v2v_;
  std::unique_ptr<dds::Reader<ifom::msg::V2VMessagePubSubType>> v2v_reader_;
  std::string ahead_id_;     // V2V sender ahead (followers), empty otherwise
  std::string rear_id_;      // V2V sender at the formation's rear (leaders), empty otherwise
  std::string formation_id_; // of the command in force, for the V2V
  std::uint8_t position_in_formation_{0}; // of the command in force, for the V2V
  std::uint32_t applied_revision_{0};
  CommandSchedule schedule_;                // the command in force and the pending one
  std::vector<std::string> v2v_partitions_; // of the V2V reader
  std::uint32_t lead_steps_{0};             // supervision: issued_step to effective_step [steps]
  std::uint32_t ats_cycle_steps_{0};        // supervision: the ATS's marker grid; 0 none [steps]
  std::uint32_t oc_cycle_steps_;            // the OC's cycle [steps]
  std::uint32_t reported_revision_{0};
  bool protection_reported_{false};
  dds::ProcessFaults process_faults_;             // the launcher's notices of dead processes
  std::optional<config::InjectedFault> injected_; // the scenario's fault of this process
  std::map<std::string, FrontVehicle> last_v2v_;  // per sender, the latest V2V seen
  std::optional<V2VChannel> channel_;             // the scenario's v2v_channel; none: perfect
  std::set<std::string> lost_senders_;            // failed V2V senders, reported once
};

} // namespace ifom::vobc
