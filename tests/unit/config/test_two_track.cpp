// Two-track lines (layout: two_track): the loader's expansion of the UP track into the
// circuit, the pieces and physical chainage, side tracks with their own chainage,
// stabling points and vehicles parked at them; data/lines/two_track_line.yaml.
#include "ifom/common/line_geometry.hpp"
#include "ifom/common/line_pieces.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "source_dir.hpp"
#include "test_data.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace ifom::config;
using ifom::LineGeometry;
using ifom::physical_chainage_m;
using ifom::piece_at;
using ifom::config::test::kDataDir;
using ifom::config::test::kmh;
using ifom::test::kSource;

// line_two_track_good.yaml: L = 1000, T = 200: UP [0, 1000], LOOP-D [1000, 1200],
// DOWN [1200, 2200] (x = 2200 - p), LOOP-A [2200, 2400].
class SmallTwoTrack : public testing::Test {
protected:
  SmallTwoTrack() : line(load_line(kDataDir / "line_two_track_good.yaml")) {}
  Line line;
};

TEST_F(SmallTwoTrack, CircuitIsTwiceTheTrackAndTwiceTheLoop) {
  EXPECT_DOUBLE_EQ(line.length_m, 2400.0);
  EXPECT_DOUBLE_EQ(line.tracks[0].length_m, 2400.0);
  EXPECT_DOUBLE_EQ(line.tracks[0].start_m, 0.0);
  ASSERT_EQ(line.pieces.size(), 4u);
  const std::vector<std::string> ids{"UP", "LOOP-D", "DOWN", "LOOP-A"};
  const std::vector<double> bounds{0.0, 1000.0, 1200.0, 2200.0, 2400.0};
  const std::vector<int> directions{1, 0, -1, 0};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(line.pieces[k].id, ids[k]);
    EXPECT_DOUBLE_EQ(line.pieces[k].start_m, bounds[k]);
    EXPECT_DOUBLE_EQ(line.pieces[k].end_m, bounds[k + 1]);
    EXPECT_EQ(line.pieces[k].direction, directions[k]);
  }
}

TEST_F(SmallTwoTrack, EveryStationStopsOnBothTracksPlatformsOpposite) {
  ASSERT_EQ(line.stations.size(), 4u);
  const std::vector<std::string> ids{"A-up", "B-up", "B-down", "A-down"};
  const std::vector<double> stops{100.0, 900.0, 2200.0 - 860.0, 2200.0 - 60.0};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(line.stations[k].id, ids[k]);
    EXPECT_DOUBLE_EQ(line.stations[k].stopping_point_m, stops[k]);
    EXPECT_DOUBLE_EQ(line.stations[k].platform_length_m, 40.0);
  }
  EXPECT_EQ(line.stations[0].name, "A (up)");
  EXPECT_EQ(line.stations[2].name, "Bridge (down)");
  EXPECT_DOUBLE_EQ(line.stations[2].dwell_s, 20.0);
  // B's platform is [860, 900] in x; B-down's [1300, 1340] in p is [860, 900] in x too.
  EXPECT_DOUBLE_EQ(physical_chainage_m(line, 1340.0), 860.0);
  EXPECT_DOUBLE_EQ(physical_chainage_m(line, 1300.0), 900.0);
}

