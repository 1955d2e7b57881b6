#include "ifom/vobc/braking_curve.hpp"

#include <gtest/gtest.h>

namespace ifom::vobc {
namespace {

constexpr double kTolerance = 1e-9;

// Emergency brake: a_e = 1.5 m/s^2, t_free = 1 s.
constexpr BrakingCurve kEmergency{1.5, 1.0, 0.0};

TEST(BrakingCurve, EmergencyDistanceIsIdleRunPlusParabola) {
  // 15 m/s x 1 s + 15^2 / (2 x 1.5) = 15 + 75 m.
  EXPECT_NEAR(kEmergency.distance_m(15.0, 0.0), 90.0, kTolerance);
  // to 10 m/s: 15 + (225 - 100) / 3 m.
  EXPECT_NEAR(kEmergency.distance_m(15.0, 10.0), 15.0 + 125.0 / 3.0, kTolerance);
}

TEST(BrakingCurve, SpeedIsTheInverseOfDistance) {
  EXPECT_NEAR(kEmergency.speed_mps(90.0, 0.0), 15.0, kTolerance);
  EXPECT_NEAR(kEmergency.speed_mps(15.0 + 125.0 / 3.0, 10.0), 15.0, kTolerance);
  // 12 m before the point: v + v^2 / 3 = 12, v = -1.5 + sqrt(2.25 + 36).
  EXPECT_NEAR(kEmergency.speed_mps(12.0, 0.0), 4.684658438426491, 1e-12);
}

TEST(BrakingCurve, SpeedIsZeroAtAndBeyondThePoint) {
  EXPECT_EQ(kEmergency.speed_mps(0.0, 0.0), 0.0);
  EXPECT_EQ(kEmergency.speed_mps(-3.0, 0.0), 0.0);
}

TEST(BrakingCurve, JerkLimitedServiceDistanceAddsTheRamps) {
  // a = 0.8 m/s^2, J = 0.75 m/s^3, idle 0.3 s: ramps a / (2 J) = 0.5333 s at both ends.
  const double ramp_s = 0.8 / (2.0 * 0.75);
  const BrakingCurve service{0.8, 0.3 + ramp_s, ramp_s};
  // (20^2 - 10^2) / 1.6 + (20 + 10) x 0.5333 + 0.3 x 20 = 187.5 + 16 + 6 m.
  EXPECT_NEAR(service.distance_m(20.0, 10.0), 209.5, 1e-9);
  EXPECT_NEAR(service.speed_mps(209.5, 10.0), 20.0, 1e-9);
}

TEST(BrakingCurve, SlopeFollowsTheCurveAtTheVehicleSpeed) {
  const BrakingCurve service{0.8, 0.5, 0.0};
  // dv/dt = -v / (v / a + lag) = -4 / (5 + 0.5).
  EXPECT_NEAR(service.slope_mps2(4.0, 4.0), -4.0 / 5.5, kTolerance);
  // Tends to -a at high speed, to 0 at standstill.
  EXPECT_GT(service.slope_mps2(200.0, 200.0), -0.8);
  EXPECT_LT(service.slope_mps2(200.0, 200.0), -0.79);
  EXPECT_EQ(service.slope_mps2(0.0, 0.0), 0.0);
}

} // namespace
} // namespace ifom::vobc
