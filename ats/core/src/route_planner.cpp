#include "ifom/ats/route_planner.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

namespace ifom::ats {
namespace {

// A retry falls due when the time is this close to it: simulated times are sums of
// many periods and not exact [s].
constexpr double kTimeEpsilon_s = 1e-9;

std::string metres(double value_m) {
  std::ostringstream text;
  text << value_m << " m";
  return text.str();
}

} // namespace

RoutePlanner::RoutePlanner(const config::Line &line, double request_distance_m, double retry_s)
    : routes_(line.routes), main_track_id_(line.main_track_id),
      request_distance_m_(request_distance_m), retry_s_(retry_s) {
  if (!std::isfinite(request_distance_m) || request_distance_m < 0.0) {
    throw std::invalid_argument("route planner: request distance must be finite and >= 0 m");
  }
  if (!std::isfinite(retry_s) || retry_s < 0.0) {
    throw std::invalid_argument("route planner: retry time must be finite and >= 0 s");
  }
}

const config::Route *RoutePlanner::find_route(const std::string &route_id) const {
  for (const auto &route : routes_) {
    if (route.id == route_id) {
      return &route;
    }
  }
  return nullptr;
}

bool RoutePlanner::next_entry(const std::string &track_id, double from_m, bool inclusive,
                              const config::Route *through, double &entry_m) const {
  entry_m = std::numeric_limits<double>::infinity();
  for (const auto &route : routes_) {
    if (route.from_track == track_id &&
        (inclusive ? route.entry_m >= from_m - kEntryTolerance_m : route.entry_m > from_m) &&
        (through == nullptr || !config::share_a_switch(route, *through))) {
      entry_m = std::min(entry_m, route.entry_m);
    }
  }
  return entry_m != std::numeric_limits<double>::infinity();
}

const config::Route *RoutePlanner::committed(const PlannedVehicle &vehicle,
                                             const VehicleRecord &record) const {
  for (const auto &[route_id, route_record] : record.routes) {
    const config::Route *route = find_route(route_id);
    if (route != nullptr && route_record.state != TrackedRoute::State::waiting_retry &&
        route->from_track != route->to_track && route->from_track == vehicle.track_id &&
        route->entry_m - kEntryTolerance_m <= vehicle.front_m &&
        vehicle.front_m <= route->leave_m) {
      return route;
    }
  }
  return nullptr;
}

const config::Route *RoutePlanner::choose(const PlannedVehicle &vehicle, double entry_m) const {
  std::vector<const config::Route *> here;
  for (const auto &route : routes_) {
    if (route.from_track == vehicle.track_id && route.entry_m == entry_m) {
      here.push_back(&route);
    }
  }
  if (vehicle.destination_track != vehicle.track_id) {
    for (const auto *route : here) {
      if (route->to_track == vehicle.destination_track) {
        return route;
      }
    }
  }
  for (const auto *route : here) {
    if (route->to_track == route->from_track) {
      return route;
    }
  }
  if (vehicle.track_id != main_track_id_) {
    for (const auto *route : here) {
      if (route->to_track == main_track_id_) {
        return route;
      }
    }
  }
  return nullptr;
}

bool RoutePlanner::behind_another_way(const PlannedVehicle &vehicle, const config::Route &route,
                                      const std::vector<PlannedVehicle> &vehicles) const {
  return std::any_of(vehicles.begin(), vehicles.end(), [&](const PlannedVehicle &other) {
    if (other.id == vehicle.id || !other.moving_on || other.track_id != vehicle.track_id ||
        other.front_m <= vehicle.front_m || other.front_m > route.entry_m + kEntryTolerance_m) {
      return false;
    }
    const config::Route *theirs = choose(other, route.entry_m);
    return theirs != nullptr && theirs->id != route.id;
  });
}

std::vector<PlannedRequest> RoutePlanner::step(double t_s,
                                               const std::vector<PlannedVehicle> &vehicles) {
  notes_.clear();
  std::vector<const PlannedVehicle *> order;
  order.reserve(vehicles.size());
  for (const auto &vehicle : vehicles) {
    order.push_back(&vehicle);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const PlannedVehicle *a, const PlannedVehicle *b) { return a->id < b->id; });

