// Circulation on a two-track line's circuit (docs/design.md, "Lines and tracks"): the
// one rule that differences two positions across the wrap (distance_ahead_m), running
// chainages, the line's geometry looked up across the wrap, the radar sets and the
// loader's "ahead" of a destination; and that a line that is not a circuit keeps plain
// differences.
#include "ifom/common/line_geometry.hpp"
#include "ifom/common/line_pieces.hpp"
#include "ifom/common/radar_neighbours.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "source_dir.hpp"
#include "test_data.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace ifom;
using ifom::config::test::kmh;
using ifom::test::kSource;

// data/lines/two_track_line.yaml: a circuit of 6080 m, LOOP-A [5840, 6080] at 25 km/h.
class Circuit : public testing::Test {
protected:
  Circuit() : line(config::load_line(kSource / "data/lines/two_track_line.yaml")) {}
  config::Line line;
};

TEST_F(Circuit, DistanceAheadTakesTheDifferenceAcrossTheWrap) {
  ASSERT_TRUE(is_circuit(line));
  ASSERT_DOUBLE_EQ(line.length_m, 6080.0);
  EXPECT_DOUBLE_EQ(distance_ahead_m(line, 6070.0, 10.0), 20.0);
  EXPECT_DOUBLE_EQ(distance_ahead_m(line, 10.0, 6070.0), -20.0);
  EXPECT_DOUBLE_EQ(distance_ahead_m(line, 1000.0, 1800.0), 800.0);
  // Half a lap either way by default; with behind_m a point is ahead unless that close
  // behind: D-up (2600) to A-down (5680) is 3080 m ahead.
  EXPECT_DOUBLE_EQ(distance_ahead_m(line, 2600.0, 5680.0), 3080.0 - 6080.0);
  EXPECT_DOUBLE_EQ(distance_ahead_m(line, 2600.0, 5680.0, kOverrunAllowance_m), 3080.0);
  EXPECT_NEAR(distance_ahead_m(line, 200.3, 200.0, kOverrunAllowance_m), -0.3, 1e-9);
  // Running chainages of any lap are the same places.
  EXPECT_NEAR(distance_ahead_m(line, 6070.0 + 3 * 6080.0, 10.0), 20.0, 1e-9);
}

TEST_F(Circuit, RunningChainagesRunOnAcrossTheWrap) {
  EXPECT_DOUBLE_EQ(circuit_chainage_m(line, 6090.0), 10.0);
  EXPECT_DOUBLE_EQ(circuit_chainage_m(line, -5.0), 6075.0);
  EXPECT_DOUBLE_EQ(running_chainage_m(line, 10.0, 2), 10.0 + 2 * 6080.0);
  // A-up's stopping point seen from a front in LOOP-A of lap 1: on lap 2.
  EXPECT_DOUBLE_EQ(running_chainage_near_m(line, 6000.0 + 6080.0, 200.0, kOverrunAllowance_m),
                   200.0 + 2 * 6080.0);
  EXPECT_DOUBLE_EQ(running_chainage_near_m(line, 6100.0, 6070.0), 6070.0);
}

TEST(NotACircuit, PositionsAreDifferencedPlainly) {
  const config::Line line = config::load_line(kSource / "data/lines/reference_line.yaml");
  ASSERT_FALSE(is_circuit(line));
  EXPECT_DOUBLE_EQ(distance_ahead_m(line, 6070.0, 10.0), -6060.0);
  EXPECT_DOUBLE_EQ(distance_ahead_m(line, 6070.0, 10.0, kOverrunAllowance_m), -6060.0);
  EXPECT_DOUBLE_EQ(circuit_chainage_m(line, 6090.0), 6090.0);
  EXPECT_DOUBLE_EQ(running_chainage_m(line, 10.0, 2), 10.0);
  EXPECT_DOUBLE_EQ(running_chainage_near_m(line, 6000.0, 200.0), 200.0);
  EXPECT_FALSE(extent_overlaps(line, -5.0, 8.5, 6000.0, 6080.0));
}

TEST_F(Circuit, AnExtentAcrossTheWrapOverlapsBothEndsOfTheCircuit) {
  // Front 8.5 m into UP, rear 5 m back in LOOP-A.
  EXPECT_TRUE(extent_overlaps(line, -5.0, 8.5, 0.0, 400.0));
  EXPECT_TRUE(extent_overlaps(line, -5.0, 8.5, 5840.0, 6080.0));
  EXPECT_FALSE(extent_overlaps(line, -5.0, 8.5, 5840.0, 6070.0));
  EXPECT_FALSE(extent_overlaps(line, 20.0, 33.5, 5840.0, 6080.0));
}