TEST_F(SmallTwoTrack, CurvesGradientsTunnelsAndLimitsAreMirroredOntoDown) {
  ASSERT_EQ(line.curves.size(), 4u);
  const Curve &mirrored = line.curves[2];
  EXPECT_DOUBLE_EQ(mirrored.start_m, 1800.0); // [200, 400] in x
  EXPECT_DOUBLE_EQ(mirrored.end_m, 2000.0);
  EXPECT_DOUBLE_EQ(mirrored.radius_m, 300.0);
  EXPECT_DOUBLE_EQ(mirrored.superelevation_rad, 0.08);
  EXPECT_DOUBLE_EQ(mirrored.transition_m, 40.0);
  EXPECT_EQ(line.curves[0].direction, 1); // left on UP, right on DOWN
  EXPECT_EQ(mirrored.direction, -1);
  for (const std::size_t k : {std::size_t{1}, std::size_t{3}}) { // the turning loops
    EXPECT_DOUBLE_EQ(line.curves[k].end_m - line.curves[k].start_m, 200.0);
    EXPECT_DOUBLE_EQ(line.curves[k].radius_m, 40.0);
    EXPECT_DOUBLE_EQ(line.curves[k].transition_m, 20.0);
    EXPECT_EQ(line.curves[k].direction, 1);
  }
  EXPECT_DOUBLE_EQ(line.curves[1].start_m, 1000.0);
  EXPECT_DOUBLE_EQ(line.curves[3].start_m, 2200.0);

  ASSERT_EQ(line.gradients.size(), 2u);
  EXPECT_DOUBLE_EQ(line.gradients[1].start_m, 1600.0); // [300, 600] in x
  EXPECT_DOUBLE_EQ(line.gradients[1].end_m, 1900.0);
  EXPECT_DOUBLE_EQ(line.gradients[0].slope, 0.02);
  EXPECT_DOUBLE_EQ(line.gradients[1].slope, -0.02); // uphill A -> D is downhill D -> A

  ASSERT_EQ(line.tunnels.size(), 2u);
  EXPECT_EQ(line.tunnels[0].id, "T1-up");
  EXPECT_EQ(line.tunnels[1].id, "T1-down");
  EXPECT_DOUBLE_EQ(line.tunnels[1].start_m, 1400.0);
  EXPECT_DOUBLE_EQ(line.tunnels[1].end_m, 1600.0);

  // UP's curve limit, the loops' 25 km/h, the mirror, and the circuit limits (the one
  // at [1750, 1850] overlaps the mirrored [1800, 2000] and the lower applies).
  const std::vector<SpeedLimit> expected{
      {200.0, 400.0, 70.0 * kmh},   {490.0, 530.0, 40.0 * kmh},   {1000.0, 1200.0, 25.0 * kmh},
      {1750.0, 1850.0, 40.0 * kmh}, {1850.0, 2000.0, 70.0 * kmh}, {2200.0, 2400.0, 25.0 * kmh}};
  ASSERT_EQ(line.speed_limits.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_DOUBLE_EQ(line.speed_limits[k].start_m, expected[k].start_m) << k;
    EXPECT_DOUBLE_EQ(line.speed_limits[k].end_m, expected[k].end_m) << k;
    EXPECT_NEAR(line.speed_limits[k].limit_mps, expected[k].limit_mps, 1e-12) << k;
  }
}

TEST_F(SmallTwoTrack, GeometryRunsTheCircuitAndItsElevationCloses) {
  const LineGeometry g(line);
  EXPECT_NEAR(g.speed_limit_at(1100.0), 25.0 * kmh, 1e-12); // LOOP-D
  EXPECT_NEAR(g.speed_limit_at(2300.0), 25.0 * kmh, 1e-12); // LOOP-A
  EXPECT_DOUBLE_EQ(g.conditions_at(1100.0).curve_radius_m, 40.0);
  EXPECT_LT(g.conditions_at(1900.0).curvature_per_m, 0.0); // right-hand on DOWN
  EXPECT_GT(g.conditions_at(300.0).curvature_per_m, 0.0);
  EXPECT_DOUBLE_EQ(g.grade_at(1750.0), -0.02);
  EXPECT_TRUE(g.conditions_at(1500.0).in_tunnel);
  EXPECT_NEAR(g.elevation_m(1000.0), 6.0, 1e-9); // D is 6 m above A
  EXPECT_NEAR(g.elevation_m(1100.0), 6.0, 1e-9); // the loop is level
  EXPECT_NEAR(g.elevation_m(2200.0), 0.0, 1e-9); // back at A
  EXPECT_NEAR(g.elevation_m(1400.0), 6.0, 1e-9); // DOWN x = 800: still at D's level
  const auto curves = ifom::designed_vertical_curves(line);
  for (std::size_t k = 0; k + 1 < curves.size(); ++k) {
    EXPECT_LE(curves[k].end_m, curves[k + 1].start_m);
  }
}

TEST_F(SmallTwoTrack, PiecesAndPhysicalChainage) {
  EXPECT_EQ(piece_at(line, 0.0)->id, "UP");
  EXPECT_EQ(piece_at(line, 999.0)->id, "UP");
  EXPECT_EQ(piece_at(line, 1000.0)->id, "LOOP-D");
  EXPECT_EQ(piece_at(line, 1200.0)->id, "DOWN");
  EXPECT_EQ(piece_at(line, 2200.0)->id, "LOOP-A");
  EXPECT_EQ(piece_at(line, 2400.0)->id, "LOOP-A");
  EXPECT_EQ(piece_at(line, -1.0), nullptr);
  EXPECT_EQ(piece_at(line, 2401.0), nullptr);
  EXPECT_DOUBLE_EQ(physical_chainage_m(line, 100.0), 100.0);
  EXPECT_DOUBLE_EQ(physical_chainage_m(line, 1100.0), 100.0); // 100 m into LOOP-D
  EXPECT_DOUBLE_EQ(physical_chainage_m(line, 1200.0), 1000.0);
  EXPECT_DOUBLE_EQ(physical_chainage_m(line, 1340.0), 860.0);
  EXPECT_DOUBLE_EQ(physical_chainage_m(line, 2150.0), 50.0);
  EXPECT_DOUBLE_EQ(physical_chainage_m(line, 2300.0), 100.0); // 100 m into LOOP-A
  EXPECT_DOUBLE_EQ(physical_chainage_m(line, 2400.0), 200.0);
}

