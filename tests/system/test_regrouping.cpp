// System tier, the ATS regroups the fleet from operators' forecasts: the example
// operator script launch_scripts/regrouping_day.sh runs scenarios/regrouping_day.yaml
// and replays its forecasts from outside the launcher. Asserted on the bus: the
// operation commands (who joined, who left, who parked, in which order, at which
// steps); from the recordings: no collision, no emergency brake, every vehicle's final
// place; from the ATS's records: the decisions and the capacity that followed them.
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

TEST(SystemRegrouping, ForecastsRiseTwoParkedVehiclesJoinForecastsFallTheyLeaveAndPark) {
  // Paced at 5 x real time: the forecasts come live from an operator tool that joins the
  // domain as the run starts; unpaced (20 x real time and more) its discovery of the ATS
  // under ctest -j2 took longer than 30 simulated seconds, and late forecasts move the
  // decisions. Paced, the 30 s lead of regrouping_day.sh is 6 s of wall time.
  DayRun day("regrouping_day.sh", "regrouping_day", {"--rate", "5"});
  const fs::path &run = day.run();
  const fs::path &log = day.log();
  const auto status = day.wait_for(kDayTimeout);
  ASSERT_TRUE(status.has_value()) << "the day did not finish";
  ASSERT_EQ(*status, 0) << read_file(log);
  const auto seen = day.bus().commands();

  // On the bus. Judged every 10 s, effective 2 s (200 steps) later.
  // 20 s: Kp 0.85 against Kc 0.42 (two vehicles): add two; P1 and P2 join F1 behind V2.
  const auto *p1_join = revision(seen, "P1", 2);
  const auto *p2_join = revision(seen, "P2", 2);
  ASSERT_TRUE(p1_join && p2_join);
  EXPECT_EQ(p1_join->mode(), ifom::msg::OPERATION_MODE_IFOM);
  EXPECT_EQ(p1_join->formation_id().to_string(), "F1");
  EXPECT_EQ(p1_join->vehicle_ahead_id().to_string(), "V2");
  EXPECT_EQ(p1_join->position_in_formation(), 2);
  EXPECT_EQ(p1_join->issued_step(), 2000u);
  EXPECT_EQ(p1_join->effective_step(), 2200u);
  EXPECT_EQ(p2_join->vehicle_ahead_id().to_string(), "P1");
  EXPECT_EQ(p2_join->formation_size(), 4);
  const auto *v1_four = revision(seen, "V1", 2);
  ASSERT_TRUE(v1_four);
  EXPECT_EQ(v1_four->formation_rear_id().to_string(), "P2");
  EXPECT_EQ(v1_four->formation_size(), 4);
  // 90 s: Kp 0.40 against Kc 0.84: withdraw two, the rear members leave for B.
  const auto *p1_leave = revision(seen, "P1", 3);
  const auto *p2_leave = revision(seen, "P2", 3);
  ASSERT_TRUE(p1_leave && p2_leave);
  for (const auto *c : {p1_leave, p2_leave}) {
    EXPECT_EQ(c->mode(), ifom::msg::OPERATION_MODE_SVOM);
    EXPECT_EQ(c->destination_station().to_string(), "B");
    EXPECT_EQ(c->effective_step(), 9200u);
  }
  const auto *v1_two = revision(seen, "V1", 3);
  ASSERT_TRUE(v1_two);
  EXPECT_EQ(v1_two->formation_rear_id().to_string(), "V2");
  EXPECT_EQ(v1_two->formation_size(), 2);
  // Standing at B they are parked.
  for (const char *id : {"P1", "P2"}) {
    const auto *parked = revision(seen, id, 4);
    ASSERT_TRUE(parked) << id;
    EXPECT_EQ(parked->mode(), ifom::msg::OPERATION_MODE_INACTIVE) << id;
  }

  // The ATS's records: the decisions, carried out, and the capacity after them.
  const std::string decisions = read_file(run / "operation" / "decisions.csv");
  EXPECT_NE(decisions.find("\n20,up,add,2,0.850000,0.418182,2,"), std::string::npos) << decisions;
  EXPECT_NE(decisions.find("\n90,up,withdraw,-2,0.400000,0.836364,-2,"), std::string::npos)
      << decisions;
  const std::string capacity = read_file(run / "operation" / "capacity.csv");
  EXPECT_NE(capacity.find("\n30,up,0.850000,0.836364,0.15,4,1,"), std::string::npos) << capacity;
  EXPECT_NE(capacity.find("\n100,up,0.400000,0.418182,0.15,2,1,"), std::string::npos) << capacity;

  // The recordings: no emergency brake, no two vehicles closer than L_safe, final places.
  const auto scenario = ifom::config::load_scenario(kSource / "scenarios" / "regrouping_day.yaml");
  const std::vector<std::string> ids{"V1", "V2", "P1", "P2"};
  std::map<std::string, Csv> csv;
  for (const auto &id : ids) {
    csv.emplace(id, Csv(run / "vehicles" / (id + ".csv")));
    ASSERT_EQ(csv.at(id).rows(), scenario.final_step()) << id;
  }
  double min_gap_m = 1e9;
  for (std::size_t i = 0; i < scenario.final_step(); ++i) {
    std::vector<std::pair<double, std::string>> order;
    for (const auto &id : ids) {
      EXPECT_EQ(csv.at(id).at(i, "cmd_emergency"), 0.0) << id << " emergency brake, row " << i;
      order.emplace_back(csv.at(id).at(i, "position_m"), id);
    }
    std::sort(order.begin(), order.end());
    for (std::size_t k = 1; k < order.size(); ++k) {
      const double length_m = scenario.vehicle(order[k].second).params.length_m;
      min_gap_m = std::min(min_gap_m, order[k].first - length_m - order[k - 1].first);
    }
    if (::testing::Test::HasFailure()) {
      break;
    }
  }
  EXPECT_GT(min_gap_m, scenario.controller.safety_margin_m);
  const ifom::LineGeometry line(scenario.line);
  const auto last = [&](const std::string &id, const char *column) {
    return csv.at(id).at(scenario.final_step() - 1, column);
  };
  const double c_m = line.station("C")->stopping_point_m;
  EXPECT_NEAR(last("V1", "position_m"), c_m, 0.5);
  EXPECT_NEAR(last("V2", "position_m"), c_m - scenario.stop_offset_m("V2"), 0.5);
  EXPECT_NEAR(last("P1", "position_m"), line.station("B")->stopping_point_m, 0.5);
  EXPECT_LT(last("P2", "position_m"), last("P1", "position_m") - 13.5);
  for (const auto &id : ids) {
    EXPECT_EQ(last(id, "speed_mps"), 0.0) << id;
  }
  std::cout << "smallest gap between any two vehicles " << min_gap_m << " m\n";
}

} // namespace
