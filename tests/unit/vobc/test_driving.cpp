#include "ifom/vobc/driving.hpp"

#include "vobc_test_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ifom::vobc {
namespace {

constexpr double kGravity_mps2 = 9.81;
constexpr double kPeriod_s = 0.01;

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
  ForceAllocator forces_{vehicle_, 0.0, geometry_, kGravity_mps2};
  const MeasuredState level_{200.0, 10.0, 0.0}; // centre on level track
  const double effective_mass_kg_ = vehicle_.rotating_mass_factor * vehicle_.empty_mass_kg;
  const double band_N_ = 0.03 * effective_mass_kg_; // kCoastBand_mps2 x delta M

  // Demand whose required force is force_N on level track.
  double demand_for(double force_N) const {
    return (force_N - forces_.required_force_N(0.0, level_)) / effective_mass_kg_;
  }
};

TEST_F(ForceAllocatorTest, RequiredForceAddsRollingAndGrade) {
  // (M g + 4 x 3000 + 2 x 2000) x 0.012 on the level; + M g 0.03 on the climb.
  const double rolling_N = (16000.0 * kGravity_mps2 + 16000.0) * 0.012;
  EXPECT_NEAR(forces_.required_force_N(0.5, level_), 0.5 * effective_mass_kg_ + rolling_N, 1e-6);
  const MeasuredState climbing{356.0, 10.0, 0.0}; // centre at 350 m
  EXPECT_NEAR(forces_.required_force_N(0.0, climbing), rolling_N + 16000.0 * kGravity_mps2 * 0.03,
              1e-6);
}

TEST_F(ForceAllocatorTest, CoastBandAvoidsToggling) {
  const auto apply = [&](double force_N) { return forces_.allocate(demand_for(force_N), level_); };
  ForceCommand c = apply(0.5 * band_N_);
  EXPECT_EQ(c.traction_force_N, 0.0);
  EXPECT_EQ(c.brake_force_N, 0.0);
  c = apply(2.0 * band_N_);
  EXPECT_NEAR(c.traction_force_N, 2.0 * band_N_, 1e-6);
  c = apply(0.5 * band_N_); // traction continues inside the band
  EXPECT_NEAR(c.traction_force_N, 0.5 * band_N_, 1e-6);
  c = apply(-0.5 * band_N_); // sign change inside the band: coast, no brake
  EXPECT_EQ(c.traction_force_N, 0.0);
  EXPECT_EQ(c.brake_force_N, 0.0);
  c = apply(-0.9 * band_N_);
  EXPECT_EQ(c.brake_force_N, 0.0);
  c = apply(-2.0 * band_N_);
  EXPECT_NEAR(c.brake_force_N, 2.0 * band_N_, 1e-6);
  c = apply(-0.5 * band_N_); // the brake stays applied inside the band
  EXPECT_NEAR(c.brake_force_N, 0.5 * band_N_, 1e-6);
  c = apply(0.5 * band_N_);
  EXPECT_EQ(c.traction_force_N, 0.0);
  EXPECT_EQ(c.brake_force_N, 0.0);
}

TEST_F(ForceAllocatorTest, TractionAndBrakeLimits) {
  const MeasuredState fast{200.0, 20.0, 0.0};
  EXPECT_NEAR(forces_.allocate(5.0, fast).traction_force_N, 450000.0 / 20.0, 1e-9);
  EXPECT_NEAR(forces_.allocate(-5.0, fast).brake_force_N, effective_mass_kg_ * 1.3, 1e-9);
  EXPECT_NEAR(forces_.allocate(5.0, {200.0, 0.0, 0.0}).traction_force_N, 45000.0, 1e-9);
}

TEST_F(ForceAllocatorTest, HoldBrakeRampsInAtTheJerkLimit) {
  forces_.release();
  const double step_N = effective_mass_kg_ * 0.75 * kPeriod_s;
  EXPECT_NEAR(forces_.hold(level_, 0.8, 0.75, kPeriod_s).brake_force_N, step_N, 1e-9);
  EXPECT_NEAR(forces_.hold(level_, 0.8, 0.75, kPeriod_s).brake_force_N, 2.0 * step_N, 1e-9);
  ForceCommand held;
  for (int i = 0; i < 1000; ++i) {
    held = forces_.hold(level_, 0.8, 0.75, kPeriod_s);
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
  // 50 m before B: a = 0.8, lag 0.3 + 0.8/1.5 s, aimed stop_hold_speed x lag beyond B:
  // v = -0.8 lag + sqrt((0.8 lag)^2 + 1.6 (50 + 0.05 lag)).
  const double lag_s = 0.3 + 0.8 / 1.5;
  const double a_lag = 0.8 * lag_s;
  const DrivingTarget t = ato(test::kStationB_m - 50.0, 8.0, test::kLineSpeed_mps);
  EXPECT_EQ(t.source, ControlSource::station_stop);
  EXPECT_NEAR(t.speed_mps, -a_lag + std::sqrt(a_lag * a_lag + 1.6 * (50.0 + 0.05 * lag_s)), 1e-9);
  // At the stopping point the curve passes the hold speed; beyond it, it is zero.
  EXPECT_NEAR(ato(test::kStationB_m, 0.05, test::kLineSpeed_mps).speed_mps, 0.05, 0.005);
  EXPECT_EQ(ato(test::kStationB_m + 0.2, 0.0, test::kLineSpeed_mps).speed_mps, 0.0);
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
