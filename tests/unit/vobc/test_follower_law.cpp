// The follower laws behind one interface (follower_law.hpp): the paper's Eq. 23-24
// alone against the project's law, chosen by the controller's follower_law, and what a
// Vobc does with each (the paper's demand is not rate-limited). Hand-made cases.
#include "ifom/vobc/follower.hpp"
#include "ifom/vobc/follower_law.hpp"
#include "ifom/vobc/vobc.hpp"

#include "vobc_test_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ifom::vobc {
namespace {

using test::kGravity_mps2;
using test::kPeriod_s;
using test::kTight;

config::ControllerParams paper_controller() {
  config::ControllerParams c = test::make_controller();
  c.follower_law = config::FollowerLaw::paper_apf;
  return c;
}

// A follower 10 m/s behind a front at 11 m/s, 8 m of gap, the reference 3 m below it
// (D_vmin* 6 m), the front asking for 0.4 m/s^2.
SpacingStatus status() {
  SpacingStatus s;
  s.v2v_fresh = true;
  s.gap_m = 8.0;
  s.protected_gap_m = 8.0;
  s.desired_gap_m = 7.5;
  s.matched_minimum_safe_gap_m = 6.0;
  s.front_speed_mps = 11.0;
  s.front_demanded_acceleration_mps2 = 0.4;
  return s;
}

TEST(PaperApfLaw, KeepsEq24AloneAndAsksEq23WithoutFeedForward) {
  const PaperApfLaw law(paper_controller());
  // Eq. 24 whatever Eq. 9 says, even when D_vmin* + margin is above d_ij.
  EXPECT_EQ(law.reference_gap_m(7.5, 6.0), 7.5);
  EXPECT_EQ(law.reference_gap_m(7.5, 20.0), 7.5);
  SpacingStatus s = status();
  s.spacing_error_m = s.gap_m - law.reference_gap_m(s.desired_gap_m, 6.0); // 0.5 m
  // u = 0.5 tanh(0.5) + 1.0 tanh(11 - 10), nothing of the front's demand.
  EXPECT_NEAR(law.demand_mps2(s, {10.0, 0.0, 22.0}), 0.5 * std::tanh(0.5) + std::tanh(1.0), kTight);
  // No cap by the permitted speed: the protection supervises it.
  EXPECT_NEAR(law.demand_mps2(s, {10.0, 0.0, 10.0}), 0.5 * std::tanh(0.5) + std::tanh(1.0), kTight);
  EXPECT_FALSE(law.jerk_limited());
}

TEST(IfomApfLaw, KeepsTheMarginAboveEq9AndFeedsTheFrontsDemandForward) {
  const config::ControllerParams c = test::make_controller();
  const IfomApfLaw law(c, test::make_vehicle());
  EXPECT_EQ(law.reference_gap_m(7.5, 3.0), 7.5);
  EXPECT_EQ(law.reference_gap_m(7.5, 6.5), 6.5 + c.safe_gap_margin_m);
  SpacingStatus s = status();
  s.front_speed_mps = 10.0;           // matched speeds
  s.matched_minimum_safe_gap_m = 3.0; // room 8 - 3 - 0.75 m: the closing cap does not bind
  s.spacing_error_m = s.gap_m - law.reference_gap_m(s.desired_gap_m, 3.0); // 8 - 7.5
  EXPECT_NEAR(law.demand_mps2(s, {10.0, 0.0, 22.0}), 0.5 * std::tanh(0.5) + 0.4, kTight);
  // Capped so the speed stays limit_margin_mps under the permitted speed.
  EXPECT_NEAR(law.demand_mps2(s, {10.0, 0.0, 10.0}), c.speed_gain_per_s * -c.limit_margin_mps,
              kTight);
  EXPECT_TRUE(law.jerk_limited());
}

TEST(FollowerLaw, TheControllerFileChoosesTheLaw) {
  const config::VehicleParams v = test::make_vehicle();
  EXPECT_NE(dynamic_cast<const IfomApfLaw *>(make_follower_law(test::make_controller(), v).get()),
            nullptr);
  EXPECT_NE(dynamic_cast<const PaperApfLaw *>(make_follower_law(paper_controller(), v).get()),
            nullptr);
}

// 3 km of level straight track with two stations far from the cases.
config::Line flat_line_with_stations_a_b() {
  config::Line line;
  line.id = "flat";
  line.main_track_id = "main";
  line.length_m = 3000.0;
  line.line_speed_limit_mps = 22.0;
  line.stations = {{"A", "Alpha", 100.0, 60.0, 30.0}, {"B", "Bravo", 2800.0, 60.0, 30.0}};
  line.tracks = {{"main", config::TrackKind::main, 3000.0, ""}};
  return line;
}

TEST(FollowerLaw, ThePaperLawsReferenceIsD_ijWithTheSameProtection) {
  const LineGeometry geometry{flat_line_with_stations_a_b()};
  Follower paper(paper_controller(), test::make_vehicle(), geometry, kGravity_mps2);
  Follower ifom(test::make_controller(), test::make_vehicle(), geometry, kGravity_mps2);
  // Front 12 m long at 15 m/s on +1 %, the rear at 15.5 m/s on -1 %, gap 28 m: Eq. 9
  // gives D_vmin = 17.79 m and D_vmin* = 11.85 m (test_follower.cpp's hand calculation).
  FrontVehicle front;
  front.sim_time_s = 10.0;
  front.position_m = 1040.0;
  front.speed_mps = 15.0;
  front.length_m = 12.0;
  front.idle_time_s = 1.0;
  front.emergency_deceleration_mps2 = 1.5;
  front.grade = 0.01;
  const SpacingStatus p = paper.supervise({1000.0, 15.5, 0.0}, -0.01, 10.0, front, {});
  const SpacingStatus i = ifom.supervise({1000.0, 15.5, 0.0}, -0.01, 10.0, front, {});
  EXPECT_NEAR(p.reference_gap_m, 5.0 + 0.25 * 15.5, kTight); // d_ij
  EXPECT_NEAR(i.reference_gap_m, 11.852139175596307 + 1.5, 1e-6);
  EXPECT_EQ(p.minimum_safe_gap_m, i.minimum_safe_gap_m);
  // Below D_vmin both brake: the paper's law meets the same protection.
  const SpacingStatus close = paper.supervise({1010.5, 15.5, 0.0}, -0.01, 10.0, front, {});
  EXPECT_EQ(close.action, SpacingAction::emergency_brake);
}

// One period of a follower 1 m behind its d_ij at the front's speed (no join begins
// within 1 m): the project's law moves the demand by one jerk step, the paper's asks
// Eq. 23 at once.
double first_demand_mps2(const config::ControllerParams &controller) {
  const config::Line line = flat_line_with_stations_a_b();
  Vobc vobc(controller, test::make_vehicle(), 0.0, line);
  const OperationCommand command =
      test::formation_order(config::DrivingProfile::ato, "B", 1, 2, "V1");
  const double speed_mps = 10.0;
  const double own_m = 1000.0;
  const double gap_m = 5.0 + 0.25 * speed_mps + 0.9; // d_ij + 0.9 m
  VobcInputs in = test::inputs(0.0, {own_m, speed_mps, 0.0}, command);
  FrontVehicle front;
  front.sim_time_s = 0.0;
  front.position_m = own_m + gap_m + 12.0;
  front.speed_mps = speed_mps;
  front.length_m = 12.0;
  front.idle_time_s = 1.0;
  front.emergency_deceleration_mps2 = 1.5;
  in.front = front;
  return vobc.update(in, kPeriod_s).demanded_acceleration_mps2;
}

TEST(FollowerLaw, OnlyTheProjectsLawIsJerkLimited) {
  const config::ControllerParams c = test::make_controller();
  EXPECT_NEAR(first_demand_mps2(c), c.max_jerk_mps3 * kPeriod_s, kTight);
  EXPECT_NEAR(first_demand_mps2(paper_controller()), 0.5 * std::tanh(0.9), 1e-9);
}

} // namespace
} // namespace ifom::vobc
