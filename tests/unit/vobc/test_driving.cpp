#include "ifom/vobc/driving.hpp"

#include "vobc_test_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace ifom::vobc {
namespace {

using test::kAirDensity_kgpm3;
using test::kGravity_mps2;
using test::kPeriod_s;
constexpr double kJerk_mps3 = 0.75;

// ------------------------------------------------------------------ speed curve

config::SpeedCurve trapezoid() {
  config::SpeedCurve curve;
  curve.time_s = {0.0, 10.0, 20.0, 30.0};
  curve.speed_mps = {0.0, 5.0, 5.0, 0.0};
  return curve;
}

TEST(SpeedCurveProfile, InterpolatesLinearlyWithSlope) {
  const SpeedCurveProfile profile(trapezoid());
  EXPECT_DOUBLE_EQ(profile.at(5.0).speed_mps, 2.5);
  EXPECT_DOUBLE_EQ(profile.at(5.0).slope_mps2, 0.5);
  EXPECT_DOUBLE_EQ(profile.at(15.0).speed_mps, 5.0);
  EXPECT_DOUBLE_EQ(profile.at(15.0).slope_mps2, 0.0);
  EXPECT_DOUBLE_EQ(profile.at(25.0).speed_mps, 2.5);
  EXPECT_DOUBLE_EQ(profile.at(25.0).slope_mps2, -0.5);
  EXPECT_DOUBLE_EQ(profile.at(10.0).speed_mps, 5.0);
}

TEST(SpeedCurveProfile, FirstSpeedBeforeStartZeroAfterEnd) {
  config::SpeedCurve curve = trapezoid();
  curve.speed_mps.back() = 2.0;
  const SpeedCurveProfile profile(curve);
  EXPECT_EQ(profile.at(-1.0).speed_mps, 0.0);
  EXPECT_EQ(profile.at(30.0).speed_mps, 2.0);
  EXPECT_EQ(profile.at(30.01).speed_mps, 0.0);
  EXPECT_EQ(profile.at(30.01).slope_mps2, 0.0);
  EXPECT_EQ(profile.peak_time_s(), 10.0);
}

TEST(SpeedCurveProfile, RejectsMalformedCurves) {
  config::SpeedCurve unequal = trapezoid();
  unequal.speed_mps.pop_back();
  EXPECT_THROW(SpeedCurveProfile{unequal}, std::invalid_argument);
  config::SpeedCurve backwards = trapezoid();
  backwards.time_s[2] = 10.0;
  EXPECT_THROW(SpeedCurveProfile{backwards}, std::invalid_argument);
  config::SpeedCurve negative = trapezoid();
  negative.speed_mps[1] = -1.0;
  EXPECT_THROW(SpeedCurveProfile{negative}, std::invalid_argument);
}

// ------------------------------------------------------------------ demand shaping

TEST(DemandShaper, JerkLimitsEveryStep) {
  DemandShaper shaper(1.0, 1.0, 0.75);
  EXPECT_NEAR(shaper.shape(1.0, kPeriod_s), 0.0075, 1e-12);
  EXPECT_NEAR(shaper.shape(1.0, kPeriod_s), 0.015, 1e-12);
  EXPECT_NEAR(shaper.shape(0.0151, kPeriod_s), 0.0151, 1e-12);
  EXPECT_NEAR(shaper.shape(-1.0, kPeriod_s), 0.0151 - 0.0075, 1e-12);
}

TEST(DemandShaper, ClampsToComfortLimits) {
  DemandShaper shaper(0.9, 1.1, 0.75);
  for (int i = 0; i < 1000; ++i) {
    shaper.shape(5.0, kPeriod_s);
  }
  EXPECT_DOUBLE_EQ(shaper.demand_mps2(), 0.9);
  for (int i = 0; i < 1000; ++i) {
    shaper.shape(-5.0, kPeriod_s);
  }
  EXPECT_DOUBLE_EQ(shaper.demand_mps2(), -1.1);
}

// ------------------------------------------------------------------ forces

class ForceAllocatorTest : public ::testing::Test {
protected:
  config::VehicleParams vehicle_ = test::make_vehicle();
  LineGeometry geometry_{test::make_line()};
  config::Environment environment_{kGravity_mps2, kAirDensity_kgpm3, 0.0};
  ForceAllocator forces_{vehicle_, 0.0, geometry_, environment_, kJerk_mps3};
  const MeasuredState level_{200.0, 10.0, 0.0}; // centre on level track
  const double effective_mass_kg_ = vehicle_.rotating_mass_factor * vehicle_.empty_mass_kg;
  const double band_N_ = 0.03 * effective_mass_kg_;                   // kCoastBand_mps2 x delta M
  const double step_N_ = effective_mass_kg_ * kJerk_mps3 * kPeriod_s; // brake build-up step

