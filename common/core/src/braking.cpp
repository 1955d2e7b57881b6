#include "ifom/common/braking.hpp"

#include "ifom/common/resistance.hpp"

#include <algorithm>

namespace ifom::vehicle {

namespace {

// min(a, F_max / (delta M), mu M g / (delta M)) [m/s^2]; without limits the rate itself.
double capability_mps2(const config::VehicleParams &params, double mass_kg,
                       const config::Environment &environment, double rate_mps2,
                       const std::optional<double> &equipment_limit_N) {
  const double effective_kg = effective_mass_kg(params, mass_kg);
  double deceleration_mps2 = rate_mps2;
  if (equipment_limit_N) {
    deceleration_mps2 = std::min(deceleration_mps2, *equipment_limit_N / effective_kg);
  }
  if (const std::optional<double> mu = tyre_adhesion(params, environment.surface)) {
    deceleration_mps2 =
        std::min(deceleration_mps2, *mu * mass_kg * environment.gravity_mps2 / effective_kg);
  }
  return deceleration_mps2;
}

} // namespace

std::optional<double> tyre_adhesion(const config::VehicleParams &params,
                                    config::SurfaceCondition surface) {
  return surface == config::SurfaceCondition::wet ? params.tyre_adhesion_wet
                                                  : params.tyre_adhesion_dry;
}

BrakeCapability brake_capability(const config::VehicleParams &params, double mass_kg,
                                 const config::Environment &environment) {
  return {capability_mps2(params, mass_kg, environment, params.service_brake_deceleration_mps2,
                          params.service_brake_max_force_N),
          capability_mps2(params, mass_kg, environment, params.emergency_brake_deceleration_mps2,
                          params.emergency_brake_max_force_N)};
}

double service_brake_force_limit_N(const config::VehicleParams &params, double mass_kg,
                                   const config::Environment &environment) {
  return effective_mass_kg(params, mass_kg) *
         brake_capability(params, mass_kg, environment).service_mps2;
}

double emergency_brake_force_N(const config::VehicleParams &params, double mass_kg,
                               const config::Environment &environment) {
  return effective_mass_kg(params, mass_kg) *
         brake_capability(params, mass_kg, environment).emergency_mps2;
}

config::VehicleParams at_mass(const config::VehicleParams &params, double mass_kg,
                              const config::Environment &environment) {
  config::VehicleParams loaded = params;
  const BrakeCapability capability = brake_capability(params, mass_kg, environment);
  loaded.service_brake_deceleration_mps2 = capability.service_mps2;
  loaded.emergency_brake_deceleration_mps2 = capability.emergency_mps2;
  return loaded;
}

} // namespace ifom::vehicle
