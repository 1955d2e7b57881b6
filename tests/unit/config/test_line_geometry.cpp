// LineGeometry against hand-computed values on a small hand-built line, and a few
// checks on the reference line.
#include "ifom/common/line_geometry.hpp"
#include "ifom/common/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using namespace ifom;

// 0-1000 m; curve [100, 300] R 200 m, right, transitions 50 m, 0.1 rad; gradient
// [0, 100] +30 per mille; tunnel [400, 800]; limits [100, 300] 15 m/s and
// [500, 600] 10 m/s; line speed 22 m/s; stations at 50 and 900 m.
config::Line small_line() {
  config::Line line;
  line.id = "small";
  line.length_m = 1000.0;
  line.line_speed_limit_mps = 22.0;
  line.stations = {{"X", "X", 50.0, 40.0, 30.0}, {"Y", "Y", 900.0, 40.0, 30.0}};
  line.curves = {{100.0, 300.0, 200.0, 0.1, 50.0, -1}};
  line.gradients = {{0.0, 100.0, 0.03}};
  line.tunnels = {{"T", 400.0, 800.0}};
  line.speed_limits = {{500.0, 600.0, 10.0}, {100.0, 300.0, 15.0}}; // unsorted on purpose
  return line;
}

TEST(LineGeometry, CurvatureAndSuperelevationRampOverTransitions) {
  const LineGeometry g(small_line());
  EXPECT_DOUBLE_EQ(g.conditions_at(99.0).curvature_per_m, 0.0);
  EXPECT_DOUBLE_EQ(g.conditions_at(99.0).curve_radius_m, 0.0);
  const TrackConditions entry = g.conditions_at(125.0); // half way up the entry ramp
  EXPECT_DOUBLE_EQ(entry.curvature_per_m, -0.5 / 200.0);
  EXPECT_DOUBLE_EQ(entry.curve_radius_m, 400.0);
  EXPECT_DOUBLE_EQ(entry.superelevation_rad, 0.05);
  const TrackConditions body = g.conditions_at(200.0);
  EXPECT_DOUBLE_EQ(body.curvature_per_m, -1.0 / 200.0);
  EXPECT_DOUBLE_EQ(body.curve_radius_m, 200.0);
  EXPECT_DOUBLE_EQ(body.superelevation_rad, 0.1);
  const TrackConditions exit = g.conditions_at(290.0); // 10 m before the end
  EXPECT_DOUBLE_EQ(exit.curvature_per_m, -0.2 / 200.0);
  EXPECT_DOUBLE_EQ(exit.superelevation_rad, 0.1 * 0.2);
  EXPECT_DOUBLE_EQ(g.conditions_at(300.0).curvature_per_m, 0.0);
}

TEST(LineGeometry, GradeIsLevelWhereNoGradientIsListed) {
  const LineGeometry g(small_line());
  EXPECT_DOUBLE_EQ(g.conditions_at(0.0).grade, 0.03);
  EXPECT_DOUBLE_EQ(g.conditions_at(99.9).grade, 0.03);
  EXPECT_DOUBLE_EQ(g.conditions_at(100.0).grade, 0.0);
  EXPECT_DOUBLE_EQ(g.conditions_at(700.0).grade, 0.0);
}

TEST(LineGeometry, TunnelMembershipAndLength) {
  const LineGeometry g(small_line());
  EXPECT_FALSE(g.conditions_at(399.0).in_tunnel);
  EXPECT_DOUBLE_EQ(g.conditions_at(399.0).tunnel_length_m, 0.0);
  EXPECT_TRUE(g.conditions_at(400.0).in_tunnel);
  EXPECT_DOUBLE_EQ(g.conditions_at(650.0).tunnel_length_m, 400.0);
  EXPECT_FALSE(g.conditions_at(800.0).in_tunnel);
}

TEST(LineGeometry, SpeedLimitAtUsesLineSpeedOutsideLimits) {
  const LineGeometry g(small_line());
  EXPECT_DOUBLE_EQ(g.speed_limit_at(50.0), 22.0);
  EXPECT_DOUBLE_EQ(g.speed_limit_at(100.0), 15.0);
  EXPECT_DOUBLE_EQ(g.speed_limit_at(299.9), 15.0);
  EXPECT_DOUBLE_EQ(g.speed_limit_at(300.0), 22.0);
  EXPECT_DOUBLE_EQ(g.speed_limit_at(550.0), 10.0);
}