  // Demand whose required force is force_N on level track.
  double demand_for(double force_N) const {
    return (force_N - forces_.required_force_N(0.0, level_)) / effective_mass_kg_;
  }
};

TEST_F(ForceAllocatorTest, RequiredForceAddsTheWholeRunningResistance) {
  // (M g + 4 x 3000 + 2 x 2000) x 0.012 on the level, C_D A rho v^2 / 2 =
  // 0.9 x 8.5 x 1.225 x 10^2 / 2 = 468.5625 N at 10 m/s; + M g 0.03 on the climb.
  const double rolling_N = (16000.0 * kGravity_mps2 + 16000.0) * 0.012;
  const double air_N = 468.5625;
  EXPECT_NEAR(forces_.required_force_N(0.5, level_), 0.5 * effective_mass_kg_ + rolling_N + air_N,
              1e-6);
  const MeasuredState climbing{356.0, 10.0, 0.0}; // body [344, 356] on the climb
  EXPECT_NEAR(forces_.required_force_N(0.0, climbing),
              rolling_N + air_N + 16000.0 * kGravity_mps2 * 0.03, 1e-6);
  // In the body of the 150 m curve (0.08 rad), level, at 10 m/s: curve running
  // 960000 (0.75 / 150)^2 = 24 N; horizontal |M v^2 / r cos(theta) - M g sin(theta)| f.
  const MeasuredState curving{706.0, 10.0, 0.0}; // centre at 700 m
  const double lateral_N =
      16000.0 * (100.0 / 150.0 * std::cos(0.08) - kGravity_mps2 * std::sin(0.08));
  EXPECT_NEAR(forces_.required_force_N(0.0, curving),
              rolling_N + air_N + 24.0 + std::abs(lateral_N) * 0.012, 1e-6);
  EXPECT_NEAR(forces_.resistance_N(curving), forces_.required_force_N(0.0, curving), 1e-9);
}

// A new mass (the ATS's at a stop): the required force is that of the new effective mass
// and its rolling resistance, from the next allocation on.
TEST_F(ForceAllocatorTest, ANewMassChangesTheRequiredForce) {
  const double load_kg = 5000.0;
  forces_.set_mass_kg(vehicle_.empty_mass_kg + load_kg);
  EXPECT_DOUBLE_EQ(forces_.mass_kg(), 21000.0);
  const double rolling_N = (21000.0 * kGravity_mps2 + 16000.0) * 0.012;
  const double air_N = 468.5625;
  EXPECT_NEAR(forces_.required_force_N(0.5, level_),
              0.5 * vehicle_.rotating_mass_factor * 21000.0 + rolling_N + air_N, 1e-6);
}

TEST_F(ForceAllocatorTest, GradeIsAveragedOverTheBody) {
  // Front 6 m past the end of the vertical curve [205, 295] onto the 3 % climb, rear
  // 6 m before that end: the mean grade is the elevation difference over the 12 m body.
  const MeasuredState entering{301.0, 0.0, 0.0};
  const LineGeometry &g = geometry_;
  const double mean_grade = (g.elevation_m(301.0) - g.elevation_m(289.0)) / 12.0;
  const double rolling_N = (16000.0 * kGravity_mps2 + 16000.0) * 0.012;
  EXPECT_NEAR(forces_.required_force_N(0.0, entering),
              rolling_N + 16000.0 * kGravity_mps2 * mean_grade, 1e-6);
  EXPECT_GT(mean_grade, g.grade_at(289.0));
  EXPECT_LT(mean_grade, 0.03);
}

TEST_F(ForceAllocatorTest, CoastBandAvoidsToggling) {
  const auto apply = [&](double force_N) {
    return forces_.allocate(demand_for(force_N), level_, kPeriod_s);
  };
  ForceCommand c = apply(0.5 * band_N_); // traction at any positive force
  EXPECT_NEAR(c.traction_force_N, 0.5 * band_N_, 1e-6);
  EXPECT_EQ(c.brake_force_N, 0.0);
  c = apply(2.0 * band_N_);
  EXPECT_NEAR(c.traction_force_N, 2.0 * band_N_, 1e-6);
  c = apply(-0.5 * band_N_); // sign change inside the band: coast, no brake
  EXPECT_EQ(c.traction_force_N, 0.0);
  EXPECT_EQ(c.brake_force_N, 0.0);
  c = apply(-0.9 * band_N_);
  EXPECT_EQ(c.brake_force_N, 0.0);
  c = apply(-2.0 * band_N_); // applied from release: one build-up step while idle
  EXPECT_NEAR(c.brake_force_N, step_N_, 1e-6);
  c = apply(-0.5 * band_N_); // the brake stays applied inside the band
  EXPECT_NEAR(c.brake_force_N, step_N_, 1e-6);
  c = apply(0.5 * band_N_); // released, traction at once
  EXPECT_NEAR(c.traction_force_N, 0.5 * band_N_, 1e-6);
  EXPECT_EQ(c.brake_force_N, 0.0);
  c = apply(-0.5 * band_N_); // and the brake is not re-applied inside the band
  EXPECT_EQ(c.traction_force_N, 0.0);
  EXPECT_EQ(c.brake_force_N, 0.0);
}

TEST_F(ForceAllocatorTest, BrakeBuildsUpAtTheJerkLimitAfterTheIdleTime) {
  // 2000 N of brake wanted; idle time 0.3 s (30 periods): one step while idle, then one
  // step more per period, 2000 / step_N = 15.4 steps.
  const double demand_mps2 = demand_for(-2000.0);
  std::vector<double> brake_N;
  for (int i = 0; i < 60; ++i) {
    brake_N.push_back(forces_.allocate(demand_mps2, level_, kPeriod_s).brake_force_N);
  }
  for (int i = 0; i < 29; ++i) {
    EXPECT_NEAR(brake_N[static_cast<std::size_t>(i)], step_N_, 1e-9) << i;
  }
  for (std::size_t i = 31; i < brake_N.size(); ++i) {
    EXPECT_NEAR(brake_N[i], std::min(2000.0, brake_N[i - 1] + step_N_), 1e-9) << i;
  }
  EXPECT_NEAR(brake_N.back(), 2000.0, 1e-9);
  // A release restarts the idle time.
  forces_.release();
  EXPECT_NEAR(forces_.allocate(demand_mps2, level_, kPeriod_s).brake_force_N, step_N_, 1e-9);
}

TEST_F(ForceAllocatorTest, TractionAndBrakeLimits) {
  const MeasuredState fast{200.0, 20.0, 0.0};
  EXPECT_NEAR(forces_.allocate(5.0, fast, kPeriod_s).traction_force_N, 450000.0 / 20.0, 1e-9);
  ForceCommand braking;
  for (int i = 0; i < 300; ++i) { // idle 0.3 s, then 1.3 / 0.75 s of build-up
    braking = forces_.allocate(-5.0, fast, kPeriod_s);
  }
  EXPECT_NEAR(braking.brake_force_N, effective_mass_kg_ * 1.3, 1e-9);
  EXPECT_NEAR(forces_.allocate(5.0, {200.0, 0.0, 0.0}, kPeriod_s).traction_force_N, 45000.0, 1e-9);
}

TEST_F(ForceAllocatorTest, InterventionBrakesAtOnce) {
  const MeasuredState fast{200.0, 20.0, 0.0};
  EXPECT_NEAR(forces_.intervene(-5.0, fast, kPeriod_s).brake_force_N, effective_mass_kg_ * 1.3,
              1e-9);
  EXPECT_EQ(forces_.intervene(-5.0, fast, kPeriod_s).traction_force_N, 0.0);
}

TEST_F(ForceAllocatorTest, HoldBrakeRampsInAtTheJerkLimit) {
  forces_.release();
  EXPECT_NEAR(forces_.hold(level_, 0.8, kPeriod_s).brake_force_N, step_N_, 1e-9);
  EXPECT_NEAR(forces_.hold(level_, 0.8, kPeriod_s).brake_force_N, 2.0 * step_N_, 1e-9);
  ForceCommand held;
  for (int i = 0; i < 1000; ++i) {
    held = forces_.hold(level_, 0.8, kPeriod_s);
  }
  EXPECT_NEAR(held.brake_force_N, effective_mass_kg_ * 0.8, 1e-9);
  EXPECT_EQ(held.traction_force_N, 0.0);
}

// ------------------------------------------------------------------ targets

class DrivingFunctionTest : public ::testing::Test {
protected:
  config::ControllerParams controller_ = test::make_controller();
  config::VehicleParams vehicle_ = test::make_vehicle();
  LineGeometry geometry_{test::make_line()};
  DrivingFunction driving_{controller_, vehicle_, geometry_,
                           SpeedCurveProfile(test::make_speed_curve())};

