// The report's service section: headways, capacity over time, formations from the
// orders, passengers from stops.csv/platforms.csv (small test inputs written here, in
// the columns of records::kStopColumns and kPlatformColumns) and the diagram's axis.
#include "ifom/report/service.hpp"

#include "ifom/common/scenario_loader.hpp"
#include "ifom/common/vehicle_records.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace ifom::report {
namespace {

namespace fs = std::filesystem;

const config::Line &two_track_line() {
  static const config::Line line =
      config::load_line(fs::path(IFOM_SOURCE_DIR) / "data/lines/two_track_line.yaml");
  return line;
}

// A record of time, speed and front position rows.
TimeSeries speed_position_record(const std::string &id, std::vector<double> t,
                                 std::vector<double> v, std::vector<double> x) {
  return TimeSeries(id, column_names({column::time, column::speed, column::position}),
                    {std::move(t), std::move(v), std::move(x)});
}

fs::path run_with_operation_folder(const std::string &name) {
  const fs::path run = fs::temp_directory_path() / ("ifom_test_service_" + name);
  fs::remove_all(run);
  fs::create_directories(run / "operation");
  return run;
}

std::vector<OrderRow> orders_in(const fs::path &run, const std::string &rows) {
  std::ofstream(run / "operation" / "orders.csv")
      << "effective_time_s,vehicle_id,revision,mode,formation_id,position,vehicle_ahead_id,"
         "destination\n"
      << rows;
  return read_orders(run);
}

// A-up's stopping point is 200 m: V1, V2 and V3 leave it at 10, 30 and 70 s; V5
// follows V4 in F1 (its departure at 50 s is not a unit's); V3 leaves 1000 m (B-up)
// too, and a start 20 m short of A-up (held behind a unit) is no stop there.
TEST(ServiceHeadways, DeparturesPerStationAFormationIsOneUnit) {
  const fs::path run = run_with_operation_folder("headways");
  const auto orders = orders_in(run, "0,V4,1,ifom,F1,0,,A-up\n0,V5,1,ifom,F1,1,V4,A-up\n"
                                     "0,V1,1,svom,,0,,A-up\n");
  const std::vector<std::string> ids{"V1", "V2", "V3", "V5", "V6"};
  const std::vector<TimeSeries> series{
      speed_position_record("V1", {9, 10}, {0, 1}, {200, 200.01}),
      speed_position_record("V2", {29, 30}, {0, 1}, {200.5, 200.51}),
      speed_position_record("V3", {69, 70, 100, 101, 102}, {0, 1, 1, 0, 1},
                            {6280 - 0.5, 6280, 7080, 7080, 7081}),
      speed_position_record("V5", {49, 50}, {0, 1}, {200, 200.01}),
      speed_position_record("V6", {79, 80}, {0, 1}, {180, 180.01})};
  const auto rows = headway_rows(two_track_line(), ids, series, orders, {});
  ASSERT_EQ(rows.size(), 8u); // A-up .. D-up, D-down .. A-down
  const HeadwayRow &a = rows[0];
  EXPECT_EQ(a.station_id, "A-up");
  EXPECT_EQ(a.direction, "up");
  ASSERT_EQ(a.departures.size(), 3u);
  EXPECT_EQ(a.departures[2].vehicle_id, "V3");
  ASSERT_TRUE(a.mean_s && a.cv);
  EXPECT_DOUBLE_EQ(*a.mean_s, 30.0);      // headways 20 and 40 s
  EXPECT_NEAR(*a.cv, 10.0 / 30.0, 1e-12); // population std 10 s
  EXPECT_DOUBLE_EQ(*a.min_s, 20.0);
  EXPECT_DOUBLE_EQ(*a.max_s, 40.0);
  EXPECT_EQ(rows[1].departures.size(), 1u); // B-up: V3 at 102 s, no headway yet
  EXPECT_FALSE(rows[1].mean_s.has_value());
  EXPECT_EQ(rows[7].direction, "down");
  // Without orders the scenario's formation makes V5 a follower.
  const std::vector<config::Formation> formations{{"F1", {"V4", "V5"}}};
  EXPECT_TRUE(follows_at({}, formations, "V5", 50.0));
  EXPECT_FALSE(follows_at({}, formations, "V4", 50.0));
  EXPECT_FALSE(follows_at(orders, formations, "V1", 50.0));
}

// Each judgment holds until the next one of its direction, the last until the end.
TEST(ServiceCapacity, TimeMeansOverTheJudgments) {
  OperationRecord speed_position_record;
  speed_position_record.capacity = {{0.0, "up", std::nullopt, 0.4, 0.15, 2, 0, 400.0, std::nullopt},
                                    {10.0, "up", 0.8, 0.4, 0.15, 2, 0, 400.0, 800.0},
                                    {30.0, "up", 0.8, 0.8, 0.15, 4, 0, 800.0, 800.0},
                                    {0.0, "down", 0.2, 0.2, 0.15, 1, 0, 200.0, 200.0}};
  const auto s = capacity_summary(speed_position_record, 40.0);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].direction, "up");
  EXPECT_DOUBLE_EQ(s[0].covered_s, 40.0);
  EXPECT_DOUBLE_EQ(s[0].mean_capacity_pph, (400.0 * 30 + 800.0 * 10) / 40.0);
  ASSERT_TRUE(s[0].mean_demand_pph.has_value());
  EXPECT_DOUBLE_EQ(*s[0].mean_demand_pph, 800.0);
  EXPECT_DOUBLE_EQ(s[0].forecast_s, 30.0);
  EXPECT_DOUBLE_EQ(s[0].short_s, 20.0);
  EXPECT_DOUBLE_EQ(s[1].short_s, 0.0);
}

