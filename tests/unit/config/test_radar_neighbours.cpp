// Unit tier: the vehicles a radar may see in the next cycle (radar_neighbours.hpp), on
// the two-track line of the two-track day (loops, a depot track beside each track).
#include "ifom/common/radar_neighbours.hpp"
#include "ifom/common/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace {

using ifom::NeighbourVehicle;
using ifom::RadarNeighbours;
using Ids = std::vector<std::string>;

const std::string kScenario = std::string(IFOM_SOURCE_DIR) + "/scenarios/two_track_day.yaml";
// The OC's horizon: a set of cycle C holds up to step C + 2 N_oc (N_oc = 20 steps).
constexpr std::uint32_t kHorizonSteps = 40;
// straddle_short.yaml: radar_range_m 200, length_m 13.5.
constexpr double kRange_m = 200.0;
constexpr double kLength_m = 13.5;
// Two-track line: UP [0, 2800], LOOP-D [2800, 3040], DOWN [3040, 5840] (x = 5840 - p);
// DEPOT-U beside UP [1130, 1470]: in at W1 (the front leaves MAIN at 1130), out at W2
// (the front joins MAIN at 1470).
constexpr double kDownEnd_m = 5840.0;

class RadarNeighboursTest : public ::testing::Test {
protected:
  RadarNeighboursTest()
      : scenario(ifom::config::load_scenario(kScenario)), neighbours(scenario, kHorizonSteps) {
    // Scenario order V1, V2, V3, V4, V5, P1, P2; by default at rest, far apart and away
    // from where the tests place them (500-3050 m): none sees another.
    for (const auto &vehicle : scenario.vehicles) {
      fleet.push_back({vehicle.id, "MAIN", 0.0, kLength_m, 0.0});
    }
    place("V1", "MAIN", 3400.0, 0.0);
    place("V2", "MAIN", 3900.0, 0.0);
    place("V3", "MAIN", 4400.0, 0.0);
    place("V4", "MAIN", 4900.0, 0.0);
    place("V5", "MAIN", 5400.0, 0.0);
    place("P1", "MAIN", 100.0, 0.0);
    place("P2", "MAIN", 2500.0, 0.0);
  }
  void place(const std::string &id, const std::string &track, double front_m, double speed_mps) {
    auto &v = vehicle(id);
    v.track_id = track;
    v.front_m = front_m;
    v.speed_mps = speed_mps;
  }
  NeighbourVehicle &vehicle(const std::string &id) {
    return *std::find_if(fleet.begin(), fleet.end(),
                         [&](const NeighbourVehicle &v) { return v.id == id; });
  }
  const Ids &set_of(const std::vector<Ids> &sets, const std::string &id) const {
    const auto at = std::find_if(scenario.vehicles.begin(), scenario.vehicles.end(),
                                 [&](const auto &v) { return v.id == id; });
    return sets[static_cast<std::size_t>(at - scenario.vehicles.begin())];
  }
  Ids update_and_get(const std::string &id) { return set_of(neighbours.update(fleet), id); }

  ifom::config::Scenario scenario;
  RadarNeighbours neighbours;
  std::vector<NeighbourVehicle> fleet;
};

TEST_F(RadarNeighboursTest, FarApartNoRadarReadsAnyone) {
  const auto &sets = neighbours.update(fleet);
  for (const auto &set : sets) {
    EXPECT_TRUE(set.empty());
  }
}

TEST_F(RadarNeighboursTest, OnOneTrackTheVehicleAheadWithinRangeOnlyNotTheOneBehind) {
  place("V1", "MAIN", 500.0, 20.0);
  place("V2", "MAIN", 600.0, 15.0);  // rear 86.5 m ahead of V1's front
  place("V3", "MAIN", 1000.0, 20.0); // rear 486.5 m ahead: beyond range and reach
  const auto &sets = neighbours.update(fleet);
  EXPECT_EQ(set_of(sets, "V1"), Ids{"V2"});
  EXPECT_TRUE(set_of(sets, "V2").empty()) << "V1 is 100 m behind V2";
}

TEST_F(RadarNeighboursTest, TheMarginCoversWhatTheFrontRunsInTheHorizon) {
  // V1 at 25 m/s runs at most 25 x 0.4 + a_max 0.4^2 / 2 (< 0.2 m) in the horizon; with
  // the 1 m rounding allowance a rear up to 211.2 m ahead can come within range.
  place("V1", "MAIN", 500.0, 25.0);
  place("V2", "MAIN", 500.0 + kRange_m + kLength_m + 10.5, 0.0); // rear 210.5 m ahead
  EXPECT_EQ(update_and_get("V1"), Ids{"V2"});
  place("V2", "MAIN", 500.0 + kRange_m + kLength_m + 12.5, 0.0); // 212.5 m: out of reach
  RadarNeighbours fresh(scenario, kHorizonSteps);
  EXPECT_TRUE(set_of(fresh.update(fleet), "V1").empty());
}