TEST_F(SmallTwoTrack, SideTrackHasItsOwnChainageRangeAndStablingPoints) {
  ASSERT_EQ(line.tracks.size(), 2u);
  EXPECT_EQ(line.tracks[1].id, "DEPOT");
  EXPECT_DOUBLE_EQ(line.tracks[1].start_m, 520.0);
  EXPECT_DOUBLE_EQ(line.tracks[1].end_m(), 800.0);
  EXPECT_EQ(line.switches[1].reverse_track, "DEPOT"); // two switches lead to DEPOT
  EXPECT_EQ(line.sections.back().id, "DEPOT-1");
  EXPECT_DOUBLE_EQ(line.sections.back().start_m, 520.0);
  ASSERT_EQ(line.stabling_points.size(), 2u);
  EXPECT_EQ(line.stabling_points[0].id, "S1");
  EXPECT_EQ(line.stabling_points[0].track_id, "DEPOT");
  EXPECT_DOUBLE_EQ(line.stabling_points[0].stopping_point_m, 790.0);
  const LineGeometry g(line);
  ASSERT_NE(g.stabling_point("S2"), nullptr);
  EXPECT_DOUBLE_EQ(g.stabling_point("S2")->stopping_point_m, 780.0);
  EXPECT_EQ(g.stabling_point("A-up"), nullptr);
  EXPECT_EQ(g.station("S1"), nullptr); // stabling points are never stations
  EXPECT_EQ(g.next_station(780.0)->id, "B-up");
}

TEST(OneTrackLine, ReferenceLineHasNoPiecesAndIdentityChainage) {
  const Line line = load_line(kSource / "data/lines/reference_line.yaml");
  EXPECT_TRUE(line.pieces.empty());
  EXPECT_TRUE(line.stabling_points.empty());
  EXPECT_DOUBLE_EQ(line.length_m, 6500.0);
  ASSERT_EQ(line.stations.size(), 4u);
  EXPECT_EQ(line.stations[0].id, "A");
  EXPECT_EQ(line.curves.size(), 5u);
  EXPECT_EQ(line.speed_limits.size(), 5u);
  EXPECT_EQ(line.tunnels[0].id, "T1");
  for (const auto &t : line.tracks) {
    EXPECT_DOUBLE_EQ(t.start_m, 0.0);
  }
  EXPECT_EQ(piece_at(line, 100.0), nullptr);
  EXPECT_DOUBLE_EQ(physical_chainage_m(line, 1234.0), 1234.0);
}

