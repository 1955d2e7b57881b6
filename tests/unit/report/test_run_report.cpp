// make_report on hand-written run folders: which formations it evaluates (the
// scenario's by default, --formation's when given) and how Table 1 numbers several.
#include "ifom/common/scenario_loader.hpp"
#include "ifom/report/run_report.hpp"
#include "ifom/report/time_series.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

namespace ifom::report {
namespace {

namespace fs = std::filesystem;
const fs::path source_dir{IFOM_SOURCE_DIR};

constexpr double kSpeed_mps = 10.0;
constexpr double kRowInterval_s = 0.1;
constexpr int kRows = 21;

// A completed run of the scenario: every vehicle at a constant speed from its
// initial position, level track.
fs::path write_run(const fs::path &scenario_file, const std::string &name) {
  const fs::path run = fs::temp_directory_path() /
                       ("ifom_test_run_report_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(run);
  fs::create_directories(run / "vehicles");
  std::ofstream(run / "status.txt") << "completed\n";
  for (const auto &v : config::load_scenario(scenario_file).vehicles) {
    std::ofstream csv(run / "vehicles" / (v.id + ".csv"));
    csv << "time_s,position_m,speed_mps,acceleration_mps2,emergency_brake,grade,battery_soc,"
           "battery_energy_J,regenerated_energy_J,traction_energy_J\n";
    for (int k = 0; k < kRows; ++k) {
      const double t = k * kRowInterval_s;
      csv << t << ',' << v.initial_position_m + kSpeed_mps * t << ',' << kSpeed_mps
          << ",0,0,0,1,0,0,0\n";
    }
  }
  return run;
}

std::string read(const fs::path &file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Report {
  std::string json;
  fs::path run;
};

// Also takes gnuplot off PATH: the pictures are not drawn (seconds each), the data
// files are still written.
ReportOptions options_for(const fs::path &scenario_file, const std::string &name,
                          std::vector<std::vector<std::string>> formations) {
  ::setenv("PATH", "", 1);
  ReportOptions options;
  options.run_dir = write_run(scenario_file, name);
  options.scenario_file = scenario_file;
  options.formations = std::move(formations);
  return options;
}

Report report_of(const fs::path &scenario_file, const std::string &name,
                 std::vector<std::vector<std::string>> formations = {}) {
  const ReportOptions options = options_for(scenario_file, name, std::move(formations));
  const ReportFiles files = make_report(options);
  return {read(files.json), options.run_dir};
}

bool has(const std::string &text, const std::string &part) {
  return text.find(part) != std::string::npos;
}

TEST(MakeReport, WithoutFormationOptionTheScenariosFormationIsEvaluated) {
  const Report r = report_of(source_dir / "scenarios" / "three_vehicle_ifom.yaml", "default");
  EXPECT_TRUE(has(r.json, "\"order\": [\"V1\", \"V2\", \"V3\"]")) << r.json;
  EXPECT_TRUE(has(r.json, "\"source\": \"scenario\"")) << r.json;
  EXPECT_TRUE(has(r.json, "\"k_v2_3_max_pos\"")) << r.json;
  EXPECT_TRUE(fs::exists(r.run / "plots" / "pair_V2_V3.dat"));
  fs::remove_all(r.run);
}

TEST(MakeReport, FormationOptionReplacesTheScenariosFormations) {
  const Report r =
      report_of(source_dir / "scenarios" / "three_vehicle_ifom.yaml", "option", {{"V2", "V3"}});
  EXPECT_TRUE(has(r.json, "\"order\": [\"V2\", \"V3\"]")) << r.json;
  EXPECT_TRUE(has(r.json, "\"source\": \"--formation\"")) << r.json;
  EXPECT_FALSE(has(r.json, "\"V1\", \"V2\"")) << r.json;
  EXPECT_FALSE(has(r.json, "\"k_v2_3_max_pos\"")) << "V2 is vehicle 1 here";
  EXPECT_FALSE(fs::exists(r.run / "plots" / "pair_V1_V2.dat"));
  fs::remove_all(r.run);
}

TEST(MakeReport, NoFormationAnywhereIsSvom) {
  const Report r = report_of(source_dir / "scenarios" / "three_vehicle_svom.yaml", "svom");
  EXPECT_TRUE(has(r.json, "\"formations\": [],")) << r.json;
  EXPECT_FALSE(has(r.json, "\"k_v1_2_max_pos\"")) << r.json;
  fs::remove_all(r.run);
}

// F1 = V1, V2, V3 and F2 = V5, V6 (V4 runs alone): Table 1 numbers F2's members 4 and
// 5, and its first pair has no string-stability ratio.
TEST(MakeReport, SeveralFormationsAreNumberedOneAfterTheOther) {
  const Report r =
      report_of(source_dir / "tests" / "unit" / "config" / "data" / "scenario_formation_good.yaml",
                "several");
  for (const char *key : {"\"k_v1_2_max_pos\"", "\"k_v2_3_max_pos\"", "\"k_v4_5_max_pos\"",
                          "\"e_2_3_ratio\"", "\"d_5_overturning\"", "\"t_k4_5\""}) {
    EXPECT_TRUE(has(r.json, key)) << key;
  }
  EXPECT_FALSE(has(r.json, "\"e_4_5_ratio\"")) << r.json;
  EXPECT_FALSE(has(r.json, "\"d_6_overturning\"")) << "V4 is in no formation";
  EXPECT_TRUE(has(r.json, "\"order\": [\"V5\", \"V6\"]")) << r.json;
  EXPECT_TRUE(fs::exists(r.run / "plots" / "pair_V5_V6.dat"));
  const std::string md = read(r.run / "report.md");
  EXPECT_TRUE(has(md, "K_v45max+: largest v_j - v_i (Eq. 2-3, < L_safe/t_free) (V5 -> V6)")) << md;
  fs::remove_all(r.run);
}

TEST(MakeReport, AVehicleInTwoFormationsIsAnInputError) {
  const ReportOptions options = options_for(source_dir / "scenarios" / "three_vehicle_ifom.yaml",
                                            "twice", {{"V1", "V2"}, {"V2", "V3"}});
  try {
    (void)make_report(options);
    ADD_FAILURE() << "accepted";
  } catch (const InputError &e) {
    EXPECT_TRUE(has(e.what(), "vehicle 'V2' is named twice")) << e.what();
  }
  fs::remove_all(options.run_dir);
}

// A run with a service (circulation: service_until_s) gets the Service section; its
// passengers come from operation/stops.csv (a small test input here) or are "not
// recorded in this run"; a run without a service has no such section.
TEST(MakeReport, TheServiceSectionOnlyWithAService) {
  const fs::path circulation = source_dir / "scenarios" / "circulation.yaml";
  const Report without_stops = report_of(circulation, "service");
  EXPECT_TRUE(has(without_stops.json, "\"service\": {")) << without_stops.json;
  EXPECT_TRUE(has(without_stops.json, "\"stops\": \"not recorded in this run\""));
  EXPECT_TRUE(has(without_stops.json, "\"members\": [\"V4\", \"V5\"]")) << "F1 existed";
  EXPECT_TRUE(fs::exists(without_stops.run / "plots" / "time_distance_V2.dat"));
  fs::remove_all(without_stops.run);

  // V1 at 10 m/s: 10 on board over the 10 m between its stops at 0.5 s and 1.5 s, 4 over
  // the 5 m from there to the record's end at 2 s: 0.12 passenger-km.
  const ReportOptions options = options_for(circulation, "stops", {});
  std::filesystem::create_directories(options.run_dir / "operation");
  std::ofstream(options.run_dir / "operation" / "stops.csv")
      << "time_s,vehicle_id,unit_id,station_id,direction,alighted,boarded,on_board,load_kg,"
         "dwell_s,held_s,early_s,waiting_after,left_behind\n"
      << "0.5,V1,V1,A-up,up,0,10,10,750,30,0,0,0,0\n1.5,V1,V1,B-up,up,6,0,4,300,30,0,0,0,3\n";
  const std::string json = read(make_report(options).json);
  EXPECT_TRUE(has(json, "\"passenger_km\": 0.120")) << json;
  EXPECT_TRUE(has(json, "\"left_behind\": 3")) << json;
  EXPECT_TRUE(has(json, "\"platforms\": \"not recorded in this run\"")) << json;
  fs::remove_all(options.run_dir);

  const Report none = report_of(source_dir / "scenarios" / "three_vehicle_ifom.yaml", "no_service");
  EXPECT_FALSE(has(none.json, "\"service\"")) << none.json;
  EXPECT_FALSE(fs::exists(none.run / "plots" / "time_distance.gp"));
  fs::remove_all(none.run);
}

} // namespace
} // namespace ifom::report