  std::vector<PlannedRequest> requests;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const PlannedVehicle &vehicle = *order[i];
    if (i > 0 && order[i - 1]->id == vehicle.id) {
      continue; // listed twice: the first counts
    }
    if (!vehicle.moving_on) {
      vehicles_.erase(vehicle.id); // no run: nothing to ask, nothing to follow
      continue;
    }
    VehicleRecord &record = vehicles_[vehicle.id];
    std::set<std::string> wanted; // the routes along its way within the distance
    std::set<std::string> seen;   // the entries it met ("track@chainage")
    // Along its way: from its front on its track, or from the junction of the diverging
    // route it is on (between that route's entry and junction).
    PlannedVehicle at = vehicle;
    double from_m = vehicle.front_m;
    bool inclusive = true;
    // The route its way came through: the other routes of its switches are behind it.
    const config::Route *through = committed(vehicle, record);
    if (through != nullptr) {
      wanted.insert(through->id);
      at.track_id = through->to_track;
      from_m = through->join_m;
    }
    for (std::size_t hop = 0; hop <= routes_.size(); ++hop) {
      double entry_m{};
      if (!next_entry(at.track_id, from_m, inclusive, through, entry_m) ||
          entry_m - vehicle.front_m > request_distance_m_) {
        break;
      }
      if (at.destination_track == at.track_id && at.destination_m < entry_m) {
        break; // its run ends before the entry
      }
      const std::string key = at.track_id + "@" + metres(entry_m);
      seen.insert(key);
      const config::Route *route = choose(at, entry_m);
      if (route == nullptr) {
        if (record.noted.insert(key).second) {
          notes_.push_back(vehicle.id + ": no route at " + metres(entry_m) + " on " + at.track_id +
                           " towards " + vehicle.destination_track);
        }
        break;
      }
      if (hop == 0 && behind_another_way(at, *route, vehicles)) {
        break; // first the vehicle ahead of it at this entry, which goes another way
      }
      wanted.insert(route->id);
      const auto tracked = record.routes.find(route->id);
      bool ask = false;
      if (tracked == record.routes.end()) {
        record.routes[route->id] = RouteRecord{};
        ask = true;
      } else if (tracked->second.state == TrackedRoute::State::waiting_retry &&
                 t_s + kTimeEpsilon_s >= tracked->second.retry_at_s) {
        tracked->second = RouteRecord{};
        ask = true;
      }
      if (ask) {
        requests.push_back({route->id, vehicle.id, route->from_track, route->to_track});
      }
      through = route;
      if (route->to_track == at.track_id) {
        from_m = entry_m;
        inclusive = false;
      } else {
        at.track_id = route->to_track;
        from_m = route->join_m;
        inclusive = true;
      }
    }
    // Passed (or no longer on its way): forgotten, a later pass asks again.
    for (auto it = record.routes.begin(); it != record.routes.end();) {
      it = wanted.count(it->first) ? std::next(it) : record.routes.erase(it);
    }
    for (auto it = record.noted.begin(); it != record.noted.end();) {
      it = seen.count(*it) ? std::next(it) : record.noted.erase(it);
    }
  }
  std::stable_sort(
      requests.begin(), requests.end(), [](const PlannedRequest &a, const PlannedRequest &b) {
        return a.vehicle_id != b.vehicle_id ? a.vehicle_id < b.vehicle_id : a.route_id < b.route_id;
      });
  return requests;
}

void RoutePlanner::on_status(const std::string &route_id, const std::string &vehicle_id,
                             PlannedRouteState state, double t_s) {
  const auto vehicle = vehicles_.find(vehicle_id);
  if (vehicle == vehicles_.end()) {
    return;
  }
  const auto tracked = vehicle->second.routes.find(route_id);
  if (tracked == vehicle->second.routes.end()) {
    return;
  }
  RouteRecord &record = tracked->second;
  switch (state) {
  case PlannedRouteState::requested:
    break; // accepted, its switches move: wait for set_and_locked
  case PlannedRouteState::set_and_locked:
    if (record.state == TrackedRoute::State::asked) {
      record.state = TrackedRoute::State::set_and_locked;
    }
    break;
  case PlannedRouteState::refused:
    if (record.state == TrackedRoute::State::asked) {
      record.state = TrackedRoute::State::waiting_retry;
      record.retry_at_s = t_s + retry_s_;
    }
    break;
  case PlannedRouteState::released:
    if (record.state != TrackedRoute::State::waiting_retry) {
      record.state = TrackedRoute::State::waiting_retry; // released before it passed
      record.retry_at_s = t_s + retry_s_;
    }
    break;
  }
}

std::vector<TrackedRoute> RoutePlanner::tracked() const {
  std::vector<TrackedRoute> out;
  for (const auto &[vehicle_id, record] : vehicles_) {
    for (const auto &[route_id, route_record] : record.routes) {
      out.push_back({vehicle_id, route_id, route_record.state, route_record.retry_at_s});
    }
  }
  return out;
}

const char *to_string(PlannedRouteState state) {
  switch (state) {
  case PlannedRouteState::requested:
    return "requested";
  case PlannedRouteState::set_and_locked:
    return "set_and_locked";
  case PlannedRouteState::refused:
    return "refused";
  case PlannedRouteState::released:
    return "released";
  }
  return "unknown";
}

} // namespace ifom::ats
