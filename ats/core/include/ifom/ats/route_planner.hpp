// Route setting: the ATS asks the OC for a route at every switch a vehicle's run passes
// (the through path too: the OC's movement authority ends before every switch not set
// and locked for the vehicle). Pure core (no DDS, no OC headers): the node feeds it what
// it knows of the fleet each step and the OC's answers, and sends the requests it
// returns.
//
// Rules (ats/README.md "Route setting"):
// 1. For a vehicle with a run (moving_on), every route entry along its way whose
//    entry_m - front_m <= request_distance_m: from its front on its own track (entry_m
//    >= front_m - kEntryTolerance_m: a front standing at the entry counts as ahead), at
//    each entry the route it takes there (rule 2) leading on (the through route along
//    the same track, a diverging one onto its to_track from join_m); it stops at an
//    entry its destination lies before (same track, destination_m < entry_m). Tracks
//    side by side share the chainage, so entry_m - front_m is the distance along its way.
// 2. The route at that entry: the one leading to the destination track when that is
//    another track; else the through route (to_track == from_track); else the one onto
//    the main track (a side track's exit). The first in the line's order; none: nothing
//    (a note).
// 3. Each (vehicle, route) is asked once. After `refused` (or `released` before the
//    vehicle passed) it is asked again retry_s after that answer at the earliest; after
//    `set_and_locked` nothing more. The planner forgets a vehicle's routes once they are
//    no longer on its way ahead (passed, or it changed track), so a later pass asks
//    again. A front between the entry and the junction (leave_m) of a diverging route it
//    asked for (not refused) is still on that route: its way goes on from the junction
//    on the route's to_track, nothing is asked on the track it is leaving.
// 4. A vehicle does not ask while another vehicle with a run stands or runs between it
//    and the entry on its track and takes another route there: that one goes first
//    (asking both ways at once could lock the switch for the vehicle behind, and the one
//    ahead would wait for it for ever). Vehicles taking the same route (a formation's
//    members) ask together.
// 5. Deterministic: the output depends only on the construction and the calls; the
//    requests of a step come by vehicle id, then route id.
#pragma once

#include "ifom/common/config.hpp"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace ifom::ats {

// What the ATS knows of a vehicle this step.
struct PlannedVehicle {
  std::string id;
  std::string track_id;          // track its front is on
  double front_m{};              // front chainage on track_id [m]
  double speed_mps{};            // [m/s] (informational: the rules use a fixed distance)
  bool moving_on{false};         // has a run: in service or dispatched (not INACTIVE,
                                 // not at its destination)
  std::string destination_track; // track its run ends on
  double destination_m{};        // front stopping point there [m]
};

// A SET request for the OC (RouteRequest with action SET).
struct PlannedRequest {
  std::string route_id;
  std::string vehicle_id;
  std::string from_track;
  std::string to_track;
  bool operator==(const PlannedRequest &) const = default;
};

// The OC's answer about a route for a vehicle (RouteStatus). requested: accepted, its
// switches still move (nothing to do, the planner waits for set_and_locked).
enum class PlannedRouteState { requested, set_and_locked, refused, released };

// A route the planner follows for a vehicle (for reports and tests).
struct TrackedRoute {
  enum class State {
    asked,          // sent, no final answer yet (none, or requested)
    waiting_retry,  // refused, or released before the vehicle passed: asked again at retry_at_s
    set_and_locked, // nothing more to send
  };
  std::string vehicle_id;
  std::string route_id;
  State state{State::asked};
  double retry_at_s{}; // waiting_retry: the earliest time it is asked again [s]
  bool operator==(const TrackedRoute &) const = default;
};

class RoutePlanner {
public:
  // request_distance_m: a vehicle asks when its front is this close to the entry [m],
  // >= 0; retry_s: time after a refusal before it asks again [s], >= 0. Throws
  // std::invalid_argument on a negative or non-finite value. Keeps a copy of the line's
  // routes and main track id.
  RoutePlanner(const config::Line &line, double request_distance_m, double retry_s);

  // The requests to send now, at simulated time t_s [s], by vehicle id then route id
  // (a vehicle may ask for several routes along its way in one step).
  // A vehicle listed twice counts once (its first entry); a vehicle not listed keeps
  // what the planner knows of it.
  std::vector<PlannedRequest> step(double t_s, const std::vector<PlannedVehicle> &vehicles);

  // An answer of the OC as it arrives, at simulated time t_s [s]. An answer about a
  // route the planner does not follow for that vehicle (forgotten, or never asked) is
  // ignored.
  void on_status(const std::string &route_id, const std::string &vehicle_id,
                 PlannedRouteState state, double t_s);

  // What it follows, by vehicle id then route id.
  std::vector<TrackedRoute> tracked() const;
  // Notes of the last step: a vehicle at an entry with no route to take ("V1: no route
  // at 1100 m on MAIN towards DEPOT-X"), once per approach.
  const std::vector<std::string> &notes() const { return notes_; }

  // A front this close behind an entry still counts as before it [m].
  static constexpr double kEntryTolerance_m = 1e-3;

private:
  struct RouteRecord {
    TrackedRoute::State state{TrackedRoute::State::asked};
    double retry_at_s{};
  };
  // What the planner knows of one vehicle: the routes along its way it asked for.
  struct VehicleRecord {
    std::map<std::string, RouteRecord> routes;
    std::set<std::string> noted; // entries ("track@chainage") noted without a route
  };

  const config::Route *find_route(const std::string &route_id) const;
  // The first entry on track_id at or beyond from_m (beyond it when !inclusive), not of
  // a route over a switch of `through` (the route the way came through, may be null);
  // false when none.
  bool next_entry(const std::string &track_id, double from_m, bool inclusive,
                  const config::Route *through, double &entry_m) const;
  // The diverging route the vehicle asked for whose [entry_m, leave_m] holds the front;
  // nullptr when none.
  const config::Route *committed(const PlannedVehicle &vehicle, const VehicleRecord &record) const;
  // The route to take at the entry (rule 2); nullptr when none.
  const config::Route *choose(const PlannedVehicle &vehicle, double entry_m) const;
  // Rule 4: another vehicle with a run between it and the route's entry goes another way.
  bool behind_another_way(const PlannedVehicle &vehicle, const config::Route &route,
                          const std::vector<PlannedVehicle> &vehicles) const;

  std::vector<config::Route> routes_;
  std::string main_track_id_;
  double request_distance_m_;
  double retry_s_;
  std::map<std::string, VehicleRecord> vehicles_;
  std::vector<std::string> notes_;
};

const char *to_string(PlannedRouteState state);

} // namespace ifom::ats
