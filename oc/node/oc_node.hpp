// The OC node: owns the occupancy core, follows the fleet's states in lock-step and
// publishes switch and section states when they change.
#pragma once

#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/node_options.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "ifom/oc/occupancy.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

namespace ifom::oc {

class OcNode {
public:
  OcNode(const dds::NodeOptions &options, const config::Scenario &scenario,
         const std::string &participant_name);
  ~OcNode();
  int run();

private:
  void publish(std::uint32_t step, const Occupancy::Changes &changes);

  dds::NodeOptions options_;
  const config::Scenario &scenario_;
  dds::Participant participant_;
  dds::Signal signal_;
  dds::RunReporter reporter_;
  dds::Writer<ifom::msg::SwitchStatePubSubType> switch_writer_;
  dds::Writer<ifom::msg::SectionStatePubSubType> section_writer_;
  dds::FleetStates fleet_;
  Occupancy occupancy_;
};

} // namespace ifom::oc
