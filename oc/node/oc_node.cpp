#include "oc_node.hpp"

#include "ifom/common/log.hpp"

#include <algorithm>

namespace ifom::oc {
namespace {

constexpr std::chrono::milliseconds kAckTimeout{5000};
constexpr std::size_t kReasonChars = 96; // RouteStatus.reason, idl/ifom.idl

ifom::msg::RouteState to_msg(RouteState state) {
  switch (state) {
  case RouteState::requested:
    return ifom::msg::ROUTE_STATE_REQUESTED;
  case RouteState::set_and_locked:
    return ifom::msg::ROUTE_STATE_SET_AND_LOCKED;
  case RouteState::refused:
    return ifom::msg::ROUTE_STATE_REFUSED;
  case RouteState::released:
    return ifom::msg::ROUTE_STATE_RELEASED;
  }
  return ifom::msg::ROUTE_STATE_REFUSED;
}

ifom::msg::SwitchPosition to_msg(SwitchPosition position) {
  switch (position) {
  case SwitchPosition::normal:
    return ifom::msg::SWITCH_POSITION_NORMAL;
  case SwitchPosition::reverse:
    return ifom::msg::SWITCH_POSITION_REVERSE;
  case SwitchPosition::moving:
    return ifom::msg::SWITCH_POSITION_MOVING;
  }
  return ifom::msg::SWITCH_POSITION_MOVING;
}

const char *position_text(SwitchPosition position) {
  switch (position) {
  case SwitchPosition::normal:
    return "normal";
  case SwitchPosition::reverse:
    return "reverse";
  case SwitchPosition::moving:
    return "moving";
  }
  return "?";
}

bool same_request(const ifom::msg::RouteRequest &a, const ifom::msg::RouteRequest &b) {
  return a.route_id() == b.route_id() && a.request_step() == b.request_step() &&
         a.vehicle_id() == b.vehicle_id() && a.action() == b.action() &&
         a.from_track() == b.from_track() && a.to_track() == b.to_track();
}

} // namespace

OcNode::OcNode(const dds::NodeOptions &options, const config::Scenario &scenario,
               const std::string &participant_name)
    : options_(options), scenario_(scenario),
      participant_(participant_name, options.domain_id, options.qos_file),
      reporter_(participant_, scenario.period_s, scenario.final_step()),
      switch_writer_(participant_, dds::kTopicSwitchState, dds::QosKind::durable_state),
      section_writer_(participant_, dds::kTopicSectionState, dds::QosKind::durable_state),
      route_writer_(participant_, dds::kTopicRouteStatus, dds::QosKind::durable_state),
      authority_writer_(participant_, dds::kTopicMovementAuthority, dds::QosKind::durable_state),
      fleet_(participant_, signal_, dds::vehicle_ids(scenario), true), occupancy_(scenario.line),
      interlocking_(scenario.line, dds::vehicle_ids(scenario)),
      // The step_data reader keeps 1000 samples per route (a durable_state reader keeps
      // one): SETs of several vehicles for one route in a row are all handled.
      request_reader_(participant_, dds::kTopicRouteRequest, dds::QosKind::step_data,
                      [this](const ifom::msg::RouteRequest &sample) { on_request(sample); }) {}

OcNode::~OcNode() {
  participant_.close();
}

void OcNode::on_request(const ifom::msg::RouteRequest &sample) {
  std::lock_guard lock(requests_mutex_);
  const bool seen = std::any_of(seen_.begin(), seen_.end(), [&](const ifom::msg::RouteRequest &r) {
    return same_request(r, sample);
  });
  if (seen) {
    return; // a durable replay of a request already handled
  }
  seen_.push_back(sample);
  RouteRequest request;
  request.route_id = sample.route_id().to_string();
  request.vehicle_id = sample.vehicle_id().to_string();
  request.action =
      sample.action() == ifom::msg::ROUTE_ACTION_RELEASE ? RouteAction::release : RouteAction::set;
  request.from_track = sample.from_track().to_string();
  request.to_track = sample.to_track().to_string();
  pending_.push_back({sample.request_step(), std::move(request)});
}

std::vector<RouteRequest> OcNode::due_requests(std::uint32_t step) {
  std::lock_guard lock(requests_mutex_);
  std::stable_sort(
      pending_.begin(), pending_.end(), [](const PendingRequest &a, const PendingRequest &b) {
        return a.request_step != b.request_step ? a.request_step < b.request_step
                                                : a.request.route_id < b.request.route_id;
      });
  std::vector<RouteRequest> due;
  auto first_later = pending_.begin();
  for (; first_later != pending_.end() && first_later->request_step <= step; ++first_later) {
    if (first_later->request_step < step) {
      log::debug("route request ", first_later->request.route_id, " for step ",
                 first_later->request_step, " handled at step ", step, " (arrived late)");
    }
    due.push_back(first_later->request);
  }
  pending_.erase(pending_.begin(), first_later);
  return due;
}

void OcNode::publish_sections(std::uint32_t step, const Occupancy::Changes &changes) {
  for (const auto &section : changes.sections) {
    std::string who;
    for (const auto &vehicle : section.vehicles) {
      who += (who.empty() ? "" : ",") + vehicle;
    }
    log::debug("section " + section.section_id +
               (section.occupied ? " occupied by " + who : " free"));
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
}

void OcNode::publish(std::uint32_t step, const Interlocking::Changes &changes) {
  for (const auto &event : changes.routes) {
    const bool refused = event.state == RouteState::refused;
    const std::string text = "route " + event.route_id + " " + to_string(event.state) + " for " +
                             event.vehicle_id + (event.reason.empty() ? "" : ": " + event.reason);
    log::info(text);
    reporter_.event(ifom::msg::EVENT_KIND_LOG,
                    refused ? ifom::msg::EVENT_SEVERITY_WARNING : ifom::msg::EVENT_SEVERITY_INFO,
                    step, event.vehicle_id, text);
    ifom::msg::RouteStatus sample;
    sample.route_id(event.route_id);
    sample.step(step);
    sample.vehicle_id(event.vehicle_id);
    sample.state(to_msg(event.state));
    sample.reason(event.reason.substr(0, kReasonChars));
    route_writer_.write(sample);
  }
  for (const auto &sw : changes.switches) {
    log::info("switch ", sw.switch_id, " ", position_text(sw.position), sw.locked ? " locked" : "",
              sw.locked_for_route.empty() ? "" : " for route ", sw.locked_for_route,
              sw.occupied ? " occupied" : " free");
    ifom::msg::SwitchState sample;
    sample.switch_id(sw.switch_id);
    sample.step(step);
    sample.position(to_msg(sw.position));
    sample.locked(sw.locked);
    sample.locked_for_route(sw.locked_for_route);
    sample.occupied(sw.occupied);
    switch_writer_.write(sample);
  }
  for (const auto &authority : changes.authorities) {
    log::debug("movement authority of ", authority.vehicle_id, ": ", authority.track_id, " ",
               authority.limit_m, " m");
    ifom::msg::MovementAuthority sample;
    sample.vehicle_id(authority.vehicle_id);
    sample.step(step);
    sample.track_id(authority.track_id);
    sample.limit_m(authority.limit_m);
    authority_writer_.write(sample);
  }
}

int OcNode::run() {
  const std::uint32_t final_step = scenario_.final_step();
  std::vector<ifom::msg::VehicleState> states;
  std::vector<VehicleExtent> extents;
  std::optional<std::uint32_t> last_step; // the last step the interlocking ran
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
    publish_sections(step, occupancy_.update(extents));
    const double dt_s =
        last_step ? static_cast<double>(step - *last_step) * scenario_.period_s : 0.0;
    last_step = step;
    publish(step, interlocking_.step(dt_s, extents, due_requests(step)));
    reporter_.running(step);
  }
  reporter_.finished(final_step);
  switch_writer_.wait_for_acknowledgments(kAckTimeout);
  section_writer_.wait_for_acknowledgments(kAckTimeout);
  route_writer_.wait_for_acknowledgments(kAckTimeout);
  authority_writer_.wait_for_acknowledgments(kAckTimeout);
  reporter_.flush();
  return dds::exit_ok;
}

} // namespace ifom::oc
