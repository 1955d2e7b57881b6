// Kc from the service actually run (issue 15, item 2), pure core (no DDS); the ATS's Kc
// with a service plan (without one: capacity_coefficient of mode_decision.hpp, from
// cycle_time_s). Per direction,
//   capacity_pph = (vehicles of the units that passed the direction's reference point in
//                  the last window_s) x vehicle_capacity_pax x 3600 / window_s,
//   Kc = capacity_pph / C_ref  [-],
// a formation of n vehicles passing once counting n vehicles' capacity on one path.
// Before one window has passed since the run's start, the window still counts from before
// the start (no unit passed then); the ATS fills that part with the fleet at the start
// (kc_from_start).
#pragma once

#include "ifom/ats/mode_decision.hpp"

#include <map>
#include <vector>

namespace ifom::ats {

struct ServiceCapacityParams {
  double window_s{};               // sliding window, > 0 (the plan's kc_window_s) [s]
  double vehicle_capacity_pax{};   // one vehicle's capacity, > 0 [passengers]
  double reference_capacity_pph{}; // C_ref, > 0 [passengers/h]
};

// Whether a front that moved from before_m to after_m (increasing chainage, one step)
// passed point_m: before_m < point_m <= after_m [m].
bool passes(double before_m, double after_m, double point_m);

struct ServiceCapacity {
  int units{};           // units that passed in the window [-]
  int vehicles{};        // their vehicles [-]
  double capacity_pph{}; // [passengers/h]
  double kc{};           // capacity_pph / C_ref [-]
};

// One vehicle's share of a direction's Kc from the service run, what adding or
// withdrawing one vehicle changes it by [-]: kc / vehicles_in_service when both are > 0
// (the measured Kc per vehicle in service; on a two-track circuit every vehicle in service
// passes both directions' reference points, so the caller counts the whole line's);
// before anything has run (Kc 0 or no vehicle in service) the estimate of one pass per
// window, vehicle_capacity_pax x 3600 / window_s / C_ref (a vehicle whose round trip is
// about the window, as on the two-track line: 915 s against 900 s).
double per_vehicle_kc(double kc, int vehicles_in_service, const ServiceCapacityParams &params);

// Kc of a direction at now_s from the measured one (ServiceCapacityMeter::at, the passes
// since the start): before one window has passed since the start, at least the estimate
// of the fleet at the start, vehicles_at_start x the one-pass-per-window estimate
// (per_vehicle_kc's); from one window on the measured Kc alone. So Kc does not start at 0
// with a fleet in service (which would call for vehicles before any could have passed)
// nor count a unit's first pass, just after the start, as a whole window's [-].
double kc_from_start(double measured_kc, double now_s, int vehicles_at_start,
                     const ServiceCapacityParams &params);

class ServiceCapacityMeter {
public:
  // Throws std::invalid_argument naming a parameter that is not finite and > 0.
  explicit ServiceCapacityMeter(const ServiceCapacityParams &params);

  // A unit of `vehicles` (>= 1) vehicles passed the reference point of the direction at
  // time_s, not before the direction's last pass [s]. Throws std::invalid_argument else.
  void record_pass(Direction direction, double time_s, int vehicles);

  // The units that passed in (now_s - window_s, now_s] [s].
  ServiceCapacity at(Direction direction, double now_s) const;
  const ServiceCapacityParams &params() const { return params_; }

private:
  struct Pass {
    double time_s;
    int vehicles;
  };
  ServiceCapacityParams params_;
  std::map<Direction, std::vector<Pass>> passes_;
};

} // namespace ifom::ats
