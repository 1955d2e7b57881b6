// System tier, a slice of the operating day (scenarios/morning_peak_slice.yaml): five
// units in service on the two-track line with the service plan and the peak's forecast,
// run through the launcher. Asserted from the run folder: passengers are conserved
// (operation/platforms.csv: arrived = boarded + waiting_end on every platform;
// operation/stops.csv: per vehicle the boarded less the alighted over its stops = its
// last on_board), passengers boarded at several stops, every vehicle's mass in
// vehicles/<id>.csv (mass_kg) changes only to empty mass + the load_kg of its stops, in
// their order, each within the ATS's cycle and the command lead after the stop; every
// arrival the train describer saw within the stopping accuracy of the report.
#include "process.hpp"
#include "system_run.hpp"

#include "ifom/common/csv.hpp"
#include "ifom/common/operation_records.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/report/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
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

TEST(SystemMorningPeakSlice, PassengersAreConservedAndTheMassesChangeAtTheStops) {
  const fs::path scenario_file = kSource / "scenarios" / "morning_peak_slice.yaml";
  const fs::path run = ifom::test::fresh_dir("morning_peak_slice");
  const fs::path log = run.string() + ".log";
  ASSERT_EQ(ifom::test::run_command(ifom::test::launch(scenario_file, run), log, kRunTimeout), 0)
      << read_file(log);
  const auto scenario = ifom::config::load_scenario(scenario_file);
  const auto &supervision = *scenario.supervision;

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
    ASSERT_GE(by_vehicle[v.id].size(), 1u) << v.id << " made no passenger stop";
    EXPECT_EQ(net[v.id], last_on_board[v.id]) << v.id;
  }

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
  EXPECT_EQ(arrived.size(), scenario.vehicles.size());
}

} // namespace
