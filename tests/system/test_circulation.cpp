// System tier, circulation on the two-track line (scenarios/circulation.yaml): three
// single vehicles and a formation of two in service, dispatched by the ATS station by
// station across the wrap from LOOP-A onto UP. Asserted from the recordings: every
// unit's lap count >= 1 at the end, no emergency brake, no two units on one track
// closer than L_safe at any recorded step (across the wrap too), the follower within
// its formation's spacing behind its leader at every step; from the ATS's log: every
// unit's arrivals station after station along the path; from the report: its Service
// section with a headway row per station platform, and the time-distance diagram.
#include "process.hpp"
#include "system_run.hpp"

#include "ifom/common/json.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/common/line_pieces.hpp"
#include "ifom/common/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using ifom::test::Csv;
using ifom::test::kRunTimeout;
using ifom::test::kSource;
using ifom::test::read_file;

TEST(SystemCirculation, UnitsCirculateAcrossTheWrapStationByStationWithoutEmergencyBrake) {
  const fs::path scenario_file = kSource / "scenarios" / "circulation.yaml";
  const fs::path run = ifom::test::fresh_dir("circulation");
  const fs::path log = run.string() + ".log";
  ASSERT_EQ(ifom::test::run_command(ifom::test::launch(scenario_file, run), log, kRunTimeout), 0)
      << read_file(log);
  const auto scenario = ifom::config::load_scenario(scenario_file);
  const ifom::config::Line &line = scenario.line;
  const ifom::LineGeometry geometry(line);
  const std::vector<std::string> ids{"V1", "V2", "V3", "V4", "V5"};
  std::map<std::string, Csv> csv;
  for (const auto &id : ids) {
    csv.emplace(id, Csv(run / "vehicles" / (id + ".csv")));
    ASSERT_EQ(csv.at(id).rows(), scenario.final_step()) << id;
  }
  const std::size_t last = scenario.final_step() - 1;
  for (const auto &id : ids) {
    EXPECT_GE(csv.at(id).at(last, "lap"), 1.0) << id << " did not pass the wrap";
  }

  // Arrivals (the train describer's, not the dispatch notes): each unit's stations one
  // after the other along the path.
  const std::string ats_log = read_file(run / "logs" / "ats.log");
  const std::regex arrival("(V[0-9]) arrived at ([A-D]-(up|down)) \\(front");
  std::map<std::string, std::vector<std::string>> arrivals;
  for (auto it = std::sregex_iterator(ats_log.begin(), ats_log.end(), arrival);
       it != std::sregex_iterator(); ++it) {
    arrivals[(*it)[1].str()].push_back((*it)[2].str());
  }
  for (const char *id : {"V1", "V2", "V3", "V4"}) {
    const auto &seen = arrivals[id];
    ASSERT_GE(seen.size(), 2u) << id;
    EXPECT_EQ(seen.front(), scenario.vehicle(id).destination_station) << id;
    for (std::size_t k = 1; k < seen.size(); ++k) {
      const auto *stop = geometry.station(seen[k - 1]);
      ASSERT_NE(stop, nullptr);
      EXPECT_EQ(seen[k], geometry.next_station(stop->stopping_point_m, 0.0)->id)
          << id << " arrival " << k;
    }
  }

  // Every step: no emergency brake; on each track no two units closer than L_safe,
  // the pair across the wrap included; the follower V5 within 60 m behind V4's rear.
  const double length_m = line.length_m;
  double min_gap_m = 1e9;
  double max_formation_gap_m = 0.0;
  for (std::size_t i = 0; i < scenario.final_step(); ++i) {
    for (const auto &id : ids) {
      EXPECT_EQ(csv.at(id).at(i, "cmd_emergency"), 0.0) << id << " emergency brake, row " << i;
    }
    for (const auto &[track, order] : ifom::test::fronts_by_track(csv, i)) {
      for (std::size_t k = 0; k < order.size() && order.size() > 1; ++k) {
        const auto &behind = order[k == 0 ? order.size() - 1 : k - 1];
        const auto &ahead = order[k];
        const double gap_m = ifom::distance_ahead_m(line, behind.first, ahead.first, 0.0) -
                             scenario.vehicle(ahead.second).params.length_m;
        min_gap_m = std::min(min_gap_m, gap_m);
      }
    }
    const double formation_gap_m = ifom::distance_ahead_m(line, csv.at("V5").at(i, "position_m"),
                                                          csv.at("V4").at(i, "position_m")) -
                                   scenario.vehicle("V4").params.length_m;
    max_formation_gap_m = std::max(max_formation_gap_m, formation_gap_m);
    EXPECT_GT(formation_gap_m, 0.0) << "row " << i;
    if (::testing::Test::HasFailure()) {
      break;
    }
  }
  EXPECT_GT(min_gap_m, scenario.controller.safety_margin_m);
  EXPECT_LT(max_formation_gap_m, 60.0);

  // The report's Service section (tools/report, service.hpp): a headway row per station
  // platform of the line, in its order, units leaving them, and the time-distance diagram.
  const std::string report_md = read_file(run / "report.md");
  EXPECT_NE(report_md.find("\n## Service\n"), std::string::npos);
  const auto report = ifom::json::Json::parse(read_file(run / "report.json"));
  ASSERT_TRUE(report.contains("service"));
  const auto &headways = report["service"]["headways"];
  ASSERT_EQ(headways.size(), line.stations.size());
  std::size_t departures = 0;
  for (std::size_t s = 0; s < line.stations.size(); ++s) {
    EXPECT_EQ(headways[s]["station"], line.stations[s].id);
    departures += headways[s]["departures"].get<std::size_t>();
  }
  EXPECT_GE(departures, 8u); // each of the four units leaves two stations at least
  EXPECT_TRUE(fs::exists(run / "plots" / "time_distance.gp"));
  if (report_md.find("gnuplot is not installed") == std::string::npos) {
    EXPECT_TRUE(fs::exists(run / "plots" / "time_distance.png"));
  }
  std::cout << "smallest gap between two units on one track " << min_gap_m
            << " m, largest gap in F1 " << max_formation_gap_m << " m (circuit " << length_m
            << " m)\n";
}

} // namespace
