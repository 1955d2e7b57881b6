// The integrated plant against closed-form solutions.
#include "ifom/common/scenario_loader.hpp"
#include "ifom/plant/plant.hpp"

#include "test_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ifom::plant {
namespace {

using test::kPeriod_s;
constexpr double kStartPosition_m = 100.0;
constexpr double kEmptyLoad_kg = 0.0;
constexpr double kPositionTolerance_m = 1e-6;
constexpr double kSpeedTolerance_mps = 1e-8;

void run(LongitudinalPlant &plant, const Demand &demand, double duration_s,
         double period_s = kPeriod_s) {
  const int steps = static_cast<int>(std::lround(duration_s / period_s));
  for (int i = 0; i < steps; ++i) {
    plant.step(demand, period_s);
  }
}

LongitudinalPlant frictionless_plant(const config::Line &line = test::straight_level_line()) {
  return LongitudinalPlant(test::frictionless_vehicle(), kEmptyLoad_kg, line, test::still_air(),
                           kStartPosition_m);
}

TEST(PlantDynamics, ConstantForceOnLevelTrackFollowsClosedForm) {
  LongitudinalPlant plant = frictionless_plant();
  // F = 20000 N, delta M = 1.1 * 20000 = 22000 kg: a = 0.909090... m/s^2, and v stays
  // below the 10 m/s base speed for 10 s (v(10) = 9.0909 m/s)
  const double force_N = 20000.0;
  const double effective_mass_kg = 22000.0;
  run(plant, Demand{force_N, 0.0, false}, 10.0);
  const double t_s = 10.0;
  const PlantState &s = plant.state();
  EXPECT_NEAR(s.time_s, t_s, 1e-9);
  EXPECT_NEAR(s.position_m, kStartPosition_m + force_N * t_s * t_s / (2.0 * effective_mass_kg),
              kPositionTolerance_m);
  EXPECT_NEAR(s.speed_mps, force_N * t_s / effective_mass_kg, kSpeedTolerance_mps);
  EXPECT_NEAR(s.acceleration_mps2, force_N / effective_mass_kg, 1e-12);
  EXPECT_DOUBLE_EQ(s.traction_force_N, force_N);
}

// A new mass (passengers boarded at a stop) acts from the next step: the same force then
// gives the acceleration of the new effective mass, delta (M + load).
TEST(PlantDynamics, ANewMassActsFromTheNextStep) {
  config::VehicleParams params = test::frictionless_vehicle();
  params.max_payload_kg = 8000.0;
  LongitudinalPlant plant(params, kEmptyLoad_kg, test::straight_level_line(), test::still_air(),
                          kStartPosition_m);
  const double load_kg = 2000.0;
  const double mass_kg = params.empty_mass_kg + load_kg;
  plant.set_mass_kg(mass_kg);
  EXPECT_DOUBLE_EQ(plant.state().mass_kg, mass_kg);
  const double force_N = 20000.0;
  run(plant, Demand{force_N, 0.0, false}, 5.0);
  const double effective_mass_kg = params.rotating_mass_factor * mass_kg;
  EXPECT_NEAR(plant.state().speed_mps, force_N * 5.0 / effective_mass_kg, kSpeedTolerance_mps);
  EXPECT_NEAR(plant.state().acceleration_mps2, force_N / effective_mass_kg, 1e-12);
  // Back to empty: the load outside [0, max_payload_kg] is refused, the mass kept.
  EXPECT_THROW(plant.set_mass_kg(params.empty_mass_kg - 1.0), std::invalid_argument);
  EXPECT_THROW(plant.set_mass_kg(params.empty_mass_kg + params.max_payload_kg + 1.0),
               std::invalid_argument);
  EXPECT_DOUBLE_EQ(plant.state().mass_kg, mass_kg);
}

TEST(PlantDynamics, PowerLimitAboveBaseSpeed) {
  LongitudinalPlant plant = frictionless_plant();
  run(plant, Demand{40000.0, 0.0, false}, 10.0);
  // F_max / (delta M) = 40000 / 22000: base speed 10 m/s reached at 5.5 s; beyond, the
  // kinetic energy grows at P_max: 0.5 delta M (v^2 - 10^2) = P_max (t - 5.5)
  // at t = 10 s: v^2 = 100 + 2 * 400000 * 4.5 / 22000 = 263.636..., v = 16.2368 m/s
  const double v_mps = std::sqrt(100.0 + 2.0 * 400000.0 * 4.5 / 22000.0);
  EXPECT_NEAR(plant.state().speed_mps, v_mps, 1e-7);
  EXPECT_NEAR(plant.state().traction_force_N, 400000.0 / v_mps, 1e-3);
}

TEST(PlantDynamics, EmergencyStopDistanceIsIdleRunPlusBrakingDistance) {
  LongitudinalPlant plant = frictionless_plant();
  run(plant, Demand{20000.0, 0.0, false}, 9.99);
  const double v0_mps = plant.state().speed_mps;
  const double x0_m = plant.state().position_m;
  // t_free = 1 s, a_eb = 1.2 m/s^2: 0.3 s periods put the brake onset and the stop
  // inside a period
  const double period_s = 0.3;
  run(plant, Demand{20000.0, 0.0, true}, 12.0, period_s);
  const double t_free_s = 1.0;
  const double a_eb_mps2 = 1.2;
  EXPECT_NEAR(plant.state().position_m - x0_m,
              v0_mps * t_free_s + v0_mps * v0_mps / (2.0 * a_eb_mps2), 1e-3);
  EXPECT_NEAR(plant.state().position_m - x0_m,
              v0_mps * t_free_s + v0_mps * v0_mps / (2.0 * a_eb_mps2), kPositionTolerance_m);
  EXPECT_EQ(plant.state().speed_mps, 0.0);
  EXPECT_EQ(plant.state().traction_force_N, 0.0); // traction cut while latched
  EXPECT_TRUE(plant.state().emergency_brake_active);
  EXPECT_TRUE(plant.state().standstill);
}

TEST(PlantDynamics, EmergencyReleasedOnlyAtStandstillWhenWithdrawn) {
  LongitudinalPlant plant = frictionless_plant();
  run(plant, Demand{20000.0, 0.0, false}, 2.0);
  plant.step(Demand{0.0, 0.0, true}, kPeriod_s);
  // withdrawn while moving: still latched, traction cut, braking to a stop
  const Demand withdrawn{20000.0, 0.0, false};
  run(plant, withdrawn, 1.5);
  EXPECT_TRUE(plant.state().emergency_brake_latched);
  EXPECT_EQ(plant.state().traction_force_N, 0.0);
  EXPECT_GT(plant.state().speed_mps, 0.0);
  while (plant.state().speed_mps > 0.0) {
    plant.step(withdrawn, kPeriod_s);
  }
  EXPECT_TRUE(plant.state().emergency_brake_latched); // released at the next request
  plant.step(withdrawn, kPeriod_s);                   // standstill and withdrawn
  EXPECT_FALSE(plant.state().emergency_brake_latched);
  EXPECT_GT(plant.state().speed_mps, 0.0);
}

TEST(PlantDynamics, ServiceStopWithIdleTimeAndClampedDemand) {
  LongitudinalPlant plant = frictionless_plant();
  run(plant, Demand{20000.0, 0.0, false}, 8.0);
  const double v0_mps = plant.state().speed_mps;
  const double x0_m = plant.state().position_m;
  // demand above the limit: clamped to delta M a_sb, deceleration 1.0 m/s^2 after 0.5 s
  run(plant, Demand{0.0, 1.0e6, false}, 10.0);
  EXPECT_NEAR(plant.state().position_m - x0_m, v0_mps * 0.5 + v0_mps * v0_mps / (2.0 * 1.0),
              kPositionTolerance_m);
  EXPECT_EQ(plant.state().speed_mps, 0.0);
}

TEST(PlantDynamics, BrakingEnergyIsKineticEnergy) {
  LongitudinalPlant plant = frictionless_plant();
  run(plant, Demand{40000.0, 0.0, false}, 12.0);
  const PlantState before = plant.state();
  run(plant, Demand{0.0, 27500.0, false}, 25.0);
  const PlantState &after = plant.state();
  ASSERT_EQ(after.speed_mps, 0.0);
  // no resistance: 0.5 delta M v0^2 = electric brake work + friction brake work, and
  // the electric work reaches the battery times eta_m eta_t = 0.855
  const double kinetic_J = 0.5 * 22000.0 * before.speed_mps * before.speed_mps;
  const double electric_work_J = (after.regenerated_energy_J - before.regenerated_energy_J) / 0.855;
  const double friction_work_J = after.friction_brake_energy_J - before.friction_brake_energy_J;
  EXPECT_GT(electric_work_J, 0.0);
  EXPECT_GT(friction_work_J, 0.0);
  EXPECT_NEAR(electric_work_J + friction_work_J, kinetic_J, 1e-6 * kinetic_J);
}

TEST(PlantDynamics, StaysAtStandstillUnderBrake) {
  LongitudinalPlant plant = frictionless_plant();
  run(plant, Demand{0.0, 10000.0, false}, 5.0);
  EXPECT_EQ(plant.state().position_m, kStartPosition_m);
  EXPECT_EQ(plant.state().speed_mps, 0.0);
  EXPECT_EQ(plant.state().acceleration_mps2, 0.0);
  EXPECT_DOUBLE_EQ(plant.state().brake_force_N, 10000.0);
}

config::Line line_with_gradient(double start_m, double slope) {
  config::Line line = test::straight_level_line();
  line.gradients.push_back(config::Gradient{start_m, line.length_m, slope});
  return line;
}

TEST(PlantDynamics, NoRollBackUphill) {
  LongitudinalPlant plant(test::resistive_vehicle(), kEmptyLoad_kg, line_with_gradient(0.0, 0.05),
                          test::still_air(), kStartPosition_m);
  run(plant, Demand{}, 5.0);
  EXPECT_EQ(plant.state().position_m, kStartPosition_m);
  EXPECT_EQ(plant.state().speed_mps, 0.0);
  // grade 20000 * 10 * 0.05 = 10000 N reported; the friction terms are reactions: 0
  EXPECT_NEAR(plant.state().resistance.grade_N, 10000.0, 1e-9);
  EXPECT_EQ(plant.state().resistance.rolling_N, 0.0);
}

TEST(PlantDynamics, TractionBelowStaticFrictionDoesNotMove) {
  // static friction bound (20000 * 10 + 4 * 10000 + 2 * 5000) * 0.01 = 2500 N
  LongitudinalPlant plant(test::resistive_vehicle(), kEmptyLoad_kg, test::straight_level_line(),
                          test::still_air(), kStartPosition_m);
  run(plant, Demand{2400.0, 0.0, false}, 2.0);
  EXPECT_EQ(plant.state().position_m, kStartPosition_m);
  run(plant, Demand{3600.0, 0.0, false}, kPeriod_s);
  // breaks away: (3600 - 2500) / 22000 = 0.05 m/s^2 less the small air drag
  EXPECT_GT(plant.state().speed_mps, 0.0);
  EXPECT_NEAR(plant.state().acceleration_mps2, 0.05, 1e-4);
}

TEST(PlantDynamics, StopsAndHoldsOnUphillUnderBrake) {
  LongitudinalPlant plant(test::resistive_vehicle(), kEmptyLoad_kg, line_with_gradient(0.0, 0.03),
                          test::still_air(), kStartPosition_m);
  run(plant, Demand{40000.0, 0.0, false}, 6.0);
  run(plant, Demand{0.0, 20000.0, false}, 10.0);
  const double stop_m = plant.state().position_m;
  EXPECT_EQ(plant.state().speed_mps, 0.0);
  run(plant, Demand{}, 5.0); // brake released on the slope: no roll-back
  EXPECT_EQ(plant.state().position_m, stop_m);
}

TEST(PlantDynamics, CoastingDownhillAcceleratesAtGSOverDelta) {
  LongitudinalPlant plant = frictionless_plant(line_with_gradient(0.0, -0.02));
  run(plant, Demand{}, 10.0);
  // a = g S / delta = 10 * 0.02 / 1.1 = 0.181818... m/s^2
  const double a_mps2 = 10.0 * 0.02 / 1.1;
  EXPECT_NEAR(plant.state().acceleration_mps2, a_mps2, 1e-12);
  EXPECT_NEAR(plant.state().speed_mps, a_mps2 * 10.0, kSpeedTolerance_mps);
  EXPECT_NEAR(plant.state().position_m, kStartPosition_m + 0.5 * a_mps2 * 100.0,
              kPositionTolerance_m);
  EXPECT_NEAR(plant.state().resistance.grade_N, -4000.0, 1e-9); // 20000 * 10 * -0.02
}

TEST(PlantDynamics, GradeRampsInAsTheBodyPassesTheChange) {
  // Coast at constant speed on the level, then downhill from chainage 300 m, a step
  // (no vertical curve in this hand-built line). The grade force acts on the body's
  // mean grade: it ramps in while the 20 m body passes the change (front 300 -> 320 m),
  // doing the same work as a step under the centre at 310 m. Frictionless, so
  // v^2 = v0^2 + 2 (g S / delta) (x - 310) once the rear has passed.
  const double grade_start_m = 300.0;
  LongitudinalPlant plant = frictionless_plant(line_with_gradient(grade_start_m, -0.02));
  run(plant, Demand{20000.0, 0.0, false}, 5.0);
  const double v0_mps = plant.state().speed_mps;
  // 5 s at 20000 / 22000 m/s^2: v0 = 4.545 m/s, x0 = 111.36 m; the front reaches the
  // change about 41.5 s later
  const double a_mps2 = 10.0 * 0.02 / 1.1;
  while (plant.state().position_m < grade_start_m + 10.0) {
    plant.step(Demand{}, kPeriod_s);
  }
  // front between 310 and 310.05 m: half the body on the slope
  EXPECT_NEAR(plant.state().track.grade, -0.01, 0.02 * 0.05 / 20.0 + 1e-12);
  run(plant, Demand{}, 20.0);
  const double x_m = plant.state().position_m;
  ASSERT_GT(x_m, grade_start_m + 20.0);
  EXPECT_NEAR(plant.state().speed_mps,
              std::sqrt(v0_mps * v0_mps + 2.0 * a_mps2 * (x_m - grade_start_m - 10.0)),
              kSpeedTolerance_mps * 10.0);
  EXPECT_NEAR(plant.state().track.grade, -0.02, 1e-12);
  EXPECT_NEAR(plant.state().acceleration_mps2, a_mps2, 1e-12);
}

TEST(PlantDynamics, BreakpointsAtTheFrontAndRearCrossingTheVerticalCurveEnds) {
  // 0 -> -20 per mille at 300 m, R 2000 m: vertical curve [280, 320]; 20 m body: the
  // centre is 10 m behind the front and ahead of the rear.
  config::Line line = line_with_gradient(300.0, -0.02);
  line.vertical_curve_radius_m = 2000.0;
  const LongitudinalModel model(test::frictionless_vehicle(), 20000.0, line, test::still_air());
  EXPECT_DOUBLE_EQ(model.next_track_breakpoint_m(0.0), 270.0);
  EXPECT_DOUBLE_EQ(model.next_track_breakpoint_m(270.0), 290.0);
  EXPECT_DOUBLE_EQ(model.next_track_breakpoint_m(300.0), 310.0);
  EXPECT_DOUBLE_EQ(model.next_track_breakpoint_m(315.0), 330.0);
  EXPECT_TRUE(std::isinf(model.next_track_breakpoint_m(330.0)));
}

TEST(PlantDynamics, CoastingOverVerticalCurvesConservesEnergy) {
  // Frictionless over a sag and a crest: 0.5 delta M v^2 + M g z_mean is constant, z_mean
  // the mean elevation of the body (the grade force is the body's mean grade).
  config::Line line = test::straight_level_line();
  line.gradients = {{200.0, 320.0, -0.03}, {320.0, 500.0, 0.02}};
  line.vertical_curve_radius_m = 2000.0; // [170, 230], [270, 370], [480, 520]
  const LineGeometry geometry(line);
  const auto mean_elevation_m = [&](double front_m) {
    constexpr int kPieces = 2000; // trapezoid error ~ L^2 / (12 R kPieces^2), nm
    const double length_m = test::frictionless_vehicle().length_m;
    double sum = 0.0;
    for (int i = 0; i <= kPieces; ++i) {
      const double weight = (i == 0 || i == kPieces) ? 0.5 : 1.0;
      sum += weight * geometry.elevation_m(front_m - length_m + length_m * i / kPieces);
    }
    return sum / kPieces;
  };
  LongitudinalPlant plant = frictionless_plant(line);
  run(plant, Demand{20000.0, 0.0, false}, 8.0); // to 7.3 m/s
  const double v0_mps = plant.state().speed_mps;
  const double z0_m = mean_elevation_m(plant.state().position_m);
  ASSERT_LT(plant.state().position_m, 180.0);
  double max_energy_error = 0.0; // in v^2 [m^2/s^2]
  for (int i = 0; i < 10000 && plant.state().position_m < 550.0; ++i) {
    run(plant, Demand{}, 10.0 * kPeriod_s);
    const double v_mps = plant.state().speed_mps;
    const double dz_m = mean_elevation_m(plant.state().position_m) - z0_m;
    max_energy_error = std::max(
        max_energy_error, std::abs(v_mps * v_mps - v0_mps * v0_mps + 2.0 * 10.0 / 1.1 * dz_m));
  }
  EXPECT_GT(plant.state().position_m, 550.0);
  EXPECT_LT(max_energy_error, 1e-6);
}

TEST(PlantDynamics, TunnelResistanceWhileCentreInTunnel) {
  config::Line line = test::straight_level_line();
  line.tunnels.push_back(config::Tunnel{"T1", 95.0, 1095.0}); // 1000 m long
  LongitudinalPlant plant(test::resistive_vehicle(), kEmptyLoad_kg, line, test::still_air(),
                          kStartPosition_m);
  run(plant, Demand{10000.0, 0.0, false}, 1.0);
  // centre at about 90 m: outside
  EXPECT_EQ(plant.state().resistance.tunnel_N, 0.0);
  run(plant, Demand{10000.0, 0.0, false}, 10.0);
  // centre past 95 m: 0.00013 * 1000 * (20000 * 10 / 1000) = 0.13 * 200 = 26 N
  ASSERT_TRUE(plant.state().track.in_tunnel);
  EXPECT_NEAR(plant.state().resistance.tunnel_N, 26.0, 1e-9);
}

TEST(PlantDynamics, BatteryEnergyIsTractionOverEfficiencyPlusAuxiliary) {
  LongitudinalPlant plant = frictionless_plant();
  run(plant, Demand{40000.0, 0.0, false}, 20.0); // force and power regions
  const PlantState &s = plant.state();
  // traction energy = kinetic energy without resistance: 0.5 * 22000 * v^2
  EXPECT_NEAR(s.traction_energy_J, 0.5 * 22000.0 * s.speed_mps * s.speed_mps,
              1e-7 * s.traction_energy_J);
  // battery = traction / 0.855 + 10000 W * 20 s
  EXPECT_NEAR(s.battery_energy_J, s.traction_energy_J / 0.855 + 10000.0 * 20.0,
              1e-7 * s.battery_energy_J);
  EXPECT_EQ(s.regenerated_energy_J, 0.0);
  EXPECT_NEAR(s.battery_soc, 0.9 - s.battery_energy_J / 1.0e9, 1e-15);
}

TEST(PlantDynamics, AuxiliaryLoadDrawsAtStandstill) {
  LongitudinalPlant plant = frictionless_plant();
  run(plant, Demand{}, 30.0);
  EXPECT_NEAR(plant.state().battery_energy_J, 10000.0 * 30.0, 1e-6); // 10 kW for 30 s
}

TEST(PlantDynamics, RejectsInvalidParameters) {
  config::VehicleParams p = test::frictionless_vehicle();
  p.rotating_mass_factor = 0.9; // a configuration error, as from a file (param_spec.hpp)
  EXPECT_THROW(LongitudinalPlant(p, kEmptyLoad_kg, test::straight_level_line(), test::still_air(),
                                 kStartPosition_m),
               config::ConfigError);
  LongitudinalPlant plant = frictionless_plant();
  EXPECT_THROW(plant.step(Demand{}, 0.0), std::invalid_argument);
}

} // namespace
} // namespace ifom::plant
