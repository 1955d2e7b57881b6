#include "oc_node.hpp"

#include "ifom/common/log.hpp"

#include <sstream>

namespace ifom::oc {
namespace {

constexpr std::chrono::milliseconds kAckTimeout{5000};

} // namespace

OcNode::OcNode(const dds::NodeOptions &options, const config::Scenario &scenario,
               const std::string &participant_name)
    : options_(options), scenario_(scenario),
      participant_(participant_name, options.domain_id, options.qos_file),
      reporter_(participant_, scenario.period_s, scenario.final_step()),
      switch_writer_(participant_, dds::kTopicSwitchState, dds::QosKind::durable_state),
      section_writer_(participant_, dds::kTopicSectionState, dds::QosKind::durable_state),
      fleet_(participant_, signal_, dds::vehicle_ids(scenario), true), occupancy_(scenario.line) {}

OcNode::~OcNode() {
  participant_.close();
}

void OcNode::publish(std::uint32_t step, const Occupancy::Changes &changes) {
  for (const auto &section : changes.sections) {
    ifom::msg::SectionState sample;
    sample.section_id(section.section_id);
    sample.step(step);
    sample.track_id(section.track_id);
    sample.start_m(section.start_m);
    sample.end_m(section.end_m);
    sample.occupied(section.occupied);
    for (const auto &vehicle : section.vehicles) {
      sample.vehicles().push_back(vehicle);
    }
    section_writer_.write(sample);
  }
  for (const auto &sw : changes.switches) {
    ifom::msg::SwitchState sample;
    sample.switch_id(sw.switch_id);
    sample.step(step);
    sample.position(sw.reverse ? ifom::msg::SWITCH_POSITION_REVERSE
                               : ifom::msg::SWITCH_POSITION_NORMAL);
    sample.locked(sw.locked);
    sample.locked_for_route(sw.locked_for_route);
    sample.occupied(sw.occupied);
    switch_writer_.write(sample);
  }
}

int OcNode::run() {
  const std::uint32_t final_step = scenario_.final_step();
  std::vector<ifom::msg::VehicleState> states;
  std::vector<VehicleExtent> extents;
  for (std::uint32_t step = 0; step <= final_step; ++step) {
    const double timeout_s = dds::input_timeout_s(options_, step, dds::NodeRole::observer);
    if (const auto exit = fleet_.wait_or_fail(step, timeout_s, reporter_, states)) {
      return *exit;
    }
    log::set_sim_time(static_cast<double>(step) * scenario_.period_s);
    if (states.empty()) { // skipped: this observer fell behind (FleetStates)
      reporter_.running(step);
      continue;
    }
    extents.clear();
    for (const auto &state : states) {
      extents.push_back({state.vehicle_id().to_string(), state.track_id().to_string(),
                         state.position_m() - state.length_m(), state.position_m()});
    }
    const auto changes = occupancy_.update(extents);
    for (const auto &section : changes.sections) {
      std::string who;
      for (const auto &vehicle : section.vehicles) {
        who += (who.empty() ? "" : ",") + vehicle;
      }
      log::debug("section " + section.section_id +
                 (section.occupied ? " occupied by " + who : " free"));
    }
    publish(step, changes);
    reporter_.running(step);
  }
  reporter_.finished(final_step);
  switch_writer_.wait_for_acknowledgments(kAckTimeout);
  section_writer_.wait_for_acknowledgments(kAckTimeout);
  reporter_.flush();
  return dds::exit_ok;
}

} // namespace ifom::oc
