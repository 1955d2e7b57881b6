// Kc from the service actually run (issue 15, item 2), pure core (no DDS), not wired into
// the ATS yet: the ATS's Kc today is capacity_coefficient (mode_decision.hpp) from
// cycle_time_s. Here, per direction,
//   capacity_pph = (vehicles of the units that passed the direction's reference point in
//                  the last window_s) x vehicle_capacity_pax x 3600 / window_s,
//   Kc = capacity_pph / C_ref  [-],
// a formation of n vehicles passing once counting n vehicles' capacity on one path.
// Before one window has passed since the run's start, the window still counts from before
// the start (no unit passed then): Kc grows from 0 as the service builds up.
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

class ServiceCapacityMeter {
public:
  // Throws std::invalid_argument naming a parameter that is not finite and > 0.
  explicit ServiceCapacityMeter(const ServiceCapacityParams &params);

  // A unit of `vehicles` (>= 1) vehicles passed the reference point of the direction at
  // time_s, not before the direction's last pass [s]. Throws std::invalid_argument else.
  void record_pass(Direction direction, double time_s, int vehicles);

  // The units that passed in (now_s - window_s, now_s] [s].
  ServiceCapacity at(Direction direction, double now_s) const;

private:
  struct Pass {
    double time_s;
    int vehicles;
  };
  ServiceCapacityParams params_;
  std::map<Direction, std::vector<Pass>> passes_;
};

} // namespace ifom::ats