  DrivingTarget ato(double position_m, double speed_mps, double permitted_mps) const {
    return driving_.target(config::DrivingProfile::ato, {position_m, speed_mps, 0.0}, 0.0,
                           test::kStationB_m, permitted_mps);
  }
  DrivingTarget curve(double position_m, double time_s) const {
    return driving_.target(config::DrivingProfile::speed_curve, {position_m, 5.0, 0.0}, time_s,
                           test::kStationB_m, test::kLineSpeed_mps);
  }
};

TEST_F(DrivingFunctionTest, AtoCruisesAtPermittedMinusMargin) {
  const DrivingTarget t = ato(200.0, 20.0, test::kLineSpeed_mps);
  EXPECT_EQ(t.source, ControlSource::ato);
  EXPECT_DOUBLE_EQ(t.speed_mps, test::kLineSpeed_mps - controller_.limit_margin_mps);
  EXPECT_EQ(t.slope_mps2, 0.0);
}

TEST_F(DrivingFunctionTest, AtoFollowsServiceCurveToLowerLimit) {
  // 80 m before the 12 m/s limit: jerk-limited curve with a = 1, J = 0.75, idle 0.3 s,
  // aiming at 11.5 m/s: v^2 / 2 + (0.3 + 2/3) v - 11.5^2 / 2 + (2/3) 11.5 = 80.
  const double lag_s = 0.3 + 1.0 / 1.5;
  const double exit_lag_s = 1.0 / 1.5;
  const double rhs_m = 80.0 + 11.5 * 11.5 / 2.0 - exit_lag_s * 11.5;
  const double expected_mps = -lag_s + std::sqrt(lag_s * lag_s + 2.0 * rhs_m);
  const DrivingTarget t =
      ato(test::kTightCurveLimitStart_m - 80.0, expected_mps, test::kLineSpeed_mps);
  EXPECT_EQ(t.source, ControlSource::ato);
  EXPECT_NEAR(t.speed_mps, expected_mps, 1e-9);
  EXPECT_NEAR(t.slope_mps2, -expected_mps / (expected_mps + lag_s), 1e-9);
}

TEST_F(DrivingFunctionTest, StationCurveTakesOverNearTheStop) {
  // a = 0.8, lag 0.3 + 0.8/1.5 s. At the hold speed 0.05 m/s the tracked curve
  // decelerates at 0.05 / D'(0.05), D' = 0.05 / 0.8 + lag; the final stop from there
  // takes 2 0.05^2 / (3 a0) = (2/3) 0.05 D'. The curve ends D(0.05) = 0.05^2 / 1.6 +
  // 0.05 lag beyond the point where it passes the hold speed, final stop distance
  // before B: v(50 m before B) = -0.8 lag + sqrt((0.8 lag)^2 + 1.6 (50 + offset)).
  const double lag_s = 0.3 + 0.8 / 1.5;
  const double a_lag = 0.8 * lag_s;
  const double final_stop_m = 2.0 / 3.0 * 0.05 * (0.05 / 0.8 + lag_s);
  const double offset_m = 0.05 * 0.05 / 1.6 + 0.05 * lag_s - final_stop_m;
  EXPECT_NEAR(driving_.final_stop_distance_m(), final_stop_m, 1e-12);
  EXPECT_NEAR(driving_.stop_aim_m(test::kStationB_m), test::kStationB_m + offset_m, 1e-12);
  const DrivingTarget t = ato(test::kStationB_m - 50.0, 8.0, test::kLineSpeed_mps);
  EXPECT_EQ(t.source, ControlSource::station_stop);
  EXPECT_NEAR(t.speed_mps, -a_lag + std::sqrt(a_lag * a_lag + 1.6 * (50.0 + offset_m)), 1e-9);
  // The curve passes the hold speed the final stop's distance before the point; beyond
  // its end it is zero.
  EXPECT_NEAR(ato(test::kStationB_m - final_stop_m, 0.05, test::kLineSpeed_mps).speed_mps, 0.05,
              1e-9);
  EXPECT_EQ(ato(test::kStationB_m + 0.2, 0.0, test::kLineSpeed_mps).speed_mps, 0.0);
}

TEST(FinalStop, ConstantJerkBringsSpeedAndDecelerationToZeroTogether) {
  FinalStop stop;
  EXPECT_FALSE(stop.active());
  // v0 = 0.05 m/s, a0 = -0.05 m/s^2: J = 0.05^2 / 0.1 = 0.025 m/s^3, a = -sqrt(0.05 v)
  stop.begin(0.05, -0.05, 0.75);
  ASSERT_TRUE(stop.active());
  EXPECT_NEAR(stop.demand_mps2(0.05), -0.05, 1e-15);
  EXPECT_NEAR(stop.demand_mps2(0.02), -std::sqrt(0.05 * 0.02), 1e-15);
  EXPECT_DOUBLE_EQ(stop.demand_mps2(0.0), -0.01); // the floor: ends in finite time
  // Integrated: the pure law stops after 2 v0 / |a0| = 2 s over 2 v0^2 / (3 |a0|) =
  // 1/30 m. The floor takes over at v = 0.01^2 / (2 J) = 0.002 m/s, after
  // 2 (sqrt(0.05) - sqrt(0.002)) / sqrt(2 J) = 1.6 s, and stops 0.2 s later, about
  // 0.07 mm short of the pure law's stop; the deceleration at the stop is the floor.
  double v_mps = 0.05;
  double x_m = 0.0;
  double t_s = 0.0;
  double a_mps2 = stop.demand_mps2(v_mps);
  constexpr double kStep_s = 1e-4;
  while (v_mps > 0.0) {
    a_mps2 = stop.demand_mps2(v_mps);
    const double next_mps = std::max(0.0, v_mps + a_mps2 * kStep_s);
    x_m += 0.5 * (v_mps + next_mps) * kStep_s;
    v_mps = next_mps;
    t_s += kStep_s;
  }
  EXPECT_NEAR(t_s, 1.8, 0.01);
  EXPECT_NEAR(x_m, FinalStop::distance_m(0.05, 0.05), 1e-3);
  EXPECT_NEAR(FinalStop::distance_m(0.05, 0.05), 1.0 / 30.0, 1e-15);
  EXPECT_GE(a_mps2, -0.01 - 1e-12);
  stop.end();
  EXPECT_FALSE(stop.active());
  // A jerk above the limit is capped.
  stop.begin(0.01, -0.5, 0.75);
  EXPECT_NEAR(stop.demand_mps2(0.01), -std::sqrt(2.0 * 0.75 * 0.01), 1e-15);
}

TEST_F(DrivingFunctionTest, SpeedCurveIsTrackedBelowTheCeiling) {
  const DrivingTarget t = curve(200.0, 10.0);
  EXPECT_EQ(t.source, ControlSource::speed_curve);
  EXPECT_DOUBLE_EQ(t.speed_mps, 8.0);
  EXPECT_DOUBLE_EQ(t.slope_mps2, 0.8);
  // In the 12 m/s limit the ceiling caps the curve's 15 m/s.
  const DrivingTarget capped =
      driving_.target(config::DrivingProfile::speed_curve, {700.0, 11.0, 0.0}, 50.0,
                      test::kStationB_m, test::kTightCurveLimit_mps);
  EXPECT_DOUBLE_EQ(capped.speed_mps, test::kTightCurveLimit_mps - controller_.limit_margin_mps);
}

TEST_F(DrivingFunctionTest, CreepsAfterTheCurveEndsShortOfTheStop) {
  EXPECT_EQ(curve(test::kStationA_m, 0.0).speed_mps, 0.0); // departure: no creep
  const DrivingTarget t = curve(test::kStationB_m - 30.0, 125.0);
  EXPECT_EQ(t.source, ControlSource::speed_curve);
  EXPECT_EQ(t.speed_mps, 1.0); // kCreepSpeed_mps
  // Near the point the station curve is below the creep speed.
  EXPECT_EQ(curve(test::kStationB_m - 0.5, 125.0).source, ControlSource::station_stop);
}

TEST_F(DrivingFunctionTest, DemandIsFeedForwardPlusGainThroughShaper) {
  const DrivingTarget t{10.0, -0.5, ControlSource::ato};
  // raw = -0.5 + 0.8 (10 - 9) = 0.3, one jerk step from 0.
  EXPECT_NEAR(driving_.demand(t, 9.0, kPeriod_s), 0.0075, 1e-12);
  driving_.shaper().reset(0.3);
  EXPECT_NEAR(driving_.demand(t, 9.0, kPeriod_s), 0.3, 1e-12);
}

} // namespace
} // namespace ifom::vobc