TEST_F(RadarNeighboursTest, ACloserVehicleDoesNotHideTheOnesBeyondIt) {
  // The radar measures the nearest, but which one is nearest can change within the
  // horizon only by vehicles the set holds: it holds every one within reach.
  place("V1", "MAIN", 500.0, 20.0);
  place("V2", "MAIN", 560.0, 20.0);
  place("V3", "MAIN", 640.0, 0.0);
  EXPECT_EQ(update_and_get("V1"), (Ids{"V2", "V3"}));
}

TEST_F(RadarNeighboursTest, AcrossTheTurningLoopTheTrackIsOneChainage) {
  place("V3", "MAIN", 2790.0, 10.0); // end of UP
  place("V4", "MAIN", 2900.0, 5.0);  // in LOOP-D
  place("V5", "MAIN", 3050.0, 5.0);  // on DOWN, rear 246.5 m ahead of V3
  EXPECT_EQ(update_and_get("V3"), Ids{"V4"});
  place("V3", "MAIN", 2950.0, 10.0);
  RadarNeighbours fresh(scenario, kHorizonSteps);
  EXPECT_EQ(set_of(fresh.update(fleet), "V3"), Ids{"V5"}) << "V4 is behind it now";
}

TEST_F(RadarNeighboursTest, TheOtherTrackOfTheLineIsNeverSeen) {
  // x = 2000 m on UP and x = 1950 m on DOWN: kilometres apart on the chainage.
  place("V1", "MAIN", 2000.0, 20.0);
  place("V2", "MAIN", kDownEnd_m - 1950.0, 20.0);
  const auto &sets = neighbours.update(fleet);
  EXPECT_TRUE(set_of(sets, "V1").empty());
  EXPECT_TRUE(set_of(sets, "V2").empty());
}

TEST_F(RadarNeighboursTest, AcrossASwitchAVehicleThatMayTakeItSeesTheDepotTrack) {
  place("P1", "DEPOT-U", 1300.0, 0.0); // parked in the depot
  place("V1", "MAIN", 1126.0, 10.0);   // 4 m before the junction into DEPOT-U
  place("V2", "MAIN", 1110.0, 10.0);   // 20 m before it: cannot reach it in 0.4 s
  const auto &sets = neighbours.update(fleet);
  EXPECT_EQ(set_of(sets, "V1"), Ids{"P1"});
  EXPECT_EQ(set_of(sets, "V2"), Ids{"V1"}) << "not P1 beside its track, 176.5 m ahead";
  EXPECT_TRUE(set_of(sets, "P1").empty());
}

TEST_F(RadarNeighboursTest, AVehicleEnteringFromTheDepotIsSeenOnTheMainTrack) {
  place("V1", "MAIN", 1400.0, 15.0);
  place("P1", "DEPOT-U", 1466.0, 12.0); // leaving: its front joins MAIN at 1470 m
  place("P2", "DEPOT-U", 1420.0, 0.0);  // parked behind P1
  const auto &sets = neighbours.update(fleet);
  EXPECT_EQ(set_of(sets, "V1"), Ids{"P1"});
  EXPECT_EQ(set_of(sets, "P2"), Ids{"P1"});
  EXPECT_TRUE(set_of(sets, "P1").empty());
}

TEST_F(RadarNeighboursTest, AParkedVehicleIsSeenWhereARadarCanReachIt) {
  place("P1", "DEPOT-U", 1460.0, 0.0); // at rest in front of W2: never onto MAIN in 0.4 s
  place("V1", "MAIN", 1400.0, 15.0);
  place("P2", "MAIN", 1500.0, 0.0); // parked on the main track ahead of V1
  const auto &sets = neighbours.update(fleet);
  EXPECT_EQ(set_of(sets, "V1"), Ids{"P2"});
  EXPECT_TRUE(set_of(sets, "P1").empty()) << "V1 and P2 are on MAIN, P1 cannot reach it";
}

TEST_F(RadarNeighboursTest, AFormationSplittingKeepsEachMembersVehicleAheadUntilItIsGone) {
  // F2 = V3, V4, V5 at d_stop-like gaps of 10 m, all at 20 m/s.
  place("V3", "MAIN", 600.0, 20.0);
  place("V4", "MAIN", 600.0 - kLength_m - 10.0, 20.0);
  place("V5", "MAIN", 600.0 - 2 * (kLength_m + 10.0), 20.0);
  auto sets = neighbours.update(fleet);
  EXPECT_TRUE(set_of(sets, "V3").empty());
  EXPECT_EQ(set_of(sets, "V4"), Ids{"V3"});
  EXPECT_EQ(set_of(sets, "V5"), (Ids{"V3", "V4"}));
  // Split: V3 runs away; V4 and V5 keep their order.
  place("V3", "MAIN", 1000.0, 25.0); // rear 409.5 m ahead of V4's front
  place("V4", "MAIN", 580.0, 20.0);
  place("V5", "MAIN", 560.0, 20.0);
  sets = neighbours.update(fleet);
  EXPECT_TRUE(set_of(sets, "V4").empty());
  EXPECT_EQ(set_of(sets, "V5"), Ids{"V4"});
}

