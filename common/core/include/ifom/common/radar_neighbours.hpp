// Which vehicles a radar may see in the next cycle (docs/design.md, "Radar neighbours").
// Pure, no I/O: the OC computes the sets from every vehicle's state at its cycle step
// C, and each plant reads the states of its set only, from step C + N_oc until the next
// cycle's set holds (at C + 2 N_oc); the plant computes the first set (steps 0..N_oc)
// from the scenario's start positions.
//
// A radar measures the nearest vehicle on its own track whose front is ahead of its
// front and whose rear is at most radar_range_m ahead of it (plant::Sensors::radar).
// The set is a superset of every vehicle that can be measured at any step of the
// horizon: every vehicle moves forward (increasing chainage) by at most
// d = v H + a_max H^2 / 2 in the horizon H (a_max from traction force, grade and tail
// wind, max_acceleration_mps2), so W can be measured by V only if
//   front_W > front_V - d_W,   rear_W <= front_V + d_V + range_V,
// and the tracks V and W can be on within d_V and d_W meet (a track changes only where
// the front crosses the leave_m of a route onto another track, track_following.hpp).
// Side tracks share the main track's chainage; the two tracks of a two-track line lie
// kilometres apart on it, so a vehicle on the other track is never in a set.
#pragma once

#include "ifom/common/config.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ifom {

// One vehicle at a cycle step.
struct NeighbourVehicle {
  std::string id;
  std::string track_id;
  double front_m{};   // front chainage [m]
  double length_m{};  // [m]
  double speed_mps{}; // >= 0 [m/s]
};

// A vehicle is kept in a set while it is within this much more than what would bring it
// in (a vehicle near the edge would otherwise enter and leave every cycle, and every
// entry replays its writer's history to the radar's reader) [m].
inline constexpr double kNeighbourHysteresis_m = 100.0;

// An upper bound of a vehicle's acceleration anywhere on the line: its full traction
// force, the steepest downhill grade and the air force of a tail wind on a vehicle at
// rest, on its empty mass without the rotating mass (every resistance and brake only
// decelerates) [m/s^2].
double max_acceleration_mps2(const config::VehicleParams &params, const config::Line &line,
                             const config::Environment &environment);

// The tracks a front on track_id at front_m can be on after running at most distance_m
// (routes' leave_m in (front_m, front_m + distance_m], whatever the switches' lie).
std::vector<std::string> reachable_tracks(const config::Line &line, const std::string &track_id,
                                          double front_m, double distance_m);

class RadarNeighbours {
public:
  // horizon_steps: how many steps after the states' step a set must cover [steps].
  RadarNeighbours(const config::Scenario &scenario, std::uint32_t horizon_steps);

  // The set of every vehicle (in the order of `vehicles`, which is the scenario's
  // order), each set in scenario order. A vehicle of the previous call's set stays while
  // it is within kNeighbourHysteresis_m more. Throws std::invalid_argument when
  // `vehicles` is not the scenario's vehicles in order.
  const std::vector<std::vector<std::string>> &
  update(const std::vector<NeighbourVehicle> &vehicles);

  // The vehicles as they stand at step 0 (start positions, at rest).
  static std::vector<NeighbourVehicle> at_start(const config::Scenario &scenario);

private:
  const config::Line &line_;
  std::vector<std::string> ids_;
  std::vector<double> range_m_;               // radar range per vehicle [m]
  std::vector<double> max_acceleration_mps2_; // per vehicle [m/s^2]
  double horizon_s_;
  std::vector<std::vector<std::string>> sets_;
};

} // namespace ifom
