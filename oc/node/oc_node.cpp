#include "oc_node.hpp"

#include "ifom/common/log.hpp"
#include "ifom/dds/journal.hpp"
#include "ifom/dds/process_faults.hpp"
#include "ifom/dds/step_loop.hpp"
#include "ifom/oc/startup.hpp"

#include <algorithm>

namespace ifom::oc {
namespace {

constexpr std::size_t kReasonChars = 96; // RouteStatus.reason, idl/ifom.idl

const config::Scenario &checked(const config::Scenario &scenario) {
  check_startup(scenario);
  return scenario;
}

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

std::vector<RouteRequest> to_core(const std::vector<ifom::msg::RouteRequest> &samples) {
  std::vector<RouteRequest> requests;
  for (const auto &sample : samples) {
    RouteRequest request;
    request.route_id = sample.route_id().to_string();
    request.vehicle_id = sample.vehicle_id().to_string();
    request.action = sample.action() == ifom::msg::ROUTE_ACTION_RELEASE ? RouteAction::release
                                                                        : RouteAction::set;
    request.from_track = sample.from_track().to_string();
    request.to_track = sample.to_track().to_string();
    requests.push_back(std::move(request));
  }
  return requests;
}

} // namespace

OcNode::OcNode(const dds::NodeOptions &options, const config::Scenario &scenario,
               const std::string &participant_name)
    : options_(options), scenario_(checked(scenario)),
      participant_(participant_name, options.domain_id, options.qos_file),
      reporter_(participant_, scenario.period_s, scenario.final_step()),
      // The outputs that take effect (switches, routes, authorities) keep their history
      // (step_data): a consumer applies every sample of the cycles in force at its step,
      // so a later cycle's sample must not replace one it has not taken yet.
      switch_writer_(participant_, dds::kTopicSwitchState, dds::QosKind::step_data),
      section_writer_(participant_, dds::kTopicSectionState, dds::QosKind::durable_state),
      route_writer_(participant_, dds::kTopicRouteStatus, dds::QosKind::step_data),
      authority_writer_(participant_, dds::kTopicMovementAuthority, dds::QosKind::step_data,
                        dds::vehicle_ids(scenario)),
      neighbour_writer_(participant_, dds::kTopicRadarNeighbours, dds::QosKind::step_data,
                        dds::vehicle_ids(scenario)),
      fleet_(participant_, signal_, dds::vehicle_ids(scenario), false, dds::kTopicCycleState),
      occupancy_(scenario.line), interlocking_(scenario.line, dds::vehicle_ids(scenario)),
      // A set of cycle C holds for the sensors of steps C + N .. C + 2N - 1.
      neighbours_(scenario, 2 * scenario.interlocking_cycle_steps()),
      cycle_steps_(scenario.interlocking_cycle_steps()),
      ats_cycle_steps_(scenario.line.routes.empty() ? 0 : scenario.ats_cycle_steps()),
      requests_(signal_),
      injected_(options.resume ? std::nullopt : dds::injected_fault(scenario, participant_name)),
      // The step_data reader keeps 1000 samples per route (a durable_state reader keeps
      // one): SETs of several vehicles for one route in a row are all handled.
      request_reader_(participant_, dds::kTopicRouteRequest, dds::QosKind::step_data,
                      [this](const ifom::msg::RouteRequest &sample) { on_request(sample); }) {
  if (!options.journal_file.empty()) {
    journal_ = std::make_unique<dds::Journal>(options.journal_file, options.resume);
  }
}

OcNode::~OcNode() {
  participant_.close();
}

void OcNode::on_request(const ifom::msg::RouteRequest &sample) {
  requests_.put(sample, sample.route_id() == dds::kCycleCompleteId, sample.request_step());
}

std::optional<int> OcNode::wait_for_requests(std::uint32_t step) {
  if (ats_cycle_steps_ == 0) {
    return std::nullopt;
  }
  const std::uint32_t ats_step = step - step % ats_cycle_steps_;
  const double timeout_s = dds::input_timeout_s(options_, step, dds::NodeRole::observer);
  return reporter_.settle(
      requests_.wait_complete(ats_step, std::chrono::duration<double>(timeout_s)), step,
      "no route requests of step " + std::to_string(ats_step) + " from ats within " +
          std::to_string(timeout_s) + " s");
}

std::vector<ifom::msg::RouteRequest> OcNode::take_due_requests(std::uint32_t step) {
  auto samples = requests_.take(
      [step](const ifom::msg::RouteRequest &sample) { return sample.request_step() <= step; });
  std::stable_sort(samples.begin(), samples.end(),
                   [](const ifom::msg::RouteRequest &a, const ifom::msg::RouteRequest &b) {
                     return a.request_step() != b.request_step()
                                ? a.request_step() < b.request_step()
                                : a.route_id().to_string() < b.route_id().to_string();
                   });
  std::vector<ifom::msg::RouteRequest> due;
  for (auto &sample : samples) {
    const bool handled =
        std::any_of(handled_.begin(), handled_.end(),
                    [&](const ifom::msg::RouteRequest &r) { return same_request(r, sample); });
    if (!handled) {
      handled_.push_back(sample);
      due.push_back(std::move(sample));
    }
  }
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

void OcNode::publish(std::uint32_t step, std::uint32_t effective_step,
                     const Interlocking::Changes &changes) {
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
    sample.effective_step(effective_step);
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
    sample.effective_step(effective_step);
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
    sample.effective_step(effective_step);
    sample.track_id(authority.track_id);
    sample.limit_m(authority.limit_m);
    authority_writer_.write(sample);
  }
}

void OcNode::publish_markers(std::uint32_t step, std::uint32_t effective_step) {
  ifom::msg::SwitchState switches;
  switches.switch_id(dds::kCycleCompleteId);
  switches.step(step);
  switches.effective_step(effective_step);
  switch_writer_.write(switches);
  ifom::msg::RouteStatus routes;
  routes.route_id(dds::kCycleCompleteId);
  routes.step(step);
  routes.effective_step(effective_step);
  route_writer_.write(routes);
  ifom::msg::MovementAuthority authorities;
  authorities.vehicle_id(dds::kCycleCompleteId);
  authorities.step(step);
  authorities.effective_step(effective_step);
  authority_writer_.write_to_every_vehicle(authorities);
}

void OcNode::publish_neighbours(std::uint32_t step, std::uint32_t effective_step,
                                const std::vector<ifom::msg::VehicleState> &states,
                                const std::vector<std::size_t> &changed) {
  for (const std::size_t i : changed) {
    ifom::msg::RadarNeighbours sample;
    sample.vehicle_id(states[i].vehicle_id());
    sample.step(step);
    sample.effective_step(effective_step);
    for (const auto &id : published_neighbours_[i]) {
      sample.neighbour_ids().push_back(id);
    }
    neighbour_writer_.write(sample);
  }
  ifom::msg::RadarNeighbours marker;
  marker.vehicle_id(dds::kCycleCompleteId);
  marker.step(step);
  marker.effective_step(effective_step);
  neighbour_writer_.write_to_every_vehicle(marker);
}

void OcNode::run_cycle(std::uint32_t step, const std::vector<ifom::msg::VehicleState> &states,
                       const std::vector<ifom::msg::RouteRequest> &due, bool publishing) {
  log::set_sim_time(static_cast<double>(step) * scenario_.period_s);
  std::vector<VehicleExtent> extents;
  std::vector<NeighbourVehicle> vehicles;
  for (const auto &state : states) {
    extents.push_back({state.vehicle_id().to_string(), state.track_id().to_string(),
                       state.position_m() - state.length_m(), state.position_m()});
    vehicles.push_back({state.vehicle_id().to_string(), state.track_id().to_string(),
                        state.position_m(), state.length_m(), state.speed_mps()});
  }
  const Occupancy::Changes sections = occupancy_.update(extents);
  const double dt_s = step == 0 ? 0.0 : static_cast<double>(cycle_steps_) * scenario_.period_s;
  const Interlocking::Changes changes = interlocking_.step(dt_s, extents, to_core(due));
  const auto &sets = neighbours_.update(vehicles);
  published_neighbours_.resize(sets.size());
  changed_neighbours_.clear();
  for (std::size_t i = 0; i < sets.size(); ++i) {
    if (step == 0 || sets[i] != published_neighbours_[i]) {
      published_neighbours_[i] = sets[i];
      changed_neighbours_.push_back(i);
    }
  }
  if (!publishing) {
    return;
  }
  const std::uint32_t effective_step = step + cycle_steps_;
  publish_sections(step, sections);
  publish(step, effective_step, changes);
  publish_markers(step, effective_step);
  publish_neighbours(step, effective_step, states, changed_neighbours_);
}

void OcNode::journal_cycle(std::uint32_t step, std::vector<ifom::msg::VehicleState> &states,
                           std::vector<ifom::msg::RouteRequest> &due) {
  if (!journal_) {
    return;
  }
  dds::CycleRecord record;
  record.put<ifom::msg::VehicleStatePubSubType>(states);
  record.put<ifom::msg::RouteRequestPubSubType>(due);
  journal_->append(step, record);
}

std::uint32_t OcNode::resume_from_journal() {
  const std::uint32_t next = dds::Journal::replay(
      options_.journal_file, cycle_steps_, [this](std::uint32_t step, dds::CycleRecord &record) {
        const auto states = record.take<ifom::msg::VehicleStatePubSubType>();
        const auto due = record.take<ifom::msg::RouteRequestPubSubType>();
        handled_.insert(handled_.end(), due.begin(), due.end());
        run_cycle(step, states, due, false);
      });
  log::warn("resumed from ", options_.journal_file.string(), ": ", next / cycle_steps_,
            " cycle(s) computed again; the run goes on at step ", next);
  return next;
}

int OcNode::run() {
  const std::uint32_t final_step = scenario_.final_step();
  std::vector<ifom::msg::VehicleState> states;
  const std::uint32_t first_step = options_.resume ? resume_from_journal() : 0;
  // Cycle by cycle on the grid 0, N, 2N, ... (N = cycle_steps_): the states of the
  // cycle's step and the requests made by then in, the outputs hold from the next cycle.
  for (std::uint32_t step = first_step; step <= final_step; step += cycle_steps_) {
    if (injected_ && step >= injected_->step) { // at the first cycle at or after it
      return dds::carry_out(*injected_, reporter_, &switch_writer_, &section_writer_,
                            &route_writer_, &authority_writer_, &neighbour_writer_);
    }
    const double timeout_s = dds::input_timeout_s(options_, step, dds::NodeRole::observer);
    if (const auto exit = fleet_.wait_or_fail(step, timeout_s, reporter_, states)) {
      return *exit;
    }
    if (const auto exit = wait_for_requests(step)) {
      return *exit;
    }
    auto due = take_due_requests(step);
    run_cycle(step, states, due, true);
    journal_cycle(step, states, due);
    reporter_.running(step);
  }
  return dds::finish_run(reporter_, final_step, &switch_writer_, &section_writer_, &route_writer_,
                         &authority_writer_, &neighbour_writer_);
}

} // namespace ifom::oc
