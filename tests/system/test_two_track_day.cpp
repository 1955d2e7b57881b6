// System tier, the scripted day on the two-track line (scenarios/two_track_day.yaml):
// launch_scripts/two_track_day.sh runs it and replays its forecasts from outside the
// launcher. Asserted on the bus: the operation commands (who joined, who left, who
// parked, at which steps) and the switch movements (W2 and W3 thrown once each, W1 and
// W4 never; no switch moving while a vehicle is on it); from the plants' logs: no
// vehicle passed a switch that was moving or set against it; from the recordings: no
// emergency brake, no two vehicles on one track closer than L_safe, every vehicle's
// final place and track; from the ATS's records: the decisions. Then the day runs
// again and must record the same bytes.
#include "bus_log.hpp"
#include "process.hpp"
#include "system_run.hpp"

#include "ifom/common/line_geometry.hpp"
#include "ifom/common/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ifom::test::Csv;
using ifom::test::DayRun;
using ifom::test::kDayTimeout;
using ifom::test::kSource;
using ifom::test::read_file;
using ifom::test::revision;

// The positions a switch went through, consecutive repeats dropped.
std::vector<ifom::msg::SwitchPosition>
positions(const std::vector<ifom::msg::SwitchState> &states) {
  std::vector<ifom::msg::SwitchPosition> out;
  for (const auto &s : states) {
    if (out.empty() || out.back() != s.position()) {
      out.push_back(s.position());
    }
  }
  return out;
}

// A switch thrown once: normal, moving, reverse.
const std::vector<ifom::msg::SwitchPosition> kThrown{ifom::msg::SWITCH_POSITION_NORMAL,
                                                     ifom::msg::SWITCH_POSITION_MOVING,
                                                     ifom::msg::SWITCH_POSITION_REVERSE};

// The recordings of two runs (vehicles/*.csv, operation/*.csv, report.json) are the same
// bytes.
void expect_same_recordings(const fs::path &a, const fs::path &b) {
  std::vector<fs::path> files = ifom::test::recording_files(a);
  files.push_back("report.json");
  ASSERT_EQ(files.size(), 1u + 7u + 3u) << "report.json, 7 vehicles, capacity/decisions/orders";
  for (const auto &file : files) {
    ASSERT_TRUE(fs::exists(b / file)) << file;
    EXPECT_TRUE(read_file(a / file) == read_file(b / file)) << file << " differs";
  }
}

