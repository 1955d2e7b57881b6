#include "ifom/oc/interlocking.hpp"

#include "ifom/common/line_pieces.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace ifom::oc {
namespace {

// A throw ends when less than this is left of it (the sum of many steps of dt_s is not
// exact) [s].
constexpr double kThrowEpsilon_s = 1e-9;

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string position_word(bool reverse) {
  return reverse ? "reverse" : "normal";
}

RouteEvent refused(const RouteRequest &request, std::string reason) {
  return {request.route_id, request.vehicle_id, RouteState::refused, std::move(reason)};
}

} // namespace

const char *to_string(RouteState state) {
  switch (state) {
  case RouteState::requested:
    return "REQUESTED";
  case RouteState::set_and_locked:
    return "SET_AND_LOCKED";
  case RouteState::refused:
    return "REFUSED";
  case RouteState::released:
    return "RELEASED";
  }
  return "?";
}

Interlocking::Interlocking(const config::Line &line, std::vector<std::string> vehicle_ids)
    : line_(line), vehicle_ids_(std::move(vehicle_ids)), routes_(line_.routes.size()) {
  for (const auto &sw : line_.switches) {
    SwitchRuntime runtime;
    runtime.reverse = sw.initially_reverse;
    runtime.target_reverse = sw.initially_reverse;
    switches_.push_back(runtime);
  }
}

int Interlocking::route_index(const std::string &route_id) const {
  for (std::size_t r = 0; r < line_.routes.size(); ++r) {
    if (line_.routes[r].id == route_id) {
      return static_cast<int>(r);
    }
  }
  return -1;
}

