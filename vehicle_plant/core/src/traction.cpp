#include "ifom/plant/traction.hpp"

#include <algorithm>

namespace ifom::plant {

double traction_base_speed_mps(const config::VehicleParams &params) {
  return params.max_traction_power_W / params.max_traction_force_N;
}

double traction_force_limit_N(const config::VehicleParams &params, double speed_mps) {
  if (speed_mps <= traction_base_speed_mps(params)) {
    return params.max_traction_force_N;
  }
  return params.max_traction_power_W / speed_mps;
}

double applied_traction_force_N(const config::VehicleParams &params, double demand_N,
                                double speed_mps) {
  return std::min(std::max(demand_N, 0.0), traction_force_limit_N(params, speed_mps));
}

} // namespace ifom::plant