// F2 = V3, V4, V5 from 0 s; P1 joins behind V5 at 22 s (another formation from then);
// V5 leaves at 92 s. Without orders: the scenario's formations over the whole run.
TEST(ServiceFormations, EveryFormationAsItExistedFromTheOrders) {
  const fs::path run = run_with_operation_folder("spells");
  const auto orders = orders_in(
      run, "0,V3,1,ifom,F2,0,,A-down\n0,V4,1,ifom,F2,1,V3,A-down\n0,V5,1,ifom,F2,2,V4,A-down\n"
           "0,P1,1,inactive,,0,,\n22,P1,2,ifom,F2,3,V5,A-down\n"
           "92,V5,2,svom,,0,,D2\n92,P1,3,ifom,F2,2,V4,A-down\n");
  const auto spells = formation_spells(orders, {}, {"V3", "V4", "V5"}, 0.0, 150.0);
  ASSERT_EQ(spells.size(), 3u);
  EXPECT_EQ(spells[0].members, (std::vector<std::string>{"V3", "V4", "V5"}));
  EXPECT_DOUBLE_EQ(spells[0].from_s, 0.0);
  EXPECT_DOUBLE_EQ(spells[0].to_s, 22.0);
  EXPECT_EQ(spells[1].members, (std::vector<std::string>{"V3", "V4", "V5", "P1"}));
  EXPECT_DOUBLE_EQ(spells[1].to_s, 92.0);
  EXPECT_EQ(spells[2].members, (std::vector<std::string>{"V3", "V4", "P1"}));
  EXPECT_DOUBLE_EQ(spells[2].from_s, 92.0);
  EXPECT_DOUBLE_EQ(spells[2].to_s, 150.0);
  const auto scenario = formation_spells({}, {{"F1", {"V1", "V2"}}}, {"V1", "V2"}, 0.0, 50.0);
  ASSERT_EQ(scenario.size(), 1u);
  EXPECT_EQ(scenario[0].id, "F1");
  EXPECT_DOUBLE_EQ(scenario[0].to_s, 50.0);
}

const std::string kStops =
    "time_s,vehicle_id,unit_id,station_id,direction,alighted,boarded,on_board,load_kg,dwell_s,"
    "held_s,early_s,waiting_after,left_behind\n"
    "10,V1,V1,A-up,up,0,20,20,1500,30,0,0,0,0\n"
    "100,V1,V1,B-up,up,5,10,25,1875,30,0,0,4,4\n"
    "20,V4,F1,A-up,up,0,8,8,600,30,0,-2,0,0\n"
    "20,V5,F1,A-up,up,0,6,6,450,30,0,-2,0,0\n";
const std::string kPlatforms = "station_id,direction,arrived,boarded,alighted,left_behind,"
                               "waiting_end,mean_wait_s,p95_wait_s\n"
                               "A-up,up,40,34,0,0,6,35.5,80.25\n"
                               "B-up,up,14,10,5,4,4,50,120\n";

