// Passengers on the platforms and in the vehicles of a service plan (issue 15, item 3).
// Pure core (no DDS); the ATS calls arrive() every cycle and stop() when a unit stands at
// a platform, and hands the loads to the vehicles (ats/README.md, "Passengers").
//
// Passengers are whole numbers, made deterministic without a random generator: each
// platform accumulates its arrival rate x time and releases a passenger whenever the
// accumulated amount passes a whole one (the fraction carries over). So every passenger
// is counted exactly (arrived = boarded + waiting, boarded = alighted + on board, as
// integers at every instant) and has an arrival time for its waiting time, and the same
// inputs give the same passengers, run after run.
//
// Arrivals: a platform of direction d receives Kp_d x C_ref / 3600 x w / W_d passengers
// per second (Kp_d the forecast in force [-], C_ref reference_capacity_pph
// [passengers/h], w its arrival weight, W_d the sum over d's platforms); none without a
// forecast. They queue first come, first served.
// A stop of a unit (its vehicles front to back) at a platform: in each vehicle,
// round(on board x a / A) alight (a the station's alighting weight, A the sum over it and
// the direction's stations still ahead; all alight at the direction's last station); then
// the queue boards, each passenger into the vehicle with the most room, up to each
// vehicle's free capacity (seated_pax + standing_pax) and to what its doors can move
// within the band's dwell_max_s (door_flow_pax_per_s x doors_per_vehicle x (dwell_max_s -
// door_overhead_s), alighting first). Those still waiting are left behind by the unit.
// The dwell is door_overhead_s + the largest (alighted + boarded) / (door flow x doors)
// of the unit's vehicles, clamped to [dwell_min_s, dwell_max_s]. A vehicle's load is its
// passengers x mass_per_passenger_kg.
#pragma once

#include "ifom/common/config.hpp"

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ifom::ats {

// What one platform saw over the run.
struct PlatformRecord {
  std::int64_t arrived{};      // [passengers]
  std::int64_t boarded{};      // [passengers]
  std::int64_t alighted{};     // [passengers]
  std::int64_t left_behind{};  // passengers still waiting when a unit left, summed over stops
  std::vector<double> waits_s; // each boarded passenger's wait, in boarding order [s]
};

// The mean and the 95th percentile (nearest rank) of waits; 0 for none [s].
double mean_wait_s(const std::vector<double> &waits_s);
double percentile_95_wait_s(std::vector<double> waits_s);

// One vehicle at a stop.
struct VehicleAtStop {
  std::string vehicle_id;
  std::int64_t alighted{}; // [passengers]
  std::int64_t boarded{};  // [passengers]
  std::int64_t on_board{}; // after the stop [passengers]
  double load_kg{};        // on_board x mass_per_passenger_kg [kg]
};

struct StopResult {
  std::vector<VehicleAtStop> vehicles; // front to back, as given
  std::int64_t left_behind{};          // still waiting when the unit leaves [passengers]
  double dwell_s{};                    // within the band's bounds [s]
};

// An early unit is held: its dwell is the passengers' dwell plus how early it is [s],
// at most dwell_max_s (the plan's bounds; the passengers' dwell is already within them).
double held_dwell_s(double passenger_dwell_s, double early_s,
                    const config::ServiceBandDirection &bounds);

class PassengerModel {
public:
  // The plan's stations on `line` (the loader checked them); C_ref > 0 [passengers/h].
  // Throws std::invalid_argument for a station the line does not have or C_ref <= 0.
  PassengerModel(const config::ServicePlan &plan, const config::Line &line,
                 double reference_capacity_pph);

  // Arrivals over the last dt_s (> 0) up to now_s at every platform, with the Kp in force
  // per direction (none: no arrivals in that direction).
  void arrive(double now_s, double dt_s, std::optional<double> kp_up,
              std::optional<double> kp_down);

  // A unit (vehicle ids front to back, each in at most one unit) stops at station_id at
  // now_s under the band's dwell bounds. A vehicle not seen before is empty. A unit
  // leaving service (leaving_service) empties: every passenger alights, none boards.
  // Throws std::invalid_argument for an unknown station or an empty unit.
  StopResult stop(const std::string &station_id, double now_s, const std::vector<std::string> &unit,
                  const config::ServiceBandDirection &bounds, bool leaving_service = false);

  std::int64_t on_board(const std::string &vehicle_id) const; // 0 if never seen
  std::int64_t waiting(const std::string &station_id) const;
  const PlatformRecord &record(const std::string &station_id) const; // throws if unknown

  // Totals over every platform and vehicle [passengers].
  std::int64_t arrived() const;
  std::int64_t boarded() const;
  std::int64_t alighted() const;
  std::int64_t waiting() const;
  std::int64_t on_board() const;

private:
  struct Platform {
    std::string station_id;
    int direction{};            // +1 up, -1 down
    double arrival_share{};     // w / W_d [-]
    double alighting_weight{};  // [-]
    double alighting_ahead{};   // this one's and the stations' still ahead in its direction [-]
    bool last{};                // the direction's last station: every passenger alights
    double accumulated{};       // arrivals not yet whole [passengers]
    std::deque<double> queue_s; // arrival times of those waiting, first first [s]
    PlatformRecord record;
  };
  template <typename Platforms>
  static auto &find_platform(Platforms &platforms, const std::string &station_id);
  Platform &platform(const std::string &station_id);
  const Platform &platform(const std::string &station_id) const;

  config::ServiceParams params_;
  double reference_capacity_pph_{};
  std::vector<Platform> platforms_;
  std::map<std::string, std::int64_t> on_board_;
};

} // namespace ifom::ats
