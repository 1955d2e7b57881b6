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

// 0-1000 m, vertical curve radius 2000 m: +30 per mille on [200, 600], -20 per mille
// on [600, 900], level elsewhere. Vertical curves: at 200 m 60 m long [170, 230], at
// 600 m 100 m long [550, 650], at 900 m 40 m long [880, 920].
config::Line hilly_line() {
  config::Line line = small_line();
  line.curves.clear();
  line.gradients = {{600.0, 900.0, -0.02}, {200.0, 600.0, 0.03}}; // unsorted on purpose
  line.vertical_curve_radius_m = 2000.0;
  return line;
}

TEST(LineGeometry, VerticalCurvesAreCentredOnEveryChangeOfGrade) {
  const LineGeometry g(hilly_line());
  const auto &curves = g.vertical_curves();
  ASSERT_EQ(curves.size(), 3U);
  EXPECT_DOUBLE_EQ(curves[0].change_m, 200.0);
  EXPECT_NEAR(curves[0].start_m, 170.0, 1e-12);
  EXPECT_NEAR(curves[0].end_m, 230.0, 1e-12);
  EXPECT_DOUBLE_EQ(curves[0].grade_before, 0.0);
  EXPECT_DOUBLE_EQ(curves[0].grade_after, 0.03);
  EXPECT_NEAR(curves[1].start_m, 550.0, 1e-12);
  EXPECT_NEAR(curves[1].end_m, 650.0, 1e-12);
  EXPECT_NEAR(curves[2].start_m, 880.0, 1e-12);
  EXPECT_NEAR(curves[2].end_m, 920.0, 1e-12);
}

TEST(LineGeometry, GradeVariesLinearlyOverTheVerticalCurves) {
  const LineGeometry g(hilly_line());
  EXPECT_DOUBLE_EQ(g.grade_at(100.0), 0.0);
  EXPECT_DOUBLE_EQ(g.grade_at(170.0), 0.0);
  EXPECT_NEAR(g.grade_at(185.0), 0.0075, 1e-15);
  EXPECT_NEAR(g.grade_at(200.0), 0.015, 1e-15); // half way at the change point
  EXPECT_NEAR(g.conditions_at(230.0).grade, 0.03, 1e-15);
  EXPECT_DOUBLE_EQ(g.grade_at(400.0), 0.03);
  EXPECT_NEAR(g.grade_at(600.0), 0.005, 1e-15); // (0.03 - 0.02) / 2
  EXPECT_NEAR(g.grade_at(625.0), -0.0075, 1e-15);
  EXPECT_DOUBLE_EQ(g.grade_at(750.0), -0.02);
  EXPECT_NEAR(g.grade_at(900.0), -0.01, 1e-15);
  EXPECT_DOUBLE_EQ(g.grade_at(950.0), 0.0);
  EXPECT_DOUBLE_EQ(g.grade_at(-10.0), 0.0); // the grade continues beyond the ends
  EXPECT_DOUBLE_EQ(g.grade_at(1010.0), 0.0);
}

TEST(LineGeometry, ElevationFollowsTheTangentsOutsideTheVerticalCurves) {
  const LineGeometry g(hilly_line());
  EXPECT_DOUBLE_EQ(g.elevation_m(0.0), 0.0);
  EXPECT_DOUBLE_EQ(g.elevation_m(150.0), 0.0);
  // sag curve at 200 m: 0.015 / 2 x 30 m above the tangents' intersection
  EXPECT_NEAR(g.elevation_m(200.0), 0.225, 1e-12);
  EXPECT_NEAR(g.elevation_m(400.0), 0.03 * 200.0, 1e-12);
  // crest at 600 m: the tangents meet 12 m up; the curve passes 100 x 0.05 / 8 below
  EXPECT_NEAR(g.elevation_m(600.0), 12.0 - 0.625, 1e-12);
  EXPECT_NEAR(g.elevation_m(700.0), 12.0 - 0.02 * 100.0, 1e-12);
  EXPECT_NEAR(g.elevation_m(1000.0), 12.0 - 0.02 * 300.0, 1e-12);
}

TEST(LineGeometry, MeanGradeIsTheElevationDifferenceOverTheLength) {
  const LineGeometry g(hilly_line());
  EXPECT_NEAR(g.mean_grade(300.0, 320.0), 0.03, 1e-12);
  EXPECT_NEAR(g.mean_grade(190.0, 210.0), 0.015, 1e-12); // linear grade: its mid value
  // front 10 m onto the slope, rear on the level (160 m): (z(240) - z(160)) / 80
  const double expected = (g.elevation_m(240.0) - g.elevation_m(160.0)) / 80.0;
  EXPECT_NEAR(g.mean_grade(160.0, 240.0), expected, 1e-15);
  EXPECT_DOUBLE_EQ(g.mean_grade(400.0, 400.0), 0.03);
  const TrackConditions under = g.conditions_under(388.0, 400.0);
  EXPECT_NEAR(under.grade, 0.03, 1e-12);
  EXPECT_TRUE(g.conditions_under(395.0, 407.0).in_tunnel); // centre at 401 m
  EXPECT_FALSE(g.conditions_under(387.0, 399.0).in_tunnel);
}

