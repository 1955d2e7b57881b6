#include "ifom/common/track_following.hpp"

#include "ifom/common/line_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ifom {
namespace {

SwitchLie lie_of(const std::map<std::string, SwitchLie> &lies, const std::string &id) {
  const auto it = lies.find(id);
  return it == lies.end() ? SwitchLie::normal : it->second;
}

bool lies_for(const config::Route &route, const std::map<std::string, SwitchLie> &lies) {
  return std::all_of(
      route.switches.begin(), route.switches.end(), [&](const config::RouteSwitch &s) {
        return lie_of(lies, s.switch_id) == (s.reverse ? SwitchLie::reverse : SwitchLie::normal);
      });
}

} // namespace

TrackMove follow_track(const config::Line &line, const std::string &track_id, double prev_front_m,
                       double front_m, const std::map<std::string, SwitchLie> &lies) {
  TrackMove move{track_id, {}};
  // On a circuit a step across the wrap runs from behind chainage 0 of the front's lap.
  if (is_circuit(line) && front_m < prev_front_m) {
    prev_front_m -= line.length_m;
  }
  // What the front crosses, in chainage order: the entries of switch areas (checked) and
  // the junctions of routes onto another track (taken when their switches lie for them).
  struct Crossing {
    double at_m;
    const config::Route *route; // the junction's route; nullptr for an entry
  };
  std::vector<Crossing> crossings;
  for (const auto &route : line.routes) {
    if (route.entry_m > prev_front_m && route.entry_m <= front_m) {
      crossings.push_back({route.entry_m, nullptr});
    }
    if (route.to_track != route.from_track && route.leave_m > prev_front_m &&
        route.leave_m <= front_m) {
      crossings.push_back({route.leave_m, &route});
    }
  }
  // At one chainage the entries come first: a route out of a side track joins the main
  // track where the through route over the same switch begins.
  std::stable_sort(crossings.begin(), crossings.end(), [](const Crossing &a, const Crossing &b) {
    return a.at_m != b.at_m ? a.at_m < b.at_m : (a.route == nullptr && b.route != nullptr);
  });
  for (const auto &crossing : crossings) {
    if (crossing.route != nullptr) {
      const auto &route = *crossing.route;
      if (route.from_track == move.track_id && lies_for(route, lies)) {
        if (std::abs(route.join_m - route.leave_m) > 1e-9) {
          move.fault = "route " + route.id + " changes chainage (join_m != leave_m): not supported";
          return move;
        }
        move.track_id = route.to_track;
      }
      continue;
    }
    bool any = false;
    bool fits = false;
    for (const auto &route : line.routes) {
      if (route.from_track != move.track_id || route.entry_m != crossing.at_m) {
        continue;
      }
      any = true;
      for (const auto &s : route.switches) {
        if (lie_of(lies, s.switch_id) == SwitchLie::moving) {
          move.fault = "passed switch " + s.switch_id + " while it was moving";
          return move;
        }
      }
      fits = fits || lies_for(route, lies);
    }
    if (any && !fits) {
      move.fault = "passed a switch set against it at " + std::to_string(crossing.at_m) + " m on " +
                   move.track_id;
      return move;
    }
  }
  return move;
}

} // namespace ifom
