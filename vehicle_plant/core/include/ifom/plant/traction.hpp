// Traction characteristic: constant force up to the base speed, constant power above.
// Over-speed protection is the VOBC's job, so the power limit holds up to any speed.
#pragma once

#include "ifom/common/config.hpp"

namespace ifom::plant {

// Base speed where the force limit meets the power limit: F_max = P_max / v [m/s].
double traction_base_speed_mps(const config::VehicleParams &params);

// Largest traction force at the wheel at speed_mps: min(F_max, P_max / v); F_max at
// and below standstill [N].
double traction_force_limit_N(const config::VehicleParams &params, double speed_mps);

// Traction force applied for a demand: min(max(demand, 0), limit(v)) [N].
double applied_traction_force_N(const config::VehicleParams &params, double demand_N,
                                double speed_mps);

} // namespace ifom::plant
