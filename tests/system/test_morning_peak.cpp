// System tier, a slice of the operating day (scenarios/morning_peak_slice.yaml): two
// units in service and three vehicles in the depots on the two-track line with the
// service plan and a demand rising up and falling down after a minute, run through the
// launcher. Asserted from the run folder: the decisions at their steps (at 60 s add one
// up, carried out by V6 from the depot; withdraw one down, carried out by V4; then
// held), V6's stops in service, V4's last stop (every passenger off, none on) and its
// parking on DEPOT-D, no emergency brake, no two vehicles on one track closer than
// L_safe; passengers are conserved
// (operation/platforms.csv: arrived = boarded + waiting_end on every platform;
// operation/stops.csv: per vehicle the boarded less the alighted over its stops = its
// last on_board), passengers boarded at several stops, every vehicle's mass in
// vehicles/<id>.csv (mass_kg) changes only to empty mass + the load_kg of its stops, in
// their order, each within the ATS's cycle and the command lead after the stop; every
// arrival the train describer saw within the stopping accuracy of the report; every
// vehicle's lap count from its recording (none passes the wrap in 300 s: 0 each, the
// counter checked against the position at every row). Two runs byte-identical: a
// second run of a copy ending at 90 s (a whole second run would double the test's wall
// time), its vehicle and operation recordings the first 90 s of the first run's.
#include "process.hpp"
#include "system_run.hpp"

#include "ifom/common/csv.hpp"
#include "ifom/common/operation_records.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/report/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using ifom::test::Csv;
using ifom::test::kRunTimeout;
using ifom::test::kSource;
using ifom::test::read_file;

// The field of `row` in the column `name` of `columns`.
const std::string &field(const ifom::csv::Row &row, const std::vector<std::string_view> &columns,
                         std::string_view name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return row.fields.at(static_cast<std::size_t>(it - columns.begin()));
}