TEST(TwoTrackLineFile, LoadsWithItsCircuitDepotsRoutesAndStablingPoints) {
  const Line line = load_line(kSource / "data/lines/two_track_line.yaml");
  EXPECT_EQ(line.id, "two_track_line");
  EXPECT_DOUBLE_EQ(line.length_m, 6080.0);
  ASSERT_EQ(line.pieces.size(), 4u);
  EXPECT_DOUBLE_EQ(line.pieces[1].start_m, 2800.0);
  EXPECT_DOUBLE_EQ(line.pieces[2].start_m, 3040.0);
  EXPECT_DOUBLE_EQ(line.pieces[3].start_m, 5840.0);
  const std::vector<std::string> ids{"A-up",   "B-up",   "C-up",   "D-up",
                                     "D-down", "C-down", "B-down", "A-down"};
  const std::vector<double> stops{200, 1000, 1800, 2600, 3280, 4080, 4880, 5680};
  ASSERT_EQ(line.stations.size(), ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    EXPECT_EQ(line.stations[k].id, ids[k]);
    EXPECT_DOUBLE_EQ(line.stations[k].stopping_point_m, stops[k]);
  }
  ASSERT_EQ(line.tracks.size(), 3u);
  EXPECT_EQ(line.tracks[1].id, "DEPOT-U");
  EXPECT_DOUBLE_EQ(line.tracks[1].start_m, 1130.0);
  EXPECT_DOUBLE_EQ(line.tracks[1].end_m(), 1470.0);
  EXPECT_EQ(line.tracks[2].id, "DEPOT-D");
  EXPECT_DOUBLE_EQ(line.tracks[2].start_m, 4230.0);
  EXPECT_DOUBLE_EQ(line.tracks[2].end_m(), 4570.0);
  ASSERT_EQ(line.routes.size(), 8u);
  const Route &out = line.routes[3];
  EXPECT_EQ(out.id, "W2-OUT");
  EXPECT_EQ(out.from_track, "DEPOT-U");
  EXPECT_EQ(out.to_track, "MAIN");
  EXPECT_DOUBLE_EQ(out.leave_m, 1470.0);
  EXPECT_DOUBLE_EQ(out.join_m, 1470.0);
  EXPECT_DOUBLE_EQ(out.exit_m, 1500.0);
  ASSERT_EQ(line.stabling_points.size(), 12u);
  EXPECT_EQ(line.stabling_points[6].id, "D1");
  EXPECT_EQ(line.stabling_points[6].track_id, "DEPOT-D");
  EXPECT_DOUBLE_EQ(line.stabling_points[6].stopping_point_m, 4560.0);
  EXPECT_DOUBLE_EQ(line.stabling_points[11].stopping_point_m, 4360.0);
  // the lookups by id every consumer uses
  EXPECT_EQ(line.stabling_point("D1"), &line.stabling_points[6]);
  EXPECT_EQ(line.stabling_point("D9"), nullptr);
  EXPECT_TRUE(line.has_stabling_points("DEPOT-D"));
  EXPECT_FALSE(line.has_stabling_points(line.main_track_id));
  ASSERT_NE(line.track("DEPOT-U"), nullptr);
  EXPECT_EQ(line.track("DEPOT-U")->kind, ifom::config::TrackKind::depot);
  EXPECT_EQ(line.track("NONE"), nullptr);

  const LineGeometry g(line);
  EXPECT_NEAR(g.speed_limit_at(1110.0), 40.0 * kmh, 1e-12); // W1
  EXPECT_NEAR(g.speed_limit_at(4210.0), 40.0 * kmh, 1e-12); // W3, inside the mirrored R 200
  EXPECT_NEAR(g.speed_limit_at(4160.0), 55.0 * kmh, 1e-12); // the mirrored R 200 curve
  EXPECT_NEAR(g.speed_limit_at(4580.0), 40.0 * kmh, 1e-12); // W4
  EXPECT_NEAR(g.speed_limit_at(2900.0), 25.0 * kmh, 1e-12); // LOOP-D
  EXPECT_NEAR(g.speed_limit_at(4700.0), 80.0 * kmh, 1e-12); // no switch opposite W1 on DOWN
  EXPECT_DOUBLE_EQ(g.conditions_at(4215.0).curve_radius_m, 200.0);
  EXPECT_GT(g.conditions_at(4215.0).curvature_per_m, 0.0); // right on UP, left on DOWN
  EXPECT_TRUE(g.conditions_at(3700.0).in_tunnel);          // T1-down [3590, 3790]
  EXPECT_DOUBLE_EQ(g.grade_at(3740.0), -0.02);             // [1900, 2300] in x
  EXPECT_NEAR(g.elevation_m(2800.0), 17.0, 1e-9);
  EXPECT_NEAR(g.elevation_m(5840.0), 0.0, 1e-9);
}

TEST(TwoTrackScenario, VehiclesParkAtStablingPointsOnTheirTracks) {
  const Scenario s = load_scenario(kDataDir / "scenario_two_track_good.yaml");
  const ScenarioVehicle &v1 = s.vehicle("V1");
  EXPECT_EQ(v1.initial_track_id, "MAIN");
  EXPECT_FALSE(v1.parked);
  EXPECT_DOUBLE_EQ(v1.initial_position_m, 200.0); // A-up
  const ScenarioVehicle &p1 = s.vehicle("P1");
  EXPECT_TRUE(p1.parked);
  EXPECT_EQ(p1.initial_track_id, "DEPOT-U");
  EXPECT_DOUBLE_EQ(p1.initial_position_m, 1460.0);
  const ScenarioVehicle &p2 = s.vehicle("P2");
  EXPECT_EQ(p2.initial_track_id, "DEPOT-D");
  EXPECT_DOUBLE_EQ(p2.initial_position_m, 4560.0);
  // P3 stands on MAIN at P1's chainage: another track, no overlap.
  const ScenarioVehicle &p3 = s.vehicle("P3");
  EXPECT_TRUE(p3.parked);
  EXPECT_EQ(p3.initial_track_id, "MAIN");
  EXPECT_DOUBLE_EQ(p3.initial_position_m, 1460.0);
}

TEST(TwoTrackScenario, OneTrackScenariosStartOnTheMainTrack) {
  const Scenario s = load_scenario(kSource / "scenarios" / "three_vehicle_ifom.yaml");
  for (const auto &v : s.vehicles) {
    EXPECT_EQ(v.initial_track_id, "MAIN") << v.id;
  }
}

} // namespace
