#include "ifom/common/resistance.hpp"

#include <cmath>

namespace ifom::vehicle {

namespace {
constexpr double kNewtonsPerKilonewton = 1000.0;
}

int guide_wheel_count(const config::VehicleParams &params) {
  return config::kBogiesPerVehicle * config::kSidesPerBogie *
         params.multibody.guide_wheels_per_bogie_side;
}

int stabilizing_wheel_count(const config::VehicleParams &params) {
  return config::kBogiesPerVehicle * config::kSidesPerBogie *
         params.multibody.stabilizing_wheels_per_bogie_side;
}

double rolling_resistance_N(const config::VehicleParams &params, double mass_kg,
                            double gravity_mps2) {
  const double normal_force_N =
      mass_kg * gravity_mps2 + guide_wheel_count(params) * params.guide_wheel_preload_N +
      stabilizing_wheel_count(params) * params.stabilizing_wheel_preload_N;
  return normal_force_N * params.rolling_coefficient;
}

double air_resistance_N(const config::VehicleParams &params, const config::Environment &env,
                        double speed_mps) {
  const double relative_speed_mps = speed_mps + env.wind_speed_mps;
  return 0.5 * params.drag_coefficient * params.frontal_area_m2 * env.air_density_kgpm3 *
         relative_speed_mps * std::abs(relative_speed_mps);
}

double grade_resistance_N(double mass_kg, double gravity_mps2, double grade) {
  return mass_kg * gravity_mps2 * grade;
}

double curve_running_resistance_N(const config::VehicleParams &params, double curve_radius_m) {
  if (curve_radius_m <= 0.0) {
    return 0.0;
  }
  const double slip_angle_rad = params.bogie_half_wheelbase_m / curve_radius_m;
  return params.cornering_stiffness_N_per_rad * slip_angle_rad * slip_angle_rad;
}

double curve_horizontal_resistance_N(const config::VehicleParams &params, double mass_kg,
                                     double gravity_mps2, double speed_mps, double curve_radius_m,
                                     double superelevation_rad) {
  const double centripetal_mps2 =
      curve_radius_m > 0.0 ? speed_mps * speed_mps / curve_radius_m : 0.0;
  const double unbalanced_lateral_N = mass_kg * centripetal_mps2 * std::cos(superelevation_rad) -
                                      mass_kg * gravity_mps2 * std::sin(superelevation_rad);
  return std::abs(unbalanced_lateral_N) * params.rolling_coefficient;
}

double tunnel_resistance_N(const config::VehicleParams &params, double mass_kg, double gravity_mps2,
                           double tunnel_length_m) {
  const double weight_kN = mass_kg * gravity_mps2 / kNewtonsPerKilonewton;
  return params.tunnel_resistance_N_per_kN_per_m * tunnel_length_m * weight_kN;
}

double effective_mass_kg(const config::VehicleParams &params, double mass_kg) {
  return params.rotating_mass_factor * mass_kg;
}

ResistanceBreakdown running_resistance(const config::VehicleParams &params, double mass_kg,
                                       const config::Environment &env, double speed_mps,
                                       const TrackConditions &track) {
  const double g = env.gravity_mps2;
  ResistanceBreakdown r;
  r.rolling_N = rolling_resistance_N(params, mass_kg, g);
  r.air_N = air_resistance_N(params, env, speed_mps);
  r.grade_N = grade_resistance_N(mass_kg, g, track.grade);
  r.curve_running_N = curve_running_resistance_N(params, track.curve_radius_m);
  r.curve_horizontal_N = curve_horizontal_resistance_N(
      params, mass_kg, g, speed_mps, track.curve_radius_m, track.superelevation_rad);
  r.tunnel_N =
      track.in_tunnel ? tunnel_resistance_N(params, mass_kg, g, track.tunnel_length_m) : 0.0;
  r.total_N =
      r.rolling_N + r.air_N + r.grade_N + r.curve_running_N + r.curve_horizontal_N + r.tunnel_N;
  return r;
}

} // namespace ifom::vehicle
