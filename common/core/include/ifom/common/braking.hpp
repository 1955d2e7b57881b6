// What the brakes of one vehicle can do at its mass (docs/equations.md, "Brakes").
//
// The brake control asks for a rate (service_brake_deceleration_mps2,
// emergency_brake_deceleration_mps2: load-weighed, the same for every load). The force
// it gets is capped by the brake equipment (service_brake_max_force_N,
// emergency_brake_max_force_N) and by the adhesion of the rubber tyres on the concrete
// beam (tyre_adhesion_dry / _wet, chosen by the environment's surface), on the weight M g
// (every running tyre braked):
//   a_capability = min(a, F_max / (delta M), mu M g / (delta M)),  F = delta M a_capability.
// A heavier vehicle therefore decelerates less once its equipment limit binds. The plant
// applies these forces; the VOBC's protection (Eq. 9, the EB curves), its braking curves
// and the report's Eq. 9 use the same capability, from the same functions.
#pragma once

#include "ifom/common/config.hpp"

#include <optional>

namespace ifom::vehicle {

// The tyre adhesion coefficient on the surface, none if the vehicle file gives none [-].
std::optional<double> tyre_adhesion(const config::VehicleParams &params,
                                    config::SurfaceCondition surface);

// min(delta M a_sb, F_sb,max, mu M g): the largest service brake force at mass_kg [N].
double service_brake_force_limit_N(const config::VehicleParams &params, double mass_kg,
                                   const config::Environment &environment);
// min(delta M a_e, F_e,max, mu M g): the emergency brake force at mass_kg [N].
double emergency_brake_force_N(const config::VehicleParams &params, double mass_kg,
                               const config::Environment &environment);

// The decelerations the brakes give the vehicle at mass_kg; the rates themselves when no
// limit is given [m/s^2].
struct BrakeCapability {
  double service_mps2{};
  double emergency_mps2{};
};
BrakeCapability brake_capability(const config::VehicleParams &params, double mass_kg,
                                 const config::Environment &environment);

// The parameters with service_brake_deceleration_mps2 and
// emergency_brake_deceleration_mps2 replaced by the capability at mass_kg: the vehicle
// as loaded, for code that brakes with, or supervises, those rates.
config::VehicleParams at_mass(const config::VehicleParams &params, double mass_kg,
                              const config::Environment &environment);

} // namespace ifom::vehicle
