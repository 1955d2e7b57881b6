// The ATS node: owns the supervision core, publishes operation commands, follows the
// fleet's states in lock-step and publishes departures and arrivals as events.
#pragma once

#include "ifom/ats/supervision.hpp"
#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/node_options.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

namespace ifom::ats {

class AtsNode {
public:
  AtsNode(const dds::NodeOptions &options, const config::Scenario &scenario,
          const std::string &participant_name);
  ~AtsNode();
  int run();

private:
  void publish(const OperationOrder &order);

  dds::NodeOptions options_;
  const config::Scenario &scenario_;
  dds::Participant participant_;
  dds::Signal signal_;
  dds::RunReporter reporter_;
  dds::Writer<ifom::msg::OperationCommandPubSubType> command_writer_;
  dds::FleetStates fleet_;
  TrainDescriber describer_;
};

} // namespace ifom::ats
