// The OC node: owns the occupancy and interlocking cores and runs them on its cycle
// (every interlocking_cycle_s, on the states of the cycle's step and the ATS's route
// requests made by then); publishes section, switch and route states and the vehicles'
// movement authorities when they change, each tagged with the cycle's step and the step
// from which it holds (the next cycle's), then each topic's cycle marker
// (docs/design.md, "Time"); and the vehicles each radar may see until the cycle after
// (docs/design.md, "Radar neighbours"). With --journal it appends every cycle's inputs
// to a file; started again with --resume it computes those cycles again, without
// output, and goes on with the run at the next cycle (oc/README.md, "Restart").
#pragma once

#include "ifom/common/radar_neighbours.hpp"
#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/journal.hpp"
#include "ifom/dds/node_options.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "ifom/oc/interlocking.hpp"
#include "ifom/oc/occupancy.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <cstdint>
#include <memory>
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
  void on_request(const ifom::msg::RouteRequest &sample);
  // The requests due by `step` (request_step <= step) not handled before, by request
  // step then route id; they count as handled from now on.
  std::vector<ifom::msg::RouteRequest> take_due_requests(std::uint32_t step);
  // Waits until the ATS's requests of its last cycle step at or before `step` are all in
  // (its marker); nullopt when they are, otherwise the exit status.
  std::optional<int> wait_for_requests(std::uint32_t step);
  // One cycle: occupancy, interlocking and radar sets from the states of cycle `step` and
  // the requests due then; published when `publishing` (a resumed OC computes its journal's
  // cycles again without).
  void run_cycle(std::uint32_t step, const std::vector<ifom::msg::VehicleState> &states,
                 const std::vector<ifom::msg::RouteRequest> &due, bool publishing);
  void publish_sections(std::uint32_t step, const Occupancy::Changes &changes);
  void publish(std::uint32_t step, std::uint32_t effective_step,
               const Interlocking::Changes &changes);
  void publish_markers(std::uint32_t step, std::uint32_t effective_step);
  // The radars' sets that changed (every vehicle's at step 0), then their marker.
  void publish_neighbours(std::uint32_t step, std::uint32_t effective_step,
                          const std::vector<ifom::msg::VehicleState> &states,
                          const std::vector<std::size_t> &changed);
  // Appends cycle `step`'s inputs to the journal (after its outputs are published), as one
  // record: a kill leaves the cycle whole or not at all.
  void journal_cycle(std::uint32_t step, std::vector<ifom::msg::VehicleState> &states,
                     std::vector<ifom::msg::RouteRequest> &due);
  // --resume: computes the journal's cycles again; returns the step of the next cycle.
  std::uint32_t resume_from_journal();

  dds::NodeOptions options_;
  const config::Scenario &scenario_;
  dds::Participant participant_;
  dds::Signal signal_;
  dds::RunReporter reporter_;
  dds::Writer<ifom::msg::SwitchStatePubSubType> switch_writer_;
  dds::Writer<ifom::msg::SectionStatePubSubType> section_writer_;
  dds::Writer<ifom::msg::RouteStatusPubSubType> route_writer_;
  dds::VehicleWriters<ifom::msg::MovementAuthorityPubSubType> authority_writer_; // per vehicle
  dds::VehicleWriters<ifom::msg::RadarNeighboursPubSubType> neighbour_writer_;   // per vehicle
  dds::FleetStates fleet_;
  Occupancy occupancy_;
  Interlocking interlocking_;
  RadarNeighbours neighbours_;
  std::vector<std::vector<std::string>> published_neighbours_; // per vehicle, scenario order
  std::uint32_t cycle_steps_;                                  // interlocking cycle [steps]
  std::uint32_t ats_cycle_steps_;                              // 0: the ATS makes no route requests
  dds::CycleInbox<ifom::msg::RouteRequest> requests_;          // not handled yet, the ATS's marker
  // each distinct request is handled once (a durable replay brings them again)
  std::vector<ifom::msg::RouteRequest> handled_;
  std::unique_ptr<dds::Journal> journal_;         // with --journal
  std::optional<config::InjectedFault> injected_; // the scenario's fault of the OC (not resumed)
  std::vector<std::size_t> changed_neighbours_;   // run_cycle's, kept to reuse
  dds::Reader<ifom::msg::RouteRequestPubSubType> request_reader_;
};

} // namespace ifom::oc