TEST(LineGeometry, MinGradeFindsTheSteepestDownhillOnAStretch) {
  const LineGeometry g(hilly_line());
  EXPECT_DOUBLE_EQ(g.min_grade(0.0, 160.0), 0.0);
  EXPECT_NEAR(g.min_grade(300.0, 600.0), 0.005, 1e-15);
  EXPECT_NEAR(g.min_grade(300.0, 625.0), -0.0075, 1e-15);
  EXPECT_DOUBLE_EQ(g.min_grade(300.0, 1000.0), -0.02);
  EXPECT_DOUBLE_EQ(g.min_grade(1000.0, 300.0), -0.02); // arguments in any order
}

TEST(LineGeometry, OverlappingVerticalCurvesOfAHandBuiltLineAreShortenedToTouch) {
  config::Line line = hilly_line();
  line.gradients = {{200.0, 230.0, 0.03}, {230.0, 600.0, -0.02}};
  // designed: at 200 m 60 m long, at 230 m 100 m long: they overlap
  const auto designed = designed_vertical_curves(line);
  ASSERT_EQ(designed.size(), 3U);
  EXPECT_GT(designed[0].end_m, designed[1].start_m);
  const LineGeometry g(line);
  const auto &curves = g.vertical_curves();
  ASSERT_EQ(curves.size(), 3U);
  // half lengths 30 and 50 m scaled by 30 / 80: they meet at 211.25 m
  EXPECT_NEAR(curves[0].end_m, 211.25, 1e-12);
  EXPECT_NEAR(curves[1].start_m, 211.25, 1e-12);
  EXPECT_NEAR(curves[0].start_m, 188.75, 1e-12); // still centred on the change
  EXPECT_NEAR(curves[1].end_m, 248.75, 1e-12);
  EXPECT_NEAR(g.grade_at(211.25), 0.03, 1e-12);
  EXPECT_NEAR(g.grade_at(248.75), -0.02, 1e-12);
}

TEST(LineGeometry, NoVerticalCurveAtTheEndsOfTheLine) {
  config::Line line = hilly_line();
  line.gradients = {{0.0, 1000.0, 0.01}};
  const LineGeometry g(line);
  EXPECT_TRUE(g.vertical_curves().empty());
  EXPECT_DOUBLE_EQ(g.grade_at(0.0), 0.01);
  EXPECT_DOUBLE_EQ(g.grade_at(999.0), 0.01);
  EXPECT_NEAR(g.elevation_m(500.0), 5.0, 1e-12);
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

TEST(LineGeometry, PlatformAtHoldsTheFrontsAlongThePlatformAndTheOverrun) {
  const LineGeometry g(small_line()); // X: platform [10, 50] m, Y: [860, 900] m
  EXPECT_EQ(g.platform_at(10.0)->id, "X");
  EXPECT_EQ(g.platform_at(50.0)->id, "X");
  EXPECT_EQ(g.platform_at(9.9), nullptr);
  EXPECT_EQ(g.platform_at(50.5), nullptr);
  EXPECT_EQ(g.platform_at(50.5, 1.0)->id, "X");
  EXPECT_EQ(g.platform_at(880.0)->id, "Y");
  EXPECT_EQ(g.platform_at(500.0, 5.0), nullptr);
}

TEST(LineGeometry, ReferenceLineBetweenAAndBHasDistinctEnvironments) {
  const config::Line line =
      config::load_line(std::filesystem::path(IFOM_SOURCE_DIR) / "data/lines/reference_line.yaml");
  const LineGeometry g(line);
  const TrackConditions c1 = g.conditions_at(600.0); // R 300 left, +30 per mille
  EXPECT_DOUBLE_EQ(c1.curve_radius_m, 300.0);
  EXPECT_GT(c1.curvature_per_m, 0.0);
  EXPECT_DOUBLE_EQ(c1.grade, 0.03);
  const TrackConditions c2 = g.conditions_at(1050.0); // R 150 right, -25 per mille
  EXPECT_DOUBLE_EQ(c2.curve_radius_m, 150.0);
  EXPECT_LT(c2.curvature_per_m, 0.0);
  EXPECT_DOUBLE_EQ(c2.grade, -0.025);
  // -25 to +10 per mille at 1400 m: vertical curve of 3000 m x 0.035 = 105 m
  EXPECT_NEAR(g.grade_at(1400.0), -0.0075, 1e-12);
  EXPECT_NEAR(g.grade_at(1347.5), -0.025, 1e-12);
  EXPECT_NEAR(g.grade_at(1452.5), 0.010, 1e-12);
  const TrackConditions ramp = g.conditions_at(915.0); // half the 30 m entry transition
  EXPECT_DOUBLE_EQ(ramp.curve_radius_m, 300.0);
  EXPECT_DOUBLE_EQ(ramp.superelevation_rad, 0.05);
  EXPECT_TRUE(g.conditions_at(3000.0).in_tunnel);
  EXPECT_DOUBLE_EQ(g.conditions_at(3000.0).tunnel_length_m, 400.0);
  EXPECT_NEAR(g.speed_limit_over(1090.0, 1103.5), 50.0 / 3.6, 1e-12);
}

} // namespace
