// The OC node: owns the occupancy and interlocking cores, follows the fleet's states in
// lock-step, takes the ATS's route requests and publishes section, switch and route
// states and the vehicles' movement authorities when they change.
#pragma once

#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/node_options.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "ifom/oc/interlocking.hpp"
#include "ifom/oc/occupancy.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

namespace ifom::oc {

class OcNode {
public:
  OcNode(const dds::NodeOptions &options, const config::Scenario &scenario,
         const std::string &participant_name);
  ~OcNode();
  int run();

private:
  struct PendingRequest {
    std::uint32_t request_step{};
    RouteRequest request;
  };
  void on_request(const ifom::msg::RouteRequest &sample);
  // The requests due by `step` (request_step <= step), by request step then route id.
  std::vector<RouteRequest> due_requests(std::uint32_t step);
  void publish_sections(std::uint32_t step, const Occupancy::Changes &changes);
  void publish(std::uint32_t step, const Interlocking::Changes &changes);

  dds::NodeOptions options_;
  const config::Scenario &scenario_;
  dds::Participant participant_;
  dds::Signal signal_;
  dds::RunReporter reporter_;
  dds::Writer<ifom::msg::SwitchStatePubSubType> switch_writer_;
  dds::Writer<ifom::msg::SectionStatePubSubType> section_writer_;
  dds::Writer<ifom::msg::RouteStatusPubSubType> route_writer_;
  dds::Writer<ifom::msg::MovementAuthorityPubSubType> authority_writer_;
  dds::FleetStates fleet_;
  Occupancy occupancy_;
  Interlocking interlocking_;
  std::mutex requests_mutex_;
  std::vector<PendingRequest> pending_;
  std::vector<ifom::msg::RouteRequest> seen_; // each distinct request is handled once
  dds::Reader<ifom::msg::RouteRequestPubSubType> request_reader_;
};

} // namespace ifom::oc