// The day, then the day again: the second run throws W2 and W3 too and records the same
// bytes. The OC's switches, route answers and authorities and the ATS's requests and
// orders take effect at defined steps of their cycles, whatever the delivery times
// (docs/design.md, "Cycles of the ATS and the OC").
TEST(SystemTwoTrackDay,
     DepotVehiclesJoinUpAFormationTurnsSplitsDownItsRearParksAndASecondRunIsTheSame) {
  DayRun day("two_track_day.sh", "two_track_day");
  const fs::path &run = day.run();
  const fs::path &log = day.log();
  const auto status = day.wait_for(kDayTimeout);
  ASSERT_TRUE(status.has_value()) << "the day did not finish";
  ASSERT_EQ(*status, 0) << read_file(log);
  const auto seen = day.bus().commands();

  // Down, judged at 90 s (step 9000), effective 2 s later: Kp 0.20 against Kc 0.627
  // (three vehicles): withdraw two; the rear members of F2 leave for the depot, the one
  // ahead for the stabling point furthest in.
  const auto *v5_leave = revision(seen, "V5", 2);
  const auto *v4_leave = revision(seen, "V4", 2);
  const auto *v3_alone = revision(seen, "V3", 2); // both leave in one decision
  ASSERT_TRUE(v5_leave && v4_leave && v3_alone);
  EXPECT_EQ(v5_leave->destination_station().to_string(), "D2");
  EXPECT_EQ(v4_leave->destination_station().to_string(), "D1");
  for (const auto *c : {v5_leave, v4_leave, v3_alone}) {
    EXPECT_EQ(c->mode(), ifom::msg::OPERATION_MODE_SVOM);
    EXPECT_EQ(c->issued_step(), 9000u);
    EXPECT_EQ(c->effective_step(), 9200u);
  }
  EXPECT_EQ(v5_leave->vehicle_ahead_id().to_string(), "V4");
  EXPECT_EQ(v4_leave->vehicle_ahead_id().to_string(), "V3");
  for (const char *id : {"V4", "V5"}) {
    const auto *parked = revision(seen, id, 3);
    ASSERT_TRUE(parked) << id;
    EXPECT_EQ(parked->mode(), ifom::msg::OPERATION_MODE_INACTIVE) << id;
  }
  // Up, judged at 60 s: Kp 0.85 against Kc 0.418 (two): add two; P1 and P2 come out of
  // the depot and join F1 behind V2.
  const auto *p1_join = revision(seen, "P1", 2);
  const auto *p2_join = revision(seen, "P2", 2);
  const auto *v1_four = revision(seen, "V1", 2);
  ASSERT_TRUE(p1_join && p2_join && v1_four);
  EXPECT_EQ(p1_join->mode(), ifom::msg::OPERATION_MODE_IFOM);
  EXPECT_EQ(p1_join->formation_id().to_string(), "F1");
  EXPECT_EQ(p1_join->vehicle_ahead_id().to_string(), "V2");
  EXPECT_EQ(p2_join->vehicle_ahead_id().to_string(), "P1");
  EXPECT_EQ(p2_join->formation_size(), 4);
  EXPECT_EQ(p1_join->effective_step(), 6200u);
  EXPECT_EQ(v1_four->formation_rear_id().to_string(), "P2");

  // The switches: W2 and W3 thrown once (normal, moving, reverse), W1 and W4 never; no
  // switch moving while occupied.
  const auto switches = day.bus().switch_states();
  using ifom::msg::SWITCH_POSITION_MOVING;
  using ifom::msg::SWITCH_POSITION_NORMAL;
  const std::vector<ifom::msg::SwitchPosition> still{SWITCH_POSITION_NORMAL};
  for (const char *id : {"W1", "W2", "W3", "W4"}) {
    ASSERT_TRUE(switches.count(id)) << id;
    const bool moves = std::string(id) == "W2" || std::string(id) == "W3";
    EXPECT_EQ(positions(switches.at(id)), moves ? kThrown : still) << id;
    for (const auto &s : switches.at(id)) {
      EXPECT_FALSE(s.position() == SWITCH_POSITION_MOVING && s.occupied())
          << id << " moved under a vehicle at step " << s.step();
    }
  }

  const auto scenario = ifom::config::load_scenario(kSource / "scenarios" / "two_track_day.yaml");
  const std::vector<std::string> ids{"V1", "V2", "V3", "V4", "V5", "P1", "P2"};
  for (const auto &id : ids) {
    const std::string plant_log = read_file(run / "logs" / ("plant." + id + ".log"));
    EXPECT_EQ(plant_log.find("passed switch"), std::string::npos) << id;
    EXPECT_EQ(plant_log.find("passed a switch"), std::string::npos) << id;
  }

  // The ATS's records: the decisions, carried out.
  const std::string decisions = read_file(run / "operation" / "decisions.csv");
  EXPECT_NE(decisions.find("\n90,down,withdraw,-2,0.200000,0.627273,-2,"), std::string::npos)
      << decisions;
  EXPECT_NE(decisions.find("\n60,up,add,2,0.850000,0.418182,2,"), std::string::npos) << decisions;

  // The recordings: no emergency brake; on each track no two vehicles closer than L_safe.
  std::map<std::string, Csv> csv;
  for (const auto &id : ids) {
    csv.emplace(id, Csv(run / "vehicles" / (id + ".csv")));
    ASSERT_EQ(csv.at(id).rows(), scenario.final_step()) << id;
  }
  double min_gap_m = 1e9;
  for (std::size_t i = 0; i < scenario.final_step(); ++i) {
    for (const auto &id : ids) {
      EXPECT_EQ(csv.at(id).at(i, "cmd_emergency"), 0.0) << id << " emergency brake, row " << i;
    }
    for (const auto &[track, order] : ifom::test::fronts_by_track(csv, i)) {
      for (std::size_t k = 1; k < order.size(); ++k) {
        const double length_m = scenario.vehicle(order[k].second).params.length_m;
        min_gap_m = std::min(min_gap_m, order[k].first - length_m - order[k - 1].first);
      }
    }
    if (::testing::Test::HasFailure()) {
      break;
    }
  }
  EXPECT_GT(min_gap_m, scenario.controller.safety_margin_m);

  // Final places: F1 (V1, V2, P1, P2) at C (up), V3 at A (down), V4 and V5 at their
  // stabling points on DEPOT-D; all standing.
  const ifom::LineGeometry line(scenario.line);
  const auto last = [&](const std::string &id, const char *column) {
    return csv.at(id).at(scenario.final_step() - 1, column);
  };
  const auto track_index = [&](const std::string &track) {
    const auto &tracks = scenario.line.tracks;
    return static_cast<double>(
        std::find_if(tracks.begin(), tracks.end(),
                     [&](const ifom::config::Track &t) { return t.id == track; }) -
        tracks.begin());
  };
  const auto point = [&](const std::string &id) {
    const ifom::config::StablingPoint *p = scenario.line.stabling_point(id);
    return p != nullptr ? p->stopping_point_m : -1.0;
  };
  const double d_m = line.station("C-up")->stopping_point_m;
  const double length_m = scenario.vehicle("V1").params.length_m;
  const double spacing_m = length_m + scenario.controller.standstill_distance_m;
  EXPECT_NEAR(last("V1", "position_m"), d_m, 0.5);
  EXPECT_NEAR(last("V2", "position_m"), d_m - spacing_m, 1.0);
  EXPECT_NEAR(last("P1", "position_m"), d_m - 2 * spacing_m, 1.5);
  EXPECT_NEAR(last("P2", "position_m"), d_m - 3 * spacing_m, 2.0);
  EXPECT_NEAR(last("V3", "position_m"), line.station("A-down")->stopping_point_m, 0.5);
  EXPECT_NEAR(last("V4", "position_m"), point("D1"), 0.5);
  EXPECT_NEAR(last("V5", "position_m"), point("D2"), 0.5);
  for (const char *id : {"V4", "V5"}) {
    EXPECT_EQ(last(id, "track_index"), track_index("DEPOT-D")) << id;
  }
  for (const char *id : {"V1", "V2", "V3", "P1", "P2"}) {
    EXPECT_EQ(last(id, "track_index"), track_index(scenario.line.main_track_id)) << id;
  }
  for (const auto &id : ids) {
    EXPECT_EQ(last(id, "speed_mps"), 0.0) << id;
  }
  std::cout << "smallest gap between two vehicles on one track " << min_gap_m << " m\n";

  DayRun again("two_track_day.sh", "two_track_day_again");
  const auto again_status = again.wait_for(kDayTimeout);
  ASSERT_TRUE(again_status.has_value()) << "the second day did not finish";
  ASSERT_EQ(*again_status, 0) << read_file(again.log());
  const auto again_switches = again.bus().switch_states();
  for (const char *id : {"W2", "W3"}) {
    ASSERT_TRUE(again_switches.count(id)) << id;
    EXPECT_EQ(positions(again_switches.at(id)), kThrown) << id << " in the second run";
  }
  expect_same_recordings(run, again.run());
}

} // namespace
