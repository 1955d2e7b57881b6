// OC core: the interlocking. Switches (position, throw in simulated time, lock), routes
// the ATS requests and the OC sets, locks and releases, and the movement authority of
// every vehicle. Pure: plain values in, plain values out, no DDS. The rules are in
// oc/README.md ("Locking rules", "Movement authority").
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/oc/occupancy.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ifom::oc {

enum class SwitchPosition { normal, reverse, moving };
enum class RouteAction { set, release };
// requested: accepted, its switches are held for it and some are still moving;
// set_and_locked: every switch in position and locked for it; refused: an answer only
// (the route's own state does not change); released: free again.
enum class RouteState { requested, set_and_locked, refused, released };

struct RouteRequest {
  std::string route_id;
  std::string vehicle_id;
  RouteAction action{RouteAction::set};
  std::string from_track; // empty: not checked; else must be the route's from_track
  std::string to_track;   // empty: not checked; else must be the route's to_track
};

// An answer to a request or a transition of a route's state.
struct RouteEvent {
  std::string route_id;
  std::string vehicle_id;
  RouteState state{RouteState::refused};
  std::string reason; // why refused or released; empty for requested and set_and_locked
};

struct SwitchReport {
  std::string switch_id;
  SwitchPosition position{SwitchPosition::normal};
  bool locked{false};           // in position and locked for a route that is set and locked
  std::string locked_for_route; // the route that holds it (also while it moves for it)
  bool occupied{false};         // a vehicle overlaps [position_m, position_m + length_m]
  bool operator==(const SwitchReport &) const = default;
};

// The end of a vehicle's movement authority: its front may run up to chainage limit_m
// on track track_id (oc/README.md, "Movement authority").
struct Authority {
  std::string vehicle_id;
  std::string track_id;
  double limit_m{}; // front chainage on track_id [m]
  bool operator==(const Authority &) const = default;
};

class Interlocking {
public:
  // vehicle_ids: the vehicles routes may be set for (the scenario's).
  Interlocking(const config::Line &line, std::vector<std::string> vehicle_ids);

  struct Changes {
    std::vector<RouteEvent> routes;     // in the order they happened
    std::vector<SwitchReport> switches; // those that changed (all on the first step)
    std::vector<Authority> authorities; // those that changed (all known on the first step)
  };

  // One step: switches move for dt_s (the simulated time since the previous call [s], 0
  // on the first), occupancy from `extents` (every vehicle whose state is known; a
  // vehicle not in it keeps its last extent), routes whose vehicle has passed are
  // released, `requests` are handled in order, routes whose switches are all in position
  // become set and locked, then the authorities are computed.
  Changes step(double dt_s, const std::vector<VehicleExtent> &extents,
               const std::vector<RouteRequest> &requests);

  const std::vector<SwitchReport> &switches() const { return reports_; }
  // requested or set_and_locked while held, released when free.
  RouteState route_state(const std::string &route_id) const;
  // The vehicles a route is held for, in the order they asked; empty when free.
  std::vector<std::string> route_vehicles(const std::string &route_id) const;
  // The last authority of a vehicle (none before its first extent).
  std::optional<Authority> authority(const std::string &vehicle_id) const;

private:
  struct SwitchRuntime {
    bool reverse{false};
    bool moving{false};
    bool target_reverse{false};
    double remaining_s{0.0};
    int holder{-1}; // index of the route holding it
    std::vector<std::string> occupants;
  };
  struct RouteRuntime {
    RouteState state{RouteState::released};
    std::vector<std::string> vehicles; // held for these (a formation's members, say)
  };
  // A stretch of one track that a vehicle covers.
  struct Piece {
    std::string track_id;
    double from_m{};
    double to_m{};
  };

  int route_index(const std::string &route_id) const;
  int switch_index(const std::string &switch_id) const;
  bool known_vehicle(const std::string &vehicle_id) const;
  std::vector<Piece> pieces(const VehicleExtent &extent) const;
  void compute_occupancy();
  void release_passed(std::vector<RouteEvent> &events);
  RouteEvent handle(const RouteRequest &request);
  RouteEvent set(const RouteRequest &request, int r);
  RouteEvent release(const RouteRequest &request, int r);
  bool holds(int r, const std::string &vehicle_id) const;
  std::string holders(int r) const; // "V1,V2"
  // Takes the vehicle off the route; the last one frees it (and its switches).
  void remove_vehicle(int r, const std::string &vehicle_id);
  std::string occupied_section(int r, const std::string &vehicle_id) const;
  Authority compute_authority(const VehicleExtent &extent) const;
  double track_length_m(const std::string &track_id) const;
  bool locked_for(int r, const std::string &vehicle_id) const;

  config::Line line_;
  std::vector<std::string> vehicle_ids_;
  std::vector<SwitchRuntime> switches_;
  std::vector<RouteRuntime> routes_;
  std::vector<VehicleExtent> extents_; // last known, one per vehicle seen
  std::vector<SwitchReport> reports_;
  std::vector<Authority> authorities_;
  bool first_step_{true};
};

// Distance from a front at front_m on track_id to the authority's limit, along the
// line [m]: limit_m - front_m on the same track; onto another track through the nearest
// route from track_id to it whose leave_m is not behind the front:
// (leave_m - front_m) + (limit_m - join_m), with leave_m - front_m a distance ahead
// (distance_ahead_m: on a circuit the front may be laps beyond leave_m). nullopt when no
// route leads there.
std::optional<double> distance_to_limit_m(const config::Line &line, const std::string &track_id,
                                          double front_m, const Authority &authority);

const char *to_string(RouteState state);

} // namespace ifom::oc