TEST_F(RadarNeighboursTest, AVehicleNearTheEdgeStaysUntilItIsTheHysteresisBeyond) {
  place("V1", "MAIN", 500.0, 0.0);
  place("V2", "MAIN", 500.0 + kLength_m + kRange_m, 0.0); // rear at the edge of the range
  EXPECT_EQ(update_and_get("V1"), Ids{"V2"});
  place("V2", "MAIN", 500.0 + kLength_m + kRange_m + 0.5 * ifom::kNeighbourHysteresis_m, 0.0);
  EXPECT_EQ(update_and_get("V1"), Ids{"V2"}) << "within the hysteresis: kept";
  place("V2", "MAIN", 500.0 + kLength_m + kRange_m + 1.5 * ifom::kNeighbourHysteresis_m, 0.0);
  EXPECT_TRUE(update_and_get("V1").empty());
  place("V2", "MAIN", 500.0 + kLength_m + kRange_m + 0.5 * ifom::kNeighbourHysteresis_m, 0.0);
  EXPECT_TRUE(update_and_get("V1").empty()) << "a vehicle not in the set enters at the edge";
}

TEST_F(RadarNeighboursTest, RefusesVehiclesOutOfTheScenarioOrder) {
  std::swap(fleet[0], fleet[1]);
  EXPECT_THROW(neighbours.update(fleet), std::invalid_argument);
  fleet.pop_back();
  EXPECT_THROW(neighbours.update(fleet), std::invalid_argument);
}

TEST(RadarNeighbours, MaxAccelerationBoundsTractionGradeAndTailWind) {
  auto scenario = ifom::config::load_scenario(kScenario);
  const auto &params = scenario.vehicles.front().params;
  const double level = params.max_traction_force_N / params.empty_mass_kg;
  // Steepest grade of the two-track line: 30 per mille.
  EXPECT_NEAR(ifom::max_acceleration_mps2(params, scenario.line, scenario.environment),
              level + scenario.environment.gravity_mps2 * 0.030, 1e-12);
  scenario.environment.wind_speed_mps = -10.0;
  EXPECT_GT(ifom::max_acceleration_mps2(params, scenario.line, scenario.environment),
            level + scenario.environment.gravity_mps2 * 0.030);
}

// Every vehicle a radar measures at any step of the horizon is in its set, whatever the
// vehicles do within their acceleration bound (random drives, braking to standstill).
TEST_F(RadarNeighboursTest, EveryVehicleMeasuredWithinTheHorizonIsInTheSet) {
  std::mt19937_64 engine(20261217);
  std::uniform_real_distribution<double> position(0.0, 2800.0);
  std::uniform_real_distribution<double> speed(0.0, 22.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double a_max = ifom::max_acceleration_mps2(scenario.vehicles.front().params, scenario.line,
                                                   scenario.environment);
  const double dt_s = scenario.period_s;
  int measured = 0;
  for (int trial = 0; trial < 300; ++trial) {
    for (auto &v : fleet) {
      place(v.id, "MAIN", position(engine) * 0.3, speed(engine)); // crowded: 840 m
    }
    RadarNeighbours fresh(scenario, kHorizonSteps);
    const auto sets = fresh.update(fleet);
    auto now = fleet;
    std::vector<double> accel(now.size());
    for (auto &a : accel) {
      a = unit(engine) < 0.5 ? a_max : -1.3 * unit(engine);
    }
    for (std::uint32_t k = 1; k <= kHorizonSteps; ++k) {
      for (std::size_t i = 0; i < now.size(); ++i) {
        const double v0 = now[i].speed_mps;
        const double v1 = std::max(0.0, v0 + accel[i] * dt_s);
        now[i].front_m += 0.5 * (v0 + v1) * dt_s;
        now[i].speed_mps = v1;
      }
      for (std::size_t i = 0; i < now.size(); ++i) {
        for (std::size_t j = 0; j < now.size(); ++j) {
          const double gap_m = now[j].front_m - now[j].length_m - now[i].front_m;
          if (i != j && now[j].front_m > now[i].front_m && gap_m <= kRange_m) {
            ++measured;
            EXPECT_NE(std::find(sets[i].begin(), sets[i].end(), now[j].id), sets[i].end())
                << now[i].id << " measures " << now[j].id << " at step " << k << " of trial "
                << trial;
          }
        }
      }
    }
  }
  EXPECT_GT(measured, 1000) << "the trials should put vehicles within range";
}

} // namespace
