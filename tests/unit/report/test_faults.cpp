// The report's fault section from the launcher's faults.csv, a plant's fail-safe record
// and the vehicles' series: what each vehicle did after the first fault.
#include "ifom/report/faults.hpp"

#include "ifom/common/scenario_loader.hpp"
#include "ifom/common/vehicle_records.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace ifom::report {
namespace {

namespace fs = std::filesystem;
namespace column = records::column;

using ifom::test::kSource;

// Three vehicles 20 m apart (front to front, 13.5 m long) at 10 m/s until 2 s; V2 and V3
// brake to a stop at 3 s, V3 ending 1 m behind V2's rear.
std::vector<TimeSeries> series_of_three() {
  const std::vector<std::string> names{std::string(column::time), std::string(column::position),
                                       std::string(column::speed),
                                       std::string(column::emergency_brake)};
  std::vector<TimeSeries> series;
  const std::vector<double> time{0.0, 1.0, 2.0, 3.0, 4.0};
  series.emplace_back(
      "V1", names,
      std::vector<std::vector<double>>{
          time, {40.0, 50.0, 60.0, 70.0, 80.0}, {10.0, 10.0, 10.0, 10.0, 10.0}, {0, 0, 0, 0, 0}});
  series.emplace_back(
      "V2", names,
      std::vector<std::vector<double>>{
          time, {20.0, 30.0, 40.0, 45.0, 45.0}, {10.0, 10.0, 10.0, 0.0, 0.0}, {0, 0, 1, 1, 1}});
  series.emplace_back(
      "V3", names,
      std::vector<std::vector<double>>{
          time, {0.0, 10.0, 20.0, 30.5, 30.5}, {10.0, 10.0, 10.0, 0.0, 0.0}, {0, 0, 0, 1, 0}});
  return series;
}

fs::path run_with_vehicles_folder(const std::string &name) {
  const fs::path run = fs::temp_directory_path() / ("ifom_test_faults_" + name);
  fs::remove_all(run);
  fs::create_directories(run / "vehicles");
  return run;
}

TEST(FaultReport, NoFaultNoSection) {
  const auto scenario = config::load_scenario(kSource / "scenarios" / "fault_vobc_kill.yaml");
  EXPECT_FALSE(read_fault_section(run_with_vehicles_folder("none"), scenario, series_of_three())
                   .has_value());
}

TEST(FaultReport, EachVehicleAfterTheFirstFaultAndTheGapAgainstLSafe) {
  const auto scenario = config::load_scenario(kSource / "scenarios" / "fault_vobc_kill.yaml");
  const fs::path run = run_with_vehicles_folder("kill");
  std::ofstream(run / "faults.csv") << "process,exit_status,what,wall_time_s\n"
                                    << "vobc.V2,137,killed by signal 9,12\n";
  std::ofstream(run / "vehicles" / "V2.fail_safe.csv")
      << "vehicle_id,failed_process,commands_lost_from_step,commands_lost_from_s,"
         "emergency_brake_from_step,emergency_brake_from_s\n"
      << "V2,vobc.V2,100,1,150,1.5\n";
  const auto section = read_fault_section(run, scenario, series_of_three());
  ASSERT_TRUE(section.has_value());
  ASSERT_EQ(section->processes.size(), 1u);
  EXPECT_EQ(section->processes[0].exit_status, 137);
  EXPECT_DOUBLE_EQ(section->fault_time_s, 1.0); // the plant's, not the wall time
  ASSERT_EQ(section->vehicles.size(), 3u);
  const auto &v1 = section->vehicles[0];
  EXPECT_TRUE(v1.ahead_id.empty());
  EXPECT_FALSE(v1.standing_from_s.has_value());
  const auto &v2 = section->vehicles[1];
  EXPECT_EQ(v2.ahead_id, "V1");
  EXPECT_DOUBLE_EQ(*v2.emergency_brake_from_s, 2.0);
  EXPECT_DOUBLE_EQ(*v2.standing_from_s, 3.0);
  const auto &v3 = section->vehicles[2];
  EXPECT_EQ(v3.ahead_id, "V2");
  EXPECT_DOUBLE_EQ(*v3.smallest_gap_m, 1.0); // 45 - 13.5 - 30.5
  EXPECT_DOUBLE_EQ(*v3.smallest_gap_time_s, 3.0);
  const std::string md = fault_markdown(*section);
  EXPECT_NE(md.find("| vobc.V2 | 137 | killed by signal 9 | 12 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| V3 | 10.000 | 3.000 | 3.000 | 30.500 | V2 | 1.000 | 3.000 | **no** |"),
            std::string::npos)
      << md; // L_safe 2 m
}

TEST(FaultReport, TheAtsOrdersFromTheFaultOn) {
  const auto scenario = config::load_scenario(kSource / "scenarios" / "fault_vobc_kill.yaml");
  const fs::path run = run_with_vehicles_folder("ats");
  std::ofstream(run / "vehicles" / "V2.fail_safe.csv")
      << "vehicle_id,failed_process,commands_lost_from_step,commands_lost_from_s,"
         "emergency_brake_from_step,emergency_brake_from_s\n"
      << "V2,vobc.V2,100,1,150,1.5\n";
  fs::create_directories(run / "operation");
  std::ofstream(run / "operation" / "orders.csv")
      << "effective_time_s,vehicle_id,revision,mode,formation_id,position,vehicle_ahead_id,"
         "destination\n"
      << "0,V1,1,ifom,F1,0,,B\n0,V2,1,ifom,F1,1,V1,B\n0,V3,1,ifom,F1,2,V2,B\n"
      << "3,V2,2,inactive,,0,,B\n3,V1,2,svom,,0,,B\n3,V3,2,svom,,0,V2,B\n";
  const auto section = read_fault_section(run, scenario, series_of_three());
  ASSERT_TRUE(section.has_value());
  ASSERT_EQ(section->ats_orders.size(), 3u); // the orders before the fault are left out
  EXPECT_EQ(section->ats_orders[0].vehicle_id, "V2");
  EXPECT_EQ(section->ats_orders[0].mode, "inactive");
  const std::string md = fault_markdown(*section);
  EXPECT_NE(md.find("| 3.000 | V3 | 2 | svom | - | 0 | V2 | B |"), std::string::npos) << md;
  EXPECT_EQ(fault_json(*section)["ats_orders"].size(), 3u);
}

} // namespace
} // namespace ifom::report
