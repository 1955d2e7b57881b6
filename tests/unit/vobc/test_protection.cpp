#include "ifom/vobc/protection.hpp"

#include "vobc_test_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ifom::vobc {
namespace {

using test::kLineSpeed_mps;
using test::kStationB_m;
using test::kTightCurveLimit_mps;
using test::kTightCurveLimitStart_m;

using test::kGravity_mps2;

class ProtectionTest : public ::testing::Test {
protected:
  config::ControllerParams controller_ = test::make_controller();
  config::VehicleParams vehicle_ = test::make_vehicle();
  LineGeometry geometry_{test::make_line()};
  Protection protection_{controller_, vehicle_, geometry_, kGravity_mps2};

  ProtectionStatus supervise(double position_m, double speed_mps,
                             std::optional<double> end_of_authority_m = std::nullopt) {
    return protection_.supervise({position_m, speed_mps, 0.0}, end_of_authority_m);
  }
};

TEST_F(ProtectionTest, EmergencyBrakeAboveLimitPlusMargin) {
  // Level line speed stretch; the first lower limit is 380 m ahead.
  const double eb_speed_mps = kLineSpeed_mps + controller_.overspeed_eb_margin_mps;
  EXPECT_FALSE(supervise(200.0, eb_speed_mps - 0.01).emergency_brake);
  EXPECT_TRUE(supervise(200.0, eb_speed_mps + 0.01).emergency_brake);
}

TEST_F(ProtectionTest, ServiceBrakeInterventionBetweenLimitAndEbMargin) {
  const ProtectionStatus over = supervise(200.0, kLineSpeed_mps + 0.5);
  EXPECT_TRUE(over.service_brake_intervention);
  EXPECT_FALSE(over.emergency_brake);
  // Released only at the permitted speed minus limit_margin_mps.
  EXPECT_TRUE(supervise(200.0, kLineSpeed_mps - 0.4).service_brake_intervention);
  EXPECT_FALSE(supervise(200.0, kLineSpeed_mps - 0.6).service_brake_intervention);
}

TEST_F(ProtectionTest, EmergencyBrakeLatchedUntilStandstill) {
  ASSERT_TRUE(supervise(200.0, 23.5).emergency_brake);
  EXPECT_TRUE(supervise(210.0, 10.0).emergency_brake);
  EXPECT_TRUE(supervise(220.0, 0.5).emergency_brake);
  EXPECT_FALSE(supervise(221.0, 0.005).emergency_brake);
  EXPECT_FALSE(supervise(221.0, 0.0).emergency_brake);
}

TEST_F(ProtectionTest, EmergencyCurveToLowerLimitAhead) {
  // 50 m before the 12 m/s limit, level under the vehicle: a_e = 1.5, t_free = 1 s, target
  // 12 + 1 m/s: v + (v^2 - 13^2) / 3 = 50, v = -1.5 + sqrt(2.25 + 150 + 169).
  const double front_m = kTightCurveLimitStart_m - 50.0;
  const double expected_mps = -1.5 + std::sqrt(2.25 + 150.0 + 169.0);
  EXPECT_NEAR(supervise(front_m, 10.0).eb_intervention_speed_mps, expected_mps, 1e-9);
  EXPECT_FALSE(supervise(front_m, expected_mps - 0.05).emergency_brake);
  EXPECT_TRUE(supervise(front_m, expected_mps + 0.05).emergency_brake);
}

TEST_F(ProtectionTest, EmergencyCurveToSupervisedLocation) {
  // Supervised location 2 m beyond the stopping point; 12 m before it:
  // v + v^2 / 3 = 12, v = -1.5 + sqrt(2.25 + 36).
  const double front_m = kStationB_m - 10.0;
  const double expected_mps = -1.5 + std::sqrt(2.25 + 36.0);
  EXPECT_NEAR(supervise(front_m, 1.0, kStationB_m).eb_intervention_speed_mps, expected_mps, 1e-9);
  EXPECT_FALSE(supervise(front_m, expected_mps - 0.05, kStationB_m).emergency_brake);
  EXPECT_TRUE(supervise(front_m, expected_mps + 0.05, kStationB_m).emergency_brake);
}

TEST_F(ProtectionTest, DownhillGradeReducesEmergencyDeceleration) {
  EXPECT_NEAR(protection_.emergency_curve(900.0, 1000.0).deceleration_mps2,
              1.5 + kGravity_mps2 * test::kDownhillSlope, 1e-12);
  // The 3 % climb is not credited.
  EXPECT_DOUBLE_EQ(protection_.emergency_curve(250.0, 450.0).deceleration_mps2, 1.5);
}

TEST_F(ProtectionTest, PermittedSpeedCoversTheWholeLength) {
  EXPECT_EQ(supervise(575.0, 0.0).permitted_speed_mps, kLineSpeed_mps);
  EXPECT_EQ(supervise(585.0, 0.0).permitted_speed_mps, kTightCurveLimit_mps);
  // Front out of the limit at 820 m, rear (12 m behind) still in it.
  const ProtectionStatus leaving = supervise(830.0, 0.0);
  EXPECT_EQ(leaving.permitted_speed_front_mps, kLineSpeed_mps);
  EXPECT_EQ(leaving.permitted_speed_mps, kTightCurveLimit_mps);
  EXPECT_EQ(supervise(833.0, 0.0).permitted_speed_mps, kLineSpeed_mps);
}

TEST(LowerLimitsAhead, OnlyLimitsLowerThanTheOneBefore) {
  config::Line line = test::make_line();
  // A 20 m/s stretch right after the 12 m/s one: a rise, not a target.
  line.speed_limits.insert(line.speed_limits.begin() + 1,
                           {test::kTightCurveLimitEnd_m, 900.0, 20.0});
  const LineGeometry geometry(line);
  const auto limits = lower_limits_ahead(geometry, 0.0, 2000.0, kLineSpeed_mps);
  ASSERT_EQ(limits.size(), 2u);
  EXPECT_EQ(limits[0].start_m, kTightCurveLimitStart_m);
  EXPECT_EQ(limits[0].limit_mps, kTightCurveLimit_mps);
  EXPECT_EQ(limits[1].start_m, test::kWideCurveLimitStart_m);
  EXPECT_TRUE(lower_limits_ahead(geometry, 1000.0, 2000.0, kLineSpeed_mps).empty());
}

TEST_F(ProtectionTest, ALeaderIsPermittedOnlyWhatHoldsOverItsWholeFormation) {
  // The 12 m/s limit of the tight curve ends at 820 m. The leader's front at 900 m
  // and its own rear (12 m) are past it, but its formation's last member's rear at
  // 810 m is still inside: the leader is held to 12 m/s.
  using test::kTightCurveLimitEnd_m;
  const MeasuredState leader{900.0, 11.0, 0.0};
  EXPECT_DOUBLE_EQ(protection_.supervise(leader, std::nullopt).permitted_speed_mps, kLineSpeed_mps);
  EXPECT_DOUBLE_EQ(
      protection_.supervise(leader, std::nullopt, kTightCurveLimitEnd_m - 10.0).permitted_speed_mps,
      kTightCurveLimit_mps);
  // A formation rear ahead of the own rear never narrows the stretch.
  EXPECT_DOUBLE_EQ(protection_.supervise(leader, std::nullopt, 895.0).permitted_speed_mps,
                   kLineSpeed_mps);
}

} // namespace
} // namespace ifom::vobc
