// Parameter sets for the plant's unit tests: round numbers so that the expected
// values can be computed by hand in the tests.
#pragma once

#include "ifom/common/config.hpp"

namespace ifom::plant::test {

inline constexpr double kPeriod_s = 0.01;         // the plant's period [s]
inline constexpr double kLoadedMass_kg = 25000.0; // the vehicles' empty 20 t + 5 t of load [kg]

// A vehicle whose resistance terms are all zero, with round limits.
inline config::VehicleParams frictionless_vehicle() {
  config::VehicleParams p;
  p.type_id = "test";
  p.length_m = 20.0;
  p.empty_mass_kg = 20000.0;
  p.rotating_mass_factor = 1.1;
  p.max_speed_mps = 22.0;
  p.rolling_coefficient = 0.0;
  p.guide_wheel_preload_N = 0.0;
  p.stabilizing_wheel_preload_N = 0.0;
  p.drag_coefficient = 0.0;
  p.frontal_area_m2 = 0.0;
  p.cornering_stiffness_N_per_rad = 0.0;
  p.bogie_half_wheelbase_m = 0.0;
  p.tunnel_resistance_N_per_kN_per_m = 0.0;
  p.max_traction_force_N = 40000.0;
  p.max_traction_power_W = 400000.0; // base speed 10 m/s
  p.service_brake_deceleration_mps2 = 1.0;
  p.emergency_brake_deceleration_mps2 = 1.2;
  p.service_brake_idle_time_s = 0.5;
  p.emergency_brake_idle_time_s = 1.0;
  p.command_deadline_s = 0.5;
  p.max_regenerative_power_W = 300000.0;
  p.battery_capacity_J = 1.0e9;
  p.battery_initial_soc = 0.9;
  p.battery_voltage_V = 750.0;
  p.motor_efficiency = 0.9;
  p.transmission_efficiency = 0.95;
  p.auxiliary_power_W = 10000.0;
  p.radar_range_m = 150.0;
  p.radar_noise_m = 0.0;
  p.odometry_noise_mps = 0.0;
  return p;
}

// The same vehicle with every resistance coefficient set.
inline config::VehicleParams resistive_vehicle() {
  config::VehicleParams p = frictionless_vehicle();
  p.rolling_coefficient = 0.01;
  p.guide_wheel_preload_N = 10000.0;
  p.multibody.guide_wheels_per_bogie_side = 1; // 4 guide wheels
  p.stabilizing_wheel_preload_N = 2500.0;
  p.multibody.stabilizing_wheels_per_bogie_side = 1; // 4 stabilizing wheels
  p.drag_coefficient = 0.8;
  p.frontal_area_m2 = 8.0;
  p.cornering_stiffness_N_per_rad = 400000.0;
  p.bogie_half_wheelbase_m = 0.75;
  p.tunnel_resistance_N_per_kN_per_m = 0.00013;
  return p;
}

inline config::Environment still_air() {
  config::Environment env;
  env.gravity_mps2 = 10.0; // round for hand arithmetic
  env.air_density_kgpm3 = 1.25;
  env.wind_speed_mps = 0.0;
  return env;
}

inline config::Line straight_level_line() {
  config::Line line;
  line.id = "test";
  line.main_track_id = "main";
  line.length_m = 10000.0;
  line.line_speed_limit_mps = 22.0;
  return line;
}

} // namespace ifom::plant::test
