// Each running-resistance term (Eq. 13-20) of the shared vehicle model (ifom_core,
// used by the plant and by the VOBC) against a value worked out by hand.
#include "ifom/common/resistance.hpp"

#include "test_params.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ifom::vehicle {
namespace {

namespace test = plant::test;

constexpr double kTolerance_N = 1e-9;

TEST(Resistance, RollingCountsPreloadsAsForces) {
  // (M g + n_s F_spre + n_w F_wpre) f, n_s = n_w = 4 (one wheel per bogie side)
  //   = (25000*10 + 4*10000 + 4*2500) * 0.01 = (250000 + 40000 + 10000) * 0.01 = 3000 N
  EXPECT_NEAR(rolling_resistance_N(test::resistive_vehicle(), test::kLoadedMass_kg, 10.0), 3000.0,
              kTolerance_N);
}

TEST(Resistance, WheelCountsAreTheMultibodyBlocksPerBogieSideTimesFour) {
  config::VehicleParams p = test::resistive_vehicle();
  p.multibody.guide_wheels_per_bogie_side = 2;
  p.multibody.stabilizing_wheels_per_bogie_side = 3;
  EXPECT_EQ(guide_wheel_count(p), 8);
  EXPECT_EQ(stabilizing_wheel_count(p), 12);
  // (250000 + 8*10000 + 12*2500) * 0.01 = 3600 N
  EXPECT_NEAR(rolling_resistance_N(p, test::kLoadedMass_kg, 10.0), 3600.0, kTolerance_N);
}

TEST(Resistance, AirFollowsRelativeSpeed) {
  const config::VehicleParams p = test::resistive_vehicle();
  config::Environment env = test::still_air();
  // C_D A rho / 2 = 0.8 * 8 * 1.25 / 2 = 4 N s^2/m^2; v_w = 20 m/s: 4 * 400 = 1600 N
  EXPECT_NEAR(air_resistance_N(p, env, 20.0), 1600.0, kTolerance_N);
  // head wind 5 m/s: v_w = 25 m/s: 4 * 625 = 2500 N
  env.wind_speed_mps = 5.0;
  EXPECT_NEAR(air_resistance_N(p, env, 20.0), 2500.0, kTolerance_N);
  // tail wind 30 m/s at 10 m/s: v_w = -20 m/s: the wind pushes, -4 * 400 = -1600 N
  env.wind_speed_mps = -30.0;
  EXPECT_NEAR(air_resistance_N(p, env, 10.0), -1600.0, kTolerance_N);
}

TEST(Resistance, GradeIsNegativeDownhill) {
  // 25000 * 10 * 0.02 = 5000 N; 25000 * 10 * (-0.03) = -7500 N
  EXPECT_NEAR(grade_resistance_N(test::kLoadedMass_kg, 10.0, 0.02), 5000.0, kTolerance_N);
  EXPECT_NEAR(grade_resistance_N(test::kLoadedMass_kg, 10.0, -0.03), -7500.0, kTolerance_N);
}

TEST(Resistance, CurveRunningUsesSlipAngleOfHalfWheelbaseOverRadius) {
  const config::VehicleParams p = test::resistive_vehicle();
  // alpha = 0.75 / 100 = 0.0075 rad; 400000 * 0.0075^2 = 400000 * 5.625e-5 = 22.5 N
  EXPECT_NEAR(curve_running_resistance_N(p, 100.0), 22.5, kTolerance_N);
  EXPECT_EQ(curve_running_resistance_N(p, 0.0), 0.0); // straight track
}

TEST(Resistance, CurveHorizontalIsAbsoluteUnbalancedLateralForceTimesF) {
  const config::VehicleParams p = test::resistive_vehicle();
  const double theta_rad = std::asin(0.06); // cos = sqrt(1 - 0.0036) = 0.998198377
  // v = 10 m/s, r = 100 m: 25000 * 100/100 * 0.998198377 - 25000 * 10 * 0.06
  //   = 24954.95942 - 15000 = 9954.95942 N; * 0.01 = 99.5495942 N
  EXPECT_NEAR(curve_horizontal_resistance_N(p, test::kLoadedMass_kg, 10.0, 10.0, 100.0, theta_rad),
              99.5495942, 1e-6);
  // v = 5 m/s: 25000 * 25/100 * 0.998198377 - 15000 = 6238.73986 - 15000 = -8761.26014 N:
  // the guide wheels on the inside carry it; |.| * 0.01 = 87.6126014 N
  EXPECT_NEAR(curve_horizontal_resistance_N(p, test::kLoadedMass_kg, 10.0, 5.0, 100.0, theta_rad),
              87.6126014, 1e-6);
  // no superelevation: 25000 * 100/100 * 0.01 = 250 N
  EXPECT_NEAR(curve_horizontal_resistance_N(p, test::kLoadedMass_kg, 10.0, 10.0, 100.0, 0.0), 250.0,
              kTolerance_N);
}

TEST(Resistance, TunnelIsPerKilonewtonOfWeight) {
  // weight 25000 * 10 / 1000 = 250 kN; 0.00013 * 1000 m = 0.13 N/kN; 0.13 * 250 = 32.5 N
  EXPECT_NEAR(tunnel_resistance_N(test::resistive_vehicle(), test::kLoadedMass_kg, 10.0, 1000.0),
              32.5, kTolerance_N);
}

TEST(Resistance, RotatingMassFactorMultipliesMass) {
  // 1.1 * 25000 = 27500 kg
  EXPECT_NEAR(effective_mass_kg(test::resistive_vehicle(), test::kLoadedMass_kg), 27500.0, 1e-9);
}

TEST(Resistance, BreakdownSumsAllTerms) {
  TrackConditions track;
  track.grade = 0.02;
  track.curve_radius_m = 100.0;
  track.curvature_per_m = 0.01;
  track.superelevation_rad = std::asin(0.06);
  track.in_tunnel = true;
  track.tunnel_length_m = 1000.0;
  const ResistanceBreakdown r = running_resistance(test::resistive_vehicle(), test::kLoadedMass_kg,
                                                   test::still_air(), 10.0, track);
  // rolling 3000, air 4 * 10^2 = 400, grade 5000, curve running 22.5,
  // curve horizontal 99.5495942, tunnel 32.5: total 8554.5495942 N
  EXPECT_NEAR(r.rolling_N, 3000.0, kTolerance_N);
  EXPECT_NEAR(r.air_N, 400.0, kTolerance_N);
  EXPECT_NEAR(r.grade_N, 5000.0, kTolerance_N);
  EXPECT_NEAR(r.curve_running_N, 22.5, kTolerance_N);
  EXPECT_NEAR(r.curve_horizontal_N, 99.5495942, 1e-6);
  EXPECT_NEAR(r.tunnel_N, 32.5, kTolerance_N);
  EXPECT_NEAR(r.total_N, 8554.5495942, 1e-6);
}

TEST(Resistance, TunnelTermOnlyInsideTunnel) {
  TrackConditions track;
  track.tunnel_length_m = 1000.0; // inconsistent on purpose: in_tunnel decides
  const ResistanceBreakdown r = running_resistance(test::resistive_vehicle(), test::kLoadedMass_kg,
                                                   test::still_air(), 10.0, track);
  EXPECT_EQ(r.tunnel_N, 0.0);
}

} // namespace
} // namespace ifom::vehicle
