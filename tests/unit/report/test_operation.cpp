// The operation section of the report from the ATS's records.
#include "ifom/report/operation.hpp"

#include "ifom/common/scenario_loader.hpp"
#include "ifom/report/time_series.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace ifom::report {
namespace {

namespace fs = std::filesystem;

fs::path run_with(const std::string &name, const std::string &capacity,
                  const std::string &decisions) {
  const fs::path run = fs::temp_directory_path() / ("ifom_test_operation_" + name);
  fs::remove_all(run);
  fs::create_directories(run / "operation");
  std::ofstream(run / "operation" / "capacity.csv")
      << "time_s,direction,kp,kc,kq,vehicles_in_service,formations,capacity_pph,demand_pph\n"
      << capacity;
  std::ofstream(run / "operation" / "decisions.csv")
      << "time_s,direction,decision,vehicle_change,kp,kc,carried_out,reason\n"
      << decisions;
  return run;
}

const std::string kCapacity = "0,up,,0.4,0.15,2,1,400,\n"
                              "10,up,0.45,0.4,0.15,2,1,400,450\n"
                              "20,up,0.85,0.4,0.15,2,1,400,850\n"
                              "30,up,0.85,0.8,0.15,4,1,800,850\n"
                              "40,up,0.85,0.8,0.15,4,1,800,850\n"
                              "50,up,0.85,0.8,0.15,4,1,800,850\n";
const std::string kDecisions =
    "0,up,no_forecast,0,,0.4,,\"up: no forecast in force, capacity kept\"\n"
    "20,up,add,2,0.85,0.4,2,\"up: |Kp - Kc| 0.45 > Kq: short, add 2 vehicle(s); P1 joins F1 behind "
    "V2\"\n";

// F2 = V3, V4, V5: P1 joins behind V5 at 22 s (F2 stays coupled), V5 leaves at 92 s.
TEST(OperationReport, AFormationEndsWhenAMemberLeavesItNotWhenOneJoins) {
  const fs::path run = run_with("orders", kCapacity, kDecisions);
  std::ofstream(run / "operation" / "orders.csv")
      << "effective_time_s,vehicle_id,revision,mode,formation_id,position,vehicle_ahead_id,"
         "destination\n"
      << "0,V3,1,ifom,F2,0,,A-down\n0,V4,1,ifom,F2,1,V3,A-down\n0,V5,1,ifom,F2,2,V4,A-down\n"
      << "0,P1,1,inactive,,0,,\n"
      << "22,V3,2,ifom,F2,0,,A-down\n22,P1,2,ifom,F2,3,V5,A-down\n"
      << "92,V5,2,svom,,0,V4,D2\n92,V4,2,ifom,F2,1,V3,A-down\n";
  const auto orders = read_orders(run);
  ASSERT_EQ(orders.size(), 8u);
  EXPECT_EQ(orders[5].vehicle_ahead_id, "V5");
  EXPECT_EQ(orders[6].mode, "svom");
  const auto split = decoupled_at(orders, {"V3", "V4", "V5"});
  ASSERT_TRUE(split.has_value());
  EXPECT_DOUBLE_EQ(split->time_s, 92.0);
  EXPECT_EQ(split->vehicle_id, "V5");
  EXPECT_FALSE(decoupled_at(orders, {"V3", "V4"}).has_value()); // V4 stays behind V3
  EXPECT_TRUE(read_orders(run_with("no_orders", kCapacity, kDecisions)).empty());
}

TEST(OperationReport, NoRecordsNoSection) {
  const fs::path run = fs::temp_directory_path() / "ifom_test_operation_none";
  fs::remove_all(run);
  fs::create_directories(run);
  EXPECT_FALSE(read_operation(run).has_value());
}

TEST(OperationReport, ReadsTheRecordsAndKeepsTheRowsWhereSomethingChanged) {
  const auto record = read_operation(run_with("good", kCapacity, kDecisions));
  ASSERT_TRUE(record.has_value());
  ASSERT_EQ(record->capacity.size(), 6u);
  EXPECT_FALSE(record->capacity[0].kp.has_value());
  ASSERT_EQ(record->decisions.size(), 2u);
  EXPECT_EQ(record->decisions[1].carried_out, "2");
  EXPECT_EQ(record->decisions[1].reason,
            "up: |Kp - Kc| 0.45 > Kq: short, add 2 vehicle(s); P1 joins F1 behind V2");
  const auto changes = capacity_changes(*record);
  ASSERT_EQ(changes.size(), 5u); // 0, 10, 20, 30 and the last row
  EXPECT_DOUBLE_EQ(changes[3].time_s, 30.0);
  EXPECT_DOUBLE_EQ(changes.back().time_s, 50.0);
}

TEST(OperationReport, MeasuresHowLongCapacityWasOffTheDemand) {
  const auto record = read_operation(run_with("mismatch", kCapacity, kDecisions));
  const auto m = mismatches(*record);
  ASSERT_EQ(m.size(), 1u);
  // |0.85 - 0.4| > 0.15 from 20 s until the judgment at 30 s.
  EXPECT_DOUBLE_EQ(m[0].longest_s, 10.0);
  EXPECT_DOUBLE_EQ(m[0].total_s, 10.0);
}

TEST(OperationReport, WritesTablesJsonAndThePictureScript) {
  const fs::path run = run_with("write", kCapacity, kDecisions);
  const auto record = read_operation(run);
  const std::string md = operation_markdown(*record, "plots/capacity_demand.png");
  EXPECT_NE(md.find("| 20.00 | up | 0.850 | 0.400 | 0.150 | 850 | 400 | 2 | 1 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 20.00 | up | add | 2 | 2 | up: \\|Kp - Kc\\| 0.45 > Kq: short"),
            std::string::npos)
      << md;
  const std::string json = ifom::json::dump_one_line(operation_json(*record));
  EXPECT_NE(json.find("\"decision\": \"add\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"kp\": null"), std::string::npos) << json;
  fs::create_directories(run / "plots");
  EXPECT_EQ(write_operation_plot(run / "plots", *record), "capacity_demand.gp");
  EXPECT_TRUE(fs::exists(run / "plots" / "operation_up.dat"));
}

TEST(OperationReport, AMalformedRecordNamesItsFileAndLine) {
  const fs::path run = run_with("bad", "0,up,,x,0.15,2,1,400,\n", kDecisions);
  try {
    (void)read_operation(run);
    FAIL() << "accepted";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("capacity.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

// A unit in service stands at the station its last order leads away from: its stop is
// judged there, also across a circuit's wrap; none without a known place.
TEST(JudgedStop, IsTheNearestOfTheVehiclesDestinations) {
  const config::Line line =
      config::load_line(fs::path(IFOM_SOURCE_DIR) / "data/lines/two_track_line.yaml");
  config::ScenarioVehicle v2;
  v2.id = "V2";
  v2.destination_station = "B-up";
  const auto order = [](const char *vehicle, int revision, const char *destination) {
    OrderRow o;
    o.vehicle_id = vehicle;
    o.revision = revision;
    o.mode = "svom";
    o.destination = destination;
    return o;
  };
  std::vector<OrderRow> orders{order("V2", 1, "B-up"), order("V2", 2, "C-up"),
                               order("V2", 3, "D-up"), order("V9", 1, "A-up")};
  const auto at_c = judged_stop(orders, v2, line, 1799.8); // C-up's stopping point 1800 m
  ASSERT_TRUE(at_c.has_value());
  EXPECT_EQ(at_c->destination, "C-up");
  EXPECT_DOUBLE_EQ(at_c->stopping_point_m, 1800.0);
  EXPECT_DOUBLE_EQ(at_c->near_front_m, 1800.0);

  orders.push_back(order("V2", 4, "A-up"));
  const double lap_m = line.length_m;
  const auto next_lap = judged_stop(orders, v2, line, lap_m + 200.3); // A-up, one lap on
  ASSERT_TRUE(next_lap.has_value());
  EXPECT_EQ(next_lap->destination, "A-up"); // not V9's order: its own
  EXPECT_DOUBLE_EQ(next_lap->stopping_point_m, 200.0);
  EXPECT_DOUBLE_EQ(next_lap->near_front_m, lap_m + 200.0);

  config::ScenarioVehicle lost;
  lost.id = "V7";
  EXPECT_FALSE(judged_stop({order("V7", 1, "nowhere")}, lost, line, 500.0).has_value());
}

} // namespace
} // namespace ifom::report