TEST_F(Circuit, GeometryIsTheSameOnEveryLap) {
  const LineGeometry geometry(line);
  for (const double p : {450.0, 2100.0, 3500.0, 5900.0}) {
    const TrackConditions a = geometry.conditions_at(p);
    const TrackConditions b = geometry.conditions_at(p + 2 * 6080.0);
    EXPECT_DOUBLE_EQ(a.grade, b.grade) << p;
    EXPECT_DOUBLE_EQ(a.curvature_per_m, b.curvature_per_m) << p;
    EXPECT_EQ(a.in_tunnel, b.in_tunnel) << p;
    EXPECT_DOUBLE_EQ(geometry.speed_limit_at(p), geometry.speed_limit_at(p + 6080.0)) << p;
  }
  // The circuit closes in height: a level body across the wrap (both loops and the
  // ends of UP are level).
  EXPECT_NEAR(geometry.mean_grade(-5.0, 8.5), 0.0, 1e-9);
  EXPECT_NEAR(geometry.elevation_m(6080.0), geometry.elevation_m(0.0), 1e-9);
}

TEST_F(Circuit, SpeedLimitsAcrossTheWrap) {
  const LineGeometry geometry(line);
  // A body with its rear still in LOOP-A keeps the loop's 25 km/h.
  EXPECT_NEAR(geometry.speed_limit_over(-5.0, 8.5), 25.0 * kmh, 1e-9);
  EXPECT_NEAR(geometry.speed_limit_over(20.0, 33.5), 80.0 * kmh, 1e-9);
  // Looking ahead from DOWN into the next lap: LOOP-A's limit, then UP's first (400 m)
  // in the running chainage of the lap that begins at 6080 m.
  const auto changes = geometry.limit_changes(5500.0, 6080.0 + 500.0);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_DOUBLE_EQ(changes[0].start_m, 5840.0);
  EXPECT_DOUBLE_EQ(changes[1].start_m, 6080.0 + 400.0);
  EXPECT_NEAR(changes[1].limit_mps, 70.0 * kmh, 1e-9);
  // The lowest grade ahead includes UP's -15 per mille on the next lap.
  EXPECT_NEAR(geometry.min_grade(5700.0, 6080.0 + 900.0), -0.015, 1e-12);
}

TEST_F(Circuit, NextStationAfterTheLastIsTheFirstOfTheNextLap) {
  const LineGeometry geometry(line);
  ASSERT_NE(geometry.next_station(5680.0), nullptr);
  EXPECT_EQ(geometry.next_station(5680.0)->id, "A-up");
  EXPECT_EQ(geometry.next_station(2600.0)->id, "D-down");
}

TEST_F(Circuit, RadarSetsSeeTheVehicleAheadAcrossTheWrap) {
  config::Scenario scenario = config::load_scenario(kSource / "scenarios/two_track_day.yaml");
  std::vector<NeighbourVehicle> vehicles = RadarNeighbours::at_start(scenario);
  // The first vehicle just across the wrap, the second close behind it in LOOP-A; the
  // others far away.
  vehicles[0].track_id = vehicles[1].track_id = "MAIN";
  vehicles[0].front_m = 10.0;
  vehicles[1].front_m = 6060.0;
  for (std::size_t k = 2; k < vehicles.size(); ++k) {
    vehicles[k].track_id = "MAIN";
    vehicles[k].front_m = 2000.0 + 300.0 * static_cast<double>(k);
  }
  RadarNeighbours neighbours(scenario, 1);
  const auto &sets = neighbours.update(vehicles);
  const auto sees = [&](std::size_t i, std::size_t j) {
    return std::find(sets[i].begin(), sets[i].end(), vehicles[j].id) != sets[i].end();
  };
  EXPECT_TRUE(sees(1, 0));  // ahead across the wrap
  EXPECT_FALSE(sees(0, 1)); // behind it
}

TEST_F(Circuit, TheLoaderTakesADestinationAcrossTheWrapAsAhead) {
  config::Scenario scenario = config::load_scenario(kSource / "scenarios/two_track_day.yaml");
  // The vehicle from D-up to A-down runs 3080 m, more than half the circuit.
  const auto &v = *std::find_if(
      scenario.vehicles.begin(), scenario.vehicles.end(),
      [](const config::ScenarioVehicle &x) { return x.destination_station == "A-down"; });
  EXPECT_DOUBLE_EQ(distance_ahead_m(scenario.line, v.initial_position_m, 5680.0, 0.0), 3080.0);
}

} // namespace
