// Running resistance of a straddle-type vehicle, Eq. 13-21 of the seed paper (Du et
// al., Section 4.1), one pure function per term. Every force is in newtons and is
// positive when it opposes forward motion. Readings of the paper's typos are in
// docs/equations.md, section "Longitudinal dynamics".
//
// The shared vehicle model: the plant computes the true resistance with it, the VOBC
// its on-board estimate (ForceAllocator), from the same parameters.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/line_geometry.hpp"

namespace ifom::vehicle {

// The terms of Eq. 21 that a running vehicle feels, except the inertia of Eq. 19
// (which is the effective mass, see effective_mass_kg). Positive opposes motion [N].
struct ResistanceBreakdown {
  double rolling_N{};          // Eq. 13 [N]
  double air_N{};              // Eq. 14, negative with a tail wind faster than v [N]
  double grade_N{};            // Eq. 15, negative downhill [N]
  double curve_running_N{};    // Eq. 16 [N]
  double curve_horizontal_N{}; // Eq. 17 [N]
  double tunnel_N{};           // Eq. 20 [N]
  double total_N{};            // sum of the above [N]
};

// The vehicle's guide and stabilizing wheels, n_s and n_w of Eq. 13: the multibody
// block's per-bogie-side counts times 2 bogies times 2 sides (one entry of the vehicle
// file feeds both models; docs/equations.md, Eq. 13) [-].
int guide_wheel_count(const config::VehicleParams &params);
int stabilizing_wheel_count(const config::VehicleParams &params);

// Eq. 13 with the preloads read as forces:
//   F_f = (M g + n_s F_spre + n_w F_wpre) f,
// n_s guide (steering) wheels and n_w stabilizing wheels (above), each pressed on the
// beam by its preload. Value while moving; at standstill it bounds the static friction.
double rolling_resistance_N(const config::VehicleParams &params, double mass_kg,
                            double gravity_mps2);

// Eq. 14: F_w = C_D A rho v_w |v_w| / 2 with v_w = v + head wind; the sign follows v_w.
double air_resistance_N(const config::VehicleParams &params, const config::Environment &env,
                        double speed_mps);

// Eq. 15: F_s = M g S_n, S_n = grade (rise/run), negative downhill.
double grade_resistance_N(double mass_kg, double gravity_mps2, double grade);

// Eq. 16: F_ra = k_alpha alpha^2 with the running tyres' slip angle on a curve of
// radius r, alpha = bogie half wheelbase / r [rad]: the tyres' lateral force
// k_alpha alpha, inclined by alpha to the running direction, has a drag component
// k_alpha alpha^2. curve_radius_m == 0 means straight track (0 N).
double curve_running_resistance_N(const config::VehicleParams &params, double curve_radius_m);

// Eq. 17 with r the curve radius (the paper's "rolling radius of the horizontal tire"
// is a typo): F_rt = |M v^2/r cos(theta) - M g sin(theta)| f. The guide wheels carry
// the unbalanced lateral force in either direction, hence the absolute value.
// curve_radius_m == 0 means straight track: only the superelevation term remains
// (theta is 0 there on a consistent line).
double curve_horizontal_resistance_N(const config::VehicleParams &params, double mass_kg,
                                     double gravity_mps2, double speed_mps, double curve_radius_m,
                                     double superelevation_rad);

// Eq. 20: 0.00013 L_t is a specific resistance in N per kN of weight, L_t the length
// of the tunnel in m: F_t = c_t L_t (M g / 1000 N/kN), c_t in N/kN/m. 0 outside.
double tunnel_resistance_N(const config::VehicleParams &params, double mass_kg, double gravity_mps2,
                           double tunnel_length_m);

// Eq. 19: the rotating-mass factor multiplies dv/dt, so the acceleration resistance
// is delta M dv/dt and the equation of motion reads
//   delta M dv/dt = F_traction - F_brake - total_N.
// Eq. 22 (u = M a + sum F, with F_a = (delta - 1) M a in the sum) is the same thing.
double effective_mass_kg(const config::VehicleParams &params, double mass_kg);

// A vehicle's mass with its load, empty_mass_kg + load_kg: the one rule by which the ATS
// (OperationCommand.mass_kg of a passenger stop), the plant and the VOBC (the scenario's
// load_kg) take a load [kg].
inline double loaded_mass_kg(const config::VehicleParams &params, double load_kg) {
  return params.empty_mass_kg + load_kg;
}

// Eq. 21 without F_a: all the terms above for a moving vehicle at speed_mps on the
// given track conditions (LineGeometry::conditions_under: curve and tunnel under the
// centre, grade averaged over the body).
ResistanceBreakdown running_resistance(const config::VehicleParams &params, double mass_kg,
                                       const config::Environment &env, double speed_mps,
                                       const TrackConditions &track);

} // namespace ifom::vehicle