TEST(LineGeometry, SpeedLimitOverAppliesWhileAnyPartIsInTheZone) {
  const LineGeometry g(small_line());
  EXPECT_DOUBLE_EQ(g.speed_limit_over(80.0, 99.0), 22.0);   // not yet in
  EXPECT_DOUBLE_EQ(g.speed_limit_over(86.0, 100.0), 15.0);  // front at the boundary
  EXPECT_DOUBLE_EQ(g.speed_limit_over(150.0, 250.0), 15.0); // wholly inside
  EXPECT_DOUBLE_EQ(g.speed_limit_over(286.5, 300.5), 15.0); // rear still inside
  EXPECT_DOUBLE_EQ(g.speed_limit_over(300.0, 314.0), 22.0); // rear just left
  EXPECT_DOUBLE_EQ(g.speed_limit_over(290.0, 510.0), 10.0); // spans both limits
  EXPECT_DOUBLE_EQ(g.speed_limit_over(510.0, 290.0), 10.0); // arguments in any order
}

TEST(LineGeometry, LimitChangesListsLimitsStartingInHalfOpenRange) {
  const LineGeometry g(small_line());
  const auto all = g.limit_changes(0.0, 500.0);
  ASSERT_EQ(all.size(), 2U);
  EXPECT_DOUBLE_EQ(all[0].start_m, 100.0);
  EXPECT_DOUBLE_EQ(all[0].limit_mps, 15.0);
  EXPECT_DOUBLE_EQ(all[1].start_m, 500.0);
  const auto later = g.limit_changes(100.0, 1000.0);
  ASSERT_EQ(later.size(), 1U);
  EXPECT_DOUBLE_EQ(later[0].start_m, 500.0);
  EXPECT_TRUE(g.limit_changes(600.0, 1000.0).empty());
}

TEST(LineGeometry, StationsByIdAndNextStation) {
  const LineGeometry g(small_line());
  ASSERT_NE(g.station("Y"), nullptr);
  EXPECT_DOUBLE_EQ(g.station("Y")->stopping_point_m, 900.0);
  EXPECT_EQ(g.station("Q"), nullptr);
  EXPECT_EQ(g.next_station(0.0)->id, "X");
  EXPECT_EQ(g.next_station(49.5)->id, "Y"); // within min_distance of X: X is behind
  EXPECT_EQ(g.next_station(49.5, 0.1)->id, "X");
  EXPECT_EQ(g.next_station(900.0), nullptr);
}

TEST(LineGeometry, ReferenceLineBetweenAAndBHasDistinctEnvironments) {
  const config::Line line =
      config::load_line(std::filesystem::path(IFOM_SOURCE_DIR) / "data/lines/reference_line.yaml");
  const LineGeometry g(line);
  const TrackConditions c1 = g.conditions_at(600.0); // R 300 left, +30 per mille
  EXPECT_DOUBLE_EQ(c1.curve_radius_m, 300.0);
  EXPECT_GT(c1.curvature_per_m, 0.0);
  EXPECT_DOUBLE_EQ(c1.grade, 0.03);
  const TrackConditions c2 = g.conditions_at(1015.0); // R 150 right, -25 per mille
  EXPECT_DOUBLE_EQ(c2.curve_radius_m, 150.0);
  EXPECT_LT(c2.curvature_per_m, 0.0);
  EXPECT_DOUBLE_EQ(c2.grade, -0.025);
  const TrackConditions ramp = g.conditions_at(915.0); // half the 30 m entry transition
  EXPECT_DOUBLE_EQ(ramp.curve_radius_m, 300.0);
  EXPECT_DOUBLE_EQ(ramp.superelevation_rad, 0.05);
  EXPECT_TRUE(g.conditions_at(3000.0).in_tunnel);
  EXPECT_DOUBLE_EQ(g.conditions_at(3000.0).tunnel_length_m, 400.0);
  EXPECT_NEAR(g.speed_limit_over(1090.0, 1103.5), 50.0 / 3.6, 1e-12);
}

} // namespace