// On board after each stop x the distance to the next stop of that vehicle (after the
// last one to the end of its record): V1 20 x 0.8 km + 25 x 0.2 km, V4 8 x 1 km, V5
// 6 x 1 km.
TEST(ServicePassengers, CarriedLeftBehindWaitsAndPassengerKm) {
  const fs::path run = run_with_operation_folder("passengers");
  std::ofstream(run / "operation" / "stops.csv") << kStops;
  std::ofstream(run / "operation" / "platforms.csv") << kPlatforms;
  const auto stops = read_stops(run);
  const auto platforms = read_platforms(run);
  ASSERT_TRUE(stops.has_value());
  ASSERT_TRUE(platforms.has_value());
  ASSERT_EQ(stops->size(), 4u);
  EXPECT_EQ((*stops)[2].unit_id, "F1");
  EXPECT_DOUBLE_EQ((*stops)[1].left_behind, 4.0);
  EXPECT_DOUBLE_EQ((*platforms)[0].p95_wait_s, 80.25);
  const std::vector<std::string> ids{"V1", "V4", "V5"};
  const std::vector<TimeSeries> series{
      speed_position_record("V1", {0, 10, 100, 130}, {0, 0, 0, 5}, {200, 200, 1000, 1200}),
      speed_position_record("V4", {0, 20, 90}, {0, 0, 5}, {200, 200, 1200}),
      speed_position_record("V5", {0, 20, 90}, {0, 0, 5}, {170, 170, 1170})};
  const double pkm = passenger_km(*stops, ids, series);
  EXPECT_NEAR(pkm, 20 * 0.8 + 25 * 0.2 + 8 * 1.0 + 6 * 1.0, 1e-9);
  EXPECT_THROW(passenger_km(*stops, {"V1", "V4"}, {series[0], series[1]}), InputError);

  ServiceReport service;
  service.vehicle_ids = ids;
  service.energy = {{3.6e6, 0, 0, 0, 0, 1000.0, {}},
                    {3.6e6, 0, 0, 0, 0, 1000.0, {}},
                    {3.6e6, 0, 0, 0, 0, 1000.0, {}}};
  service.stops = stops;
  service.platforms = platforms;
  service.passenger_km = pkm;
  const std::string md = service_markdown(service);
  EXPECT_NE(md.find("- carried (boarded): 44 passengers; alighted 5; left behind (had to wait "
                    "for a later unit) 4"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| A-up | up | 2 | 34 | 0 | 0 | 30.000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| A-up | up | 40 | 34 | 0 | 0 | 6 | 35.500 | 80.250 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("0.0857 kWh/pkm"), std::string::npos) << md; // 3 kWh / 35 pkm
  EXPECT_NE(md.find("| all | 3.000 | 3.0000 | 1.0000 |"), std::string::npos) << md;
  const std::string json = json::dump_one_line(service_json(service));
  EXPECT_NE(json.find("\"passenger_km\": 35.000"), std::string::npos) << json;
}

// Absent files are "not recorded in this run", never a number.
TEST(ServicePassengers, AbsentRecordsAreNotRecorded) {
  const fs::path run = run_with_operation_folder("absent");
  EXPECT_FALSE(read_stops(run).has_value());
  EXPECT_FALSE(read_platforms(run).has_value());
  const ServiceReport service;
  const std::string md = service_markdown(service);
  EXPECT_NE(md.find("stops (operation/stops.csv): not recorded in this run"), std::string::npos)
      << md;
  EXPECT_NE(md.find("waits per platform (operation/platforms.csv): not recorded in this run"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("carried"), std::string::npos) << md;
  const std::string json = json::dump_one_line(service_json(service));
  EXPECT_NE(json.find("\"stops\": \"not recorded in this run\""), std::string::npos) << json;
  std::ofstream(run / "operation" / "stops.csv") << "time_s,vehicle_id\n1,V1\n";
  EXPECT_THROW((void)read_stops(run), InputError); // not the contract's columns
}

// UP rises from A, DOWN falls back to A (the opposite platform), each loop is a hump
// beyond its terminal of up to half its 240 m; a running chainage a lap on is the place.
TEST(ServiceDiagram, TheCircuitOnOneDistanceAxis) {
  const config::Line &line = two_track_line();
  EXPECT_DOUBLE_EQ(diagram_distance_m(line, 200.0), 200.0);
  EXPECT_DOUBLE_EQ(diagram_distance_m(line, 5680.0), 160.0);  // A-down
  EXPECT_DOUBLE_EQ(diagram_distance_m(line, 3280.0), 2560.0); // D-down
  EXPECT_DOUBLE_EQ(diagram_distance_m(line, 2850.0), 2850.0); // 50 m into LOOP-D
  EXPECT_DOUBLE_EQ(diagram_distance_m(line, 3000.0), 2840.0); // 40 m before its end
  EXPECT_DOUBLE_EQ(diagram_distance_m(line, 5870.0), -30.0);  // 30 m into LOOP-A
  EXPECT_DOUBLE_EQ(diagram_distance_m(line, 6060.0), -20.0);
  EXPECT_DOUBLE_EQ(diagram_distance_m(line, 6080.0 + 200.0), 200.0);
  const fs::path run = run_with_operation_folder("diagram");
  const std::vector<TimeSeries> series{
      speed_position_record("V1", {0, 0.5, 1, 2.5}, {0, 1, 1, 1}, {2790, 2800, 2850, 3000})};
  EXPECT_EQ(write_time_distance_plot(run, line, {"V1"}, series), "time_distance.gp");
  std::ifstream in(run / "time_distance_V1.dat");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(data, "# time_s distance_m\n0.000 2790.000\n1.000 2850.000\n2.500 2840.000\n");
  std::ifstream gp(run / "time_distance.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("set label 'A-down'"), std::string::npos) << script;
}

} // namespace
} // namespace ifom::report
