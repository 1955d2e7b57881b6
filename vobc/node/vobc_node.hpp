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
  std::uint32_t applied_revision_{0};
  bool protection_reported_{false};
};

} // namespace ifom::vobc