TEST(SystemMorningPeakSlice, DecisionsAreCarriedOutPassengersConservedMassesChangeAtTheStops) {
  const fs::path scenario_file = kSource / "scenarios" / "morning_peak_slice.yaml";
  const fs::path run = ifom::test::fresh_dir("morning_peak_slice");
  const fs::path log = run.string() + ".log";
  ASSERT_EQ(ifom::test::run_command(ifom::test::launch(scenario_file, run), log, kRunTimeout), 0)
      << read_file(log);
  const auto scenario = ifom::config::load_scenario(scenario_file);
  const auto &supervision = *scenario.supervision;
  const std::set<std::string> in_service{"V1", "V4", "V6"}; // V6 from the depot at 60 s

  // The decisions: at 60 s (the forecast's rise) one vehicle added up and one withdrawn
  // down, both carried out; then held for the measuring window, no other adjustment.
  const auto &dc = ifom::records::kDecisionColumns;
  int adjustments = 0;
  for (const auto &row : ifom::csv::read(run / "operation" / "decisions.csv", dc)) {
    const std::string &decision = field(row, dc, "decision");
    if (decision != "add" && decision != "withdraw") {
      continue;
    }
    ++adjustments;
    EXPECT_EQ(field(row, dc, "time_s"), "60") << field(row, dc, "reason");
    const bool up = decision == "add";
    EXPECT_EQ(field(row, dc, "direction"), up ? "up" : "down");
    EXPECT_EQ(field(row, dc, "carried_out"), up ? "1" : "-1");
    EXPECT_NE(field(row, dc, "reason")
                  .find(up ? "V6 enters service from the depot to C-up"
                           : "V4 leaves service at its next withdrawal platform"),
              std::string::npos)
        << field(row, dc, "reason");
  }
  EXPECT_EQ(adjustments, 2);

  // Platforms: conservation, and passengers boarded at several of them.
  const auto &pc = ifom::records::kPlatformColumns;
  const auto platforms = ifom::csv::read(run / "operation" / "platforms.csv", pc);
  ASSERT_EQ(platforms.size(), scenario.line.stations.size());
  int boarding_platforms = 0;
  for (const auto &row : platforms) {
    const long long arrived = std::stoll(field(row, pc, "arrived"));
    const long long boarded = std::stoll(field(row, pc, "boarded"));
    EXPECT_EQ(arrived, boarded + std::stoll(field(row, pc, "waiting_end")))
        << field(row, pc, "station_id");
    boarding_platforms += boarded > 0 ? 1 : 0;
  }
  EXPECT_GE(boarding_platforms, 3);

  // Stops: per vehicle, boarded - alighted = on board after its last stop; its loads in order.
  const auto &sc = ifom::records::kStopColumns;
  const auto stops = ifom::csv::read(run / "operation" / "stops.csv", sc);
  struct Stop {
    double time_s;
    double load_kg;
  };
  std::map<std::string, std::vector<Stop>> by_vehicle;
  std::map<std::string, long long> net;
  std::map<std::string, long long> last_on_board;
  long long alighted_total = 0;
  for (const auto &row : stops) {
    const std::string &id = field(row, sc, "vehicle_id");
    net[id] += std::stoll(field(row, sc, "boarded")) - std::stoll(field(row, sc, "alighted"));
    alighted_total += std::stoll(field(row, sc, "alighted"));
    last_on_board[id] = std::stoll(field(row, sc, "on_board"));
    by_vehicle[id].push_back(
        {std::stod(field(row, sc, "time_s")), std::stod(field(row, sc, "load_kg"))});
  }
  EXPECT_GT(alighted_total, 0);
  for (const auto &v : scenario.vehicles) {
    if (in_service.count(v.id) == 0) {
      EXPECT_TRUE(by_vehicle[v.id].empty()) << v.id << " stayed in the depot";
      continue;
    }
    ASSERT_GE(by_vehicle[v.id].size(), 1u) << v.id << " made no passenger stop";
    EXPECT_EQ(net[v.id], last_on_board[v.id]) << v.id;
  }
  // V6's stops after it entered service: C-up, then D-up.
  std::vector<std::string> v6_stations;
  for (const auto &row : stops) {
    if (field(row, sc, "vehicle_id") == "V6") {
      EXPECT_GT(std::stod(field(row, sc, "time_s")), 60.0);
      v6_stations.push_back(field(row, sc, "station_id"));
    }
  }
  EXPECT_EQ(v6_stations, (std::vector<std::string>{"C-up", "D-up"}));
  // V4's last stop, at C-down (depot side): the passengers it carried all off, none on.
  const ifom::csv::Row *v4_last = nullptr;
  for (const auto &row : stops) {
    if (field(row, sc, "vehicle_id") == "V4") {
      v4_last = &row;
    }
  }
  ASSERT_NE(v4_last, nullptr);
  EXPECT_EQ(field(*v4_last, sc, "station_id"), "C-down");
  EXPECT_GT(std::stoll(field(*v4_last, sc, "alighted")), 0);
  EXPECT_EQ(field(*v4_last, sc, "boarded"), "0");
  EXPECT_EQ(field(*v4_last, sc, "on_board"), "0");
  EXPECT_GT(std::stoll(field(*v4_last, sc, "waiting_after")), 0); // they wait for the next
  // Then it parked on DEPOT-D (its last order INACTIVE, its recording on that track).
  const auto &oc = ifom::records::kOrderColumns;
  std::string v4_mode;
  for (const auto &row : ifom::csv::read(run / "operation" / "orders.csv", oc)) {
    if (field(row, oc, "vehicle_id") == "V4") {
      v4_mode = field(row, oc, "mode");
    }
  }
  EXPECT_EQ(v4_mode, "inactive");

  // Masses: every change is to empty + a stop's load, in the order of the stops, within
  // one ATS cycle plus the command lead (and a step) after the stop.
  const double latest_s =
      supervision.ats_cycle_s + supervision.command_lead_s + 2.0 * scenario.period_s;
  int changes = 0;
  for (const auto &v : scenario.vehicles) {
    const Csv csv(run / "vehicles" / (v.id + ".csv"));
    ASSERT_EQ(csv.rows(), scenario.final_step()) << v.id;
    const auto mass = csv.column("mass_kg");
    const auto time = csv.column("time_s");
    EXPECT_DOUBLE_EQ(mass.front(), v.params.empty_mass_kg + v.load_kg) << v.id;
    std::size_t next_stop = 0;
    for (std::size_t i = 1; i < mass.size(); ++i) {
      if (mass[i] == mass[i - 1]) {
        continue;
      }
      // The stop whose load this is: the next one whose load differs from the mass before.
      const auto &seen = by_vehicle[v.id];
      while (next_stop < seen.size() &&
             v.params.empty_mass_kg + seen[next_stop].load_kg == mass[i - 1]) {
        ++next_stop;
      }
      ASSERT_LT(next_stop, seen.size()) << v.id << " mass changed at row " << i;
      EXPECT_DOUBLE_EQ(mass[i], v.params.empty_mass_kg + seen[next_stop].load_kg) << v.id;
      EXPECT_GT(time[i], seen[next_stop].time_s) << v.id;
      EXPECT_LE(time[i], seen[next_stop].time_s + latest_s) << v.id;
      ++changes;
      ++next_stop;
    }
  }
  EXPECT_GE(changes, 3);

  // The recordings: no emergency brake; on each track no two vehicles closer than L_safe.
  std::map<std::string, Csv> csv;
  for (const auto &v : scenario.vehicles) {
    csv.emplace(v.id, Csv(run / "vehicles" / (v.id + ".csv")));
  }
  double min_gap_m = 1e9;
  for (std::size_t i = 0; i < scenario.final_step(); ++i) {
    for (const auto &v : scenario.vehicles) {
      ASSERT_EQ(csv.at(v.id).at(i, "cmd_emergency"), 0.0) << v.id << " emergency brake, row " << i;
    }
    for (const auto &[track, order] : ifom::test::fronts_by_track(csv, i)) {
      for (std::size_t k = 1; k < order.size(); ++k) {
        const double length_m = scenario.vehicle(order[k].second).params.length_m;
        min_gap_m = std::min(min_gap_m, order[k].first - length_m - order[k - 1].first);
      }
    }
  }
  EXPECT_GT(min_gap_m, scenario.controller.safety_margin_m);

  // Laps, from the recordings: each vehicle's lap counter rises by one exactly where its
  // front passes the circuit's chainage 0 (position_m falls by more than half the
  // circuit in one step), and nowhere else.
  const double circuit_m = scenario.line.length_m;
  std::map<std::string, int> laps;
  for (const auto &v : scenario.vehicles) {
    const auto lap = csv.at(v.id).column("lap");
    const auto position = csv.at(v.id).column("position_m");
    int wraps = 0;
    for (std::size_t i = 1; i < lap.size(); ++i) {
      const bool wrapped = position[i - 1] - position[i] > 0.5 * circuit_m;
      wraps += wrapped ? 1 : 0;
      EXPECT_EQ(lap[i] - lap[i - 1], wrapped ? 1.0 : 0.0) << v.id << " row " << i;
    }
    EXPECT_EQ(lap.back(), lap.front() + wraps) << v.id;
    laps[v.id] = static_cast<int>(lap.back());
  }
  EXPECT_EQ(laps,
            (std::map<std::string, int>{{"V1", 0}, {"V4", 0}, {"V6", 0}, {"V7", 0}, {"V8", 0}}));
  const auto track = csv.at("V4").column("track_index");
  EXPECT_NE(track.back(), track.front()) << "V4 ends on the depot track";

  // Every arrival within the stopping accuracy.
  const std::string ats_log = read_file(run / "logs" / "ats.log");
  const std::regex arrival("(V[0-9]) arrived at ([A-D]-(up|down)) \\(front (-?[0-9.e+-]+) m");
  std::set<std::string> arrived;
  for (auto it = std::sregex_iterator(ats_log.begin(), ats_log.end(), arrival);
       it != std::sregex_iterator(); ++it) {
    arrived.insert((*it)[1].str());
    EXPECT_LE(std::abs(std::stod((*it)[4].str())), ifom::report::kStoppingAccuracy_m)
        << (*it)[0].str();
  }
  EXPECT_EQ(arrived, in_service);

  // A second run, of a copy ending at 90 s (past the decisions at 60 s and V6's departure
  // from the depot; a whole second run would double the test's wall time): its
  // recordings byte for byte the first 90 s of the first run's.
  const fs::path short_file = run.string() + "_90s.yaml";
  {
    std::string text = read_file(scenario_file);
    for (const auto &[pattern, replacement] :
         {std::pair{std::string("\\.\\./data/"), (kSource / "data").string() + "/"},
          std::pair{std::string("day_forecast: forecasts/"),
                    "day_forecast: " + (kSource / "scenarios" / "forecasts").string() + "/"},
          std::pair{std::string("(duration_s|service_until_s): 300"), std::string("$1: 90")}}) {
      text = std::regex_replace(text, std::regex(pattern), replacement);
    }
    std::ofstream(short_file) << text;
  }
  const fs::path second = run.string() + "_90s";
  ASSERT_EQ(ifom::test::run_command(ifom::test::launch(short_file, second),
                                    second.string() + ".log", kRunTimeout),
            0)
      << read_file(second.string() + ".log");
  std::vector<fs::path> compared;
  for (const auto &v : scenario.vehicles) {
    compared.push_back(fs::path("vehicles") / (v.id + ".csv"));
  }
  for (const char *name : {"decisions.csv", "orders.csv", "stops.csv", "capacity.csv"}) {
    compared.push_back(fs::path("operation") / name);
  }
  for (const fs::path &file : compared) {
    const std::string short_run = read_file(second / file);
    EXPECT_GT(short_run.size(), 0u) << file;
    EXPECT_EQ(read_file(run / file).substr(0, short_run.size()), short_run) << file;
  }
  EXPECT_EQ(Csv(second / "vehicles" / "V1.csv").rows(),
            ifom::config::load_scenario(short_file).final_step());
}

} // namespace
