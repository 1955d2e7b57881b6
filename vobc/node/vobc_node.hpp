// The VOBC node: owns one vehicle's on-board controller core; every step it takes the
// plant's state and sensor data of that step and the operation command in force, and
// publishes the traction/brake command and the V2V broadcast of the step.
#pragma once

#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/node_options.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "ifom/vobc/vobc.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <memory>
#include <string>

namespace ifom::vobc {

class VobcNode {
public:
  VobcNode(const dds::NodeOptions &options, const config::Scenario &scenario,
           const std::string &participant_name);
  ~VobcNode();
  int run();

private:
  void publish(std::uint32_t step, const ifom::msg::VehicleState &state, const VobcOutput &out);
  std::optional<OperationCommand> command_in_force();
  // Logs and publishes a refusal of the last command once.
  void report_command_status(std::uint32_t step);
  // Subscribes to the V2V broadcasts the command needs (the vehicle ahead for a follower,
  // the formation's last member for a leader), in their partitions, through a
  // participant of its own.
  void connect_v2v(const OperationCommand &command);
  // Waits for the V2V samples of `step` - 1 the vehicle needs; fills the inputs. A
  // timeout result names the silent sender in `missing`.
  dds::WaitResult wait_v2v(std::uint32_t step, std::chrono::duration<double> timeout,
                           VobcInputs &inputs, std::string &missing);

  dds::NodeOptions options_;
  const config::Scenario &scenario_;
  const config::ScenarioVehicle &vehicle_;
  Vobc core_;
  dds::Participant participant_;
  dds::Signal signal_;
  dds::RunReporter reporter_;
  dds::Writer<ifom::msg::TractionBrakeCommandPubSubType> command_writer_;
  dds::Writer<ifom::msg::V2VMessagePubSubType> v2v_writer_;
  dds::FleetStates own_state_;
  dds::StepInbox<ifom::msg::SensorData> sensors_;
  dds::Reader<ifom::msg::SensorDataPubSubType> sensor_reader_;
  dds::LatestBox<ifom::msg::OperationCommand> orders_;
  dds::Reader<ifom::msg::OperationCommandPubSubType> order_reader_;
  std::unique_ptr<dds::Participant> v2v_participant_; // never read a topic one writes
  dds::StepInbox<ifom::msg::V2VMessage> v2v_;
  std::unique_ptr<dds::Reader<ifom::msg::V2VMessagePubSubType>> v2v_reader_;
  std::string ahead_id_;     // V2V sender ahead (followers), empty otherwise
  std::string rear_id_;      // V2V sender at the formation's rear (leaders), empty otherwise
  std::string formation_id_; // of the command in force, for the V2V
  std::uint8_t position_in_formation_{0}; // of the command in force, for the V2V
  std::uint32_t applied_revision_{0};
  std::uint32_t reported_revision_{0};
  bool protection_reported_{false};
};

} // namespace ifom::vobc