int Interlocking::switch_index(const std::string &switch_id) const {
  for (std::size_t i = 0; i < line_.switches.size(); ++i) {
    if (line_.switches[i].id == switch_id) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

bool Interlocking::known_vehicle(const std::string &vehicle_id) const {
  return std::find(vehicle_ids_.begin(), vehicle_ids_.end(), vehicle_id) != vehicle_ids_.end();
}

// The chainage where the track ends (start_m + length_m: a side track's chainage may
// start elsewhere than 0), the danger point at the end of a track [m].
double Interlocking::track_length_m(const std::string &track_id) const {
  for (const auto &track : line_.tracks) {
    if (track.id == track_id) {
      return track.end_m();
    }
  }
  return 0.0;
}

bool Interlocking::holds(int r, const std::string &vehicle_id) const {
  const auto &vehicles = routes_[static_cast<std::size_t>(r)].vehicles;
  return std::find(vehicles.begin(), vehicles.end(), vehicle_id) != vehicles.end();
}

std::string Interlocking::holders(int r) const {
  std::string text;
  for (const auto &vehicle : routes_[static_cast<std::size_t>(r)].vehicles) {
    text += (text.empty() ? "" : ",") + vehicle;
  }
  return text;
}

bool Interlocking::locked_for(int r, const std::string &vehicle_id) const {
  return routes_[static_cast<std::size_t>(r)].state == RouteState::set_and_locked &&
         holds(r, vehicle_id);
}

RouteState Interlocking::route_state(const std::string &route_id) const {
  const int r = route_index(route_id);
  return r < 0 ? RouteState::released : routes_[static_cast<std::size_t>(r)].state;
}

std::vector<std::string> Interlocking::route_vehicles(const std::string &route_id) const {
  const int r = route_index(route_id);
  return r < 0 ? std::vector<std::string>{} : routes_[static_cast<std::size_t>(r)].vehicles;
}

std::optional<Authority> Interlocking::authority(const std::string &vehicle_id) const {
  for (const auto &a : authorities_) {
    if (a.vehicle_id == vehicle_id) {
      return a;
    }
  }
  return std::nullopt;
}

// The front's track from max(rear, join_m); a rear that is still behind the junction of
// a route locked for the vehicle covers the end of the route's from_track.
std::vector<Interlocking::Piece> Interlocking::pieces(const VehicleExtent &extent) const {
  for (std::size_t r = 0; r < line_.routes.size(); ++r) {
    const auto &route = line_.routes[r];
    if (route.from_track != route.to_track && route.to_track == extent.track_id &&
        extent.rear_m < route.join_m && locked_for(static_cast<int>(r), extent.vehicle_id)) {
      const double behind_m = route.join_m - extent.rear_m;
      return {{extent.track_id, route.join_m, extent.front_m},
              {route.from_track, route.leave_m - behind_m, route.leave_m}};
    }
  }
  return {{extent.track_id, extent.rear_m, extent.front_m}};
}

void Interlocking::compute_occupancy() {
  for (std::size_t i = 0; i < switches_.size(); ++i) {
    const auto &sw = line_.switches[i];
    auto &runtime = switches_[i];
    runtime.occupants.clear();
    for (const auto &extent : extents_) {
      for (const auto &piece : pieces(extent)) {
        if (piece.track_id == line_.main_track_id &&
            extent_overlaps(line_, piece.from_m, piece.to_m, sw.position_m,
                            sw.position_m + sw.length_m)) {
          runtime.occupants.push_back(extent.vehicle_id);
          break;
        }
      }
    }
  }
}

std::string Interlocking::occupied_section(int r, const std::string &vehicle_id) const {
  const auto extent = std::find_if(extents_.begin(), extents_.end(), [&](const VehicleExtent &e) {
    return e.vehicle_id == vehicle_id;
  });
  if (extent == extents_.end()) {
    return {};
  }
  const auto covered = pieces(*extent);
  for (const auto &section_id : line_.routes[static_cast<std::size_t>(r)].sections) {
    const auto section = std::find_if(line_.sections.begin(), line_.sections.end(),
                                      [&](const config::Section &s) { return s.id == section_id; });
    for (const auto &piece : covered) {
      if (section != line_.sections.end() && piece.track_id == section->track_id &&
          extent_overlaps(line_, piece.from_m, piece.to_m, section->start_m, section->end_m)) {
        return section_id;
      }
    }
  }
  return {};
}

void Interlocking::remove_vehicle(int r, const std::string &vehicle_id) {
  auto &runtime = routes_[static_cast<std::size_t>(r)];
  runtime.vehicles.erase(std::remove(runtime.vehicles.begin(), runtime.vehicles.end(), vehicle_id),
                         runtime.vehicles.end());
  if (!runtime.vehicles.empty()) {
    return;
  }
  runtime.state = RouteState::released;
  for (auto &sw : switches_) {
    if (sw.holder == r) {
      sw.holder = -1; // a switch still moving completes its throw
    }
  }
}

void Interlocking::release_passed(std::vector<RouteEvent> &events) {
  for (std::size_t r = 0; r < line_.routes.size(); ++r) {
    const auto &route = line_.routes[r];
    if (routes_[r].state != RouteState::set_and_locked) {
      continue;
    }
    const std::vector<std::string> vehicles = routes_[r].vehicles;
    for (const auto &vehicle_id : vehicles) {
      const bool passed =
          std::any_of(extents_.begin(), extents_.end(), [&](const VehicleExtent &extent) {
            return extent.vehicle_id == vehicle_id && extent.track_id == route.to_track &&
                   extent.rear_m >= route.exit_m;
          });
      if (passed) {
        remove_vehicle(static_cast<int>(r), vehicle_id);
        events.push_back({route.id, vehicle_id, RouteState::released,
                          "vehicle " + vehicle_id + " passed (rear beyond " +
                              number_text(route.exit_m) + " m on " + route.to_track + ")"});
      }
    }
  }
}

RouteEvent Interlocking::handle(const RouteRequest &request) {
  const int r = route_index(request.route_id);
  if (r < 0) {
    return refused(request, "unknown route '" + request.route_id + "'");
  }
  if (!known_vehicle(request.vehicle_id)) {
    return refused(request, "unknown vehicle '" + request.vehicle_id + "'");
  }
  const auto &route = line_.routes[static_cast<std::size_t>(r)];
  if ((!request.from_track.empty() && request.from_track != route.from_track) ||
      (!request.to_track.empty() && request.to_track != route.to_track)) {
    return refused(request, "route runs " + route.from_track + " to " + route.to_track + ", not " +
                                request.from_track + " to " + request.to_track);
  }
  return request.action == RouteAction::set ? set(request, r) : release(request, r);
}

RouteEvent Interlocking::set(const RouteRequest &request, int r) {
  const auto &route = line_.routes[static_cast<std::size_t>(r)];
  auto &runtime = routes_[static_cast<std::size_t>(r)];
  if (runtime.state != RouteState::released) {
    // Held already: another vehicle over the same path (a formation's next member)
    // joins it; a repeated request answers the state in force.
    if (!holds(r, request.vehicle_id)) {
      runtime.vehicles.push_back(request.vehicle_id);
    }
    return {route.id, request.vehicle_id, runtime.state, ""};
  }
  for (const auto &needed : route.switches) {
    const auto &sw = switches_[static_cast<std::size_t>(switch_index(needed.switch_id))];
    if (sw.holder >= 0) {
      const auto &other = line_.routes[static_cast<std::size_t>(sw.holder)];
      return refused(request, "switch " + needed.switch_id + " is locked for route " + other.id +
                                  " (" + holders(sw.holder) + ")");
    }
  }
  for (std::size_t o = 0; o < line_.routes.size(); ++o) {
    if (routes_[o].state == RouteState::released) {
      continue;
    }
    for (const auto &section : route.sections) {
      const auto &theirs = line_.routes[o].sections;
      if (std::find(theirs.begin(), theirs.end(), section) != theirs.end()) {
        return refused(request, "conflicting route " + line_.routes[o].id + " (" +
                                    holders(static_cast<int>(o)) + ") holds section " + section);
      }
    }
  }
  for (const auto &needed : route.switches) {
    const auto &sw = switches_[static_cast<std::size_t>(switch_index(needed.switch_id))];
    const bool in_place = !sw.moving && sw.reverse == needed.reverse;
    const bool heading = sw.moving && sw.target_reverse == needed.reverse;
    if (sw.moving && !heading) {
      return refused(request, "switch " + needed.switch_id + " is moving to " +
                                  position_word(sw.target_reverse));
    }
    if (!in_place && !heading && !sw.occupants.empty()) {
      return refused(request, "switch " + needed.switch_id + " is occupied by " +
                                  sw.occupants.front() + " and not " +
                                  position_word(needed.reverse));
    }
  }
  for (const auto &needed : route.switches) {
    const auto i = static_cast<std::size_t>(switch_index(needed.switch_id));
    auto &sw = switches_[i];
    sw.holder = r;
    const bool in_place = !sw.moving && sw.reverse == needed.reverse;
    if (!in_place && !sw.moving) {
      sw.moving = true;
      sw.target_reverse = needed.reverse;
      sw.remaining_s = line_.switches[i].throw_time_s;
    }
  }
  runtime.state = RouteState::requested;
  runtime.vehicles = {request.vehicle_id};
  return {route.id, request.vehicle_id, RouteState::requested, ""};
}

RouteEvent Interlocking::release(const RouteRequest &request, int r) {
  const auto &runtime = routes_[static_cast<std::size_t>(r)];
  if (runtime.state == RouteState::released) {
    return refused(request, "route is not set");
  }
  if (!holds(r, request.vehicle_id)) {
    return refused(request, "route is held for " + holders(r) + ", not " + request.vehicle_id);
  }
  const std::string section = occupied_section(r, request.vehicle_id);
  if (!section.empty()) {
    return refused(request, "vehicle " + request.vehicle_id + " occupies route section " + section);
  }
  remove_vehicle(r, request.vehicle_id);
  return {request.route_id, request.vehicle_id, RouteState::released, "released on request"};
}

// Walks ahead of the front over the routes set and locked for the vehicle (README).
Authority Interlocking::compute_authority(const VehicleExtent &extent) const {
  const double margin_m = line_.authority_margin_m;
  std::string track = extent.track_id;
  double x = extent.front_m;
  bool inclusive = true; // an entry at x itself is ahead (the front at a switch's start)
  // The route the walk came through: the other routes over its switches are behind (a
  // route out of a side track joins the main track where the through route over the
  // same switch begins).
  const config::Route *through = nullptr;
  for (std::size_t r = 0; r < line_.routes.size(); ++r) {
    const auto &route = line_.routes[r];
    if (route.from_track != route.to_track && route.from_track == track && route.entry_m <= x &&
        x <= route.leave_m && locked_for(static_cast<int>(r), extent.vehicle_id)) {
      track = route.to_track; // committed: the front is between the entry and the junction
      x = route.join_m;
      through = &route;
      break;
    }
  }
  // On a circuit the walk goes on along the main track into the next lap: the limit is
  // then in the running chainage of the front's lap (distance_to_limit_m).
  double lap_m = 0.0;
  for (std::size_t hop = 0; hop <= line_.routes.size(); ++hop) {
    double entry_m = std::numeric_limits<double>::infinity();
    for (const auto &route : line_.routes) {
      if (route.from_track == track && (inclusive ? route.entry_m >= x : route.entry_m > x) &&
          (through == nullptr || !config::share_a_switch(route, *through))) {
        entry_m = std::min(entry_m, route.entry_m);
      }
    }
    if (entry_m == std::numeric_limits<double>::infinity() && is_circuit(line_) &&
        track == line_.main_track_id && lap_m == 0.0) {
      lap_m = line_.length_m;
      x = 0.0;
      inclusive = true;
      --hop; // the wrap is no hop
      continue;
    }
    if (entry_m == std::numeric_limits<double>::infinity()) {
      // No danger point but the track's end; on a circuit's main track without one the
      // authority reaches a lap ahead, less the overrun allowance (distance_to_limit_m).
      return {extent.vehicle_id, track,
              lap_m > 0.0 ? extent.front_m + line_.length_m - kOverrunAllowance_m - margin_m
                          : track_length_m(track) - margin_m};
    }
    int taken = -1;
    for (std::size_t r = 0; r < line_.routes.size(); ++r) {
      const auto &route = line_.routes[r];
      if (route.from_track == track && route.entry_m == entry_m &&
          (through == nullptr || !config::share_a_switch(route, *through)) &&
          locked_for(static_cast<int>(r), extent.vehicle_id)) {
        taken = static_cast<int>(r);
      }
    }
    if (taken < 0) {
      return {extent.vehicle_id, track, entry_m + lap_m - margin_m};
    }
    const auto &route = line_.routes[static_cast<std::size_t>(taken)];
    through = &route;
    inclusive = route.from_track != route.to_track;
    x = inclusive ? route.join_m : route.entry_m;
    track = route.to_track;
  }
  return {extent.vehicle_id, track, x + lap_m}; // routes in a loop: it ends where it closes
}

Interlocking::Changes Interlocking::step(double dt_s, const std::vector<VehicleExtent> &extents,
                                         const std::vector<RouteRequest> &requests) {
  Changes changes;
  for (std::size_t i = 0; i < switches_.size(); ++i) {
    auto &sw = switches_[i];
    if (sw.moving) {
      sw.remaining_s -= dt_s;
      if (sw.remaining_s <= kThrowEpsilon_s) {
        sw.moving = false;
        sw.reverse = sw.target_reverse;
        sw.remaining_s = 0.0;
      }
    }
  }
  for (const auto &extent : extents) {
    const auto known = std::find_if(extents_.begin(), extents_.end(), [&](const VehicleExtent &e) {
      return e.vehicle_id == extent.vehicle_id;
    });
    if (known == extents_.end()) {
      extents_.push_back(extent);
    } else {
      *known = extent;
    }
  }
  compute_occupancy();
  release_passed(changes.routes);
  for (const auto &request : requests) {
    changes.routes.push_back(handle(request));
  }
  for (std::size_t r = 0; r < line_.routes.size(); ++r) {
    if (routes_[r].state != RouteState::requested) {
      continue;
    }
    const bool in_place =
        std::all_of(line_.routes[r].switches.begin(), line_.routes[r].switches.end(),
                    [&](const config::RouteSwitch &needed) {
                      const auto &sw =
                          switches_[static_cast<std::size_t>(switch_index(needed.switch_id))];
                      return !sw.moving && sw.reverse == needed.reverse;
                    });
    if (in_place) {
      routes_[r].state = RouteState::set_and_locked;
      for (const auto &vehicle_id : routes_[r].vehicles) {
        changes.routes.push_back({line_.routes[r].id, vehicle_id, RouteState::set_and_locked, ""});
      }
    }
  }

  for (std::size_t i = 0; i < switches_.size(); ++i) {
    const auto &sw = switches_[i];
    SwitchReport report;
    report.switch_id = line_.switches[i].id;
    report.position = sw.moving    ? SwitchPosition::moving
                      : sw.reverse ? SwitchPosition::reverse
                                   : SwitchPosition::normal;
    if (sw.holder >= 0) {
      report.locked_for_route = line_.routes[static_cast<std::size_t>(sw.holder)].id;
      report.locked = !sw.moving && routes_[static_cast<std::size_t>(sw.holder)].state ==
                                        RouteState::set_and_locked;
    }
    report.occupied = !sw.occupants.empty();
    if (first_step_) {
      reports_.push_back(report);
      changes.switches.push_back(report);
    } else if (!(reports_[i] == report)) {
      reports_[i] = report;
      changes.switches.push_back(report);
    }
  }

  for (const auto &extent : extents_) {
    const Authority next = compute_authority(extent);
    const auto known =
        std::find_if(authorities_.begin(), authorities_.end(),
                     [&](const Authority &a) { return a.vehicle_id == next.vehicle_id; });
    if (known == authorities_.end()) {
      authorities_.push_back(next);
      changes.authorities.push_back(next);
    } else if (!(*known == next)) {
      *known = next;
      changes.authorities.push_back(next);
    }
  }
  first_step_ = false;
  return changes;
}

std::optional<double> distance_to_limit_m(const config::Line &line, const std::string &track_id,
                                          double front_m, const Authority &authority) {
  if (authority.track_id == track_id) {
    return distance_ahead_m(line, front_m, authority.limit_m, kOverrunAllowance_m);
  }
  // On a circuit the front is in its lap's running chainage (one or more laps beyond the
  // route's leave_m): the way to the junction is measured as every distance ahead is.
  std::optional<double> nearest;
  for (const auto &route : line.routes) {
    if (route.from_track != track_id || route.to_track != authority.track_id) {
      continue;
    }
    const double to_leave_m = distance_ahead_m(line, front_m, route.leave_m, kOverrunAllowance_m);
    if (to_leave_m >= 0.0 && (!nearest || to_leave_m < *nearest)) {
      nearest = to_leave_m + (authority.limit_m - route.join_m);
    }
  }
  return nearest;
}

} // namespace ifom::oc
