#include "ifom/report/plots.hpp"
#include "ifom/report/report.hpp"
#include "report_test_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ifom::report {
namespace {

VehicleMetrics sample_metrics() {
  VehicleMetrics m;
  m.vehicle_id = "V1";
  m.rows = 3;
  m.duration_s = 0.02;
  m.departure_time_s = 0.01;
  m.destination_station = "B";
  m.stopping_point_m = 1800.0;
  m.final_position_m = 1799.8;
  m.arrival_time_s = 90.0;
  m.travel_time_s = 89.99;
  m.stopping_error_m = -0.2;
  m.max_speed_mps = 20.0;
  m.design_speed_mps = 22.0;
  m.min_speed_margin_mps = 0.25;
  m.max_acceleration_mps2 = 0.9;
  m.comfort_acceleration_mps2 = 1.0;
  m.max_deceleration_mps2 = 1.1;
  m.comfort_deceleration_mps2 = 1.0;
  m.jerk_window_s = kDefaultJerkWindow_s;
  m.jerk.max_abs_mps3 = 0.6;
  m.jerk.integral_abs_mps2 = 3.2;
  m.energy.battery_drawn_J = 3.6e6;
  m.energy.distance_m = 2000.0;
  m.energy.battery_drawn_J_per_m = 1800.0;
  return m;
}

using test::find_row;

TEST(Fixed, PrintsFixedDecimalsAndNeverMinusZero) {
  EXPECT_EQ(fixed(1.23456, 3), "1.235");
  EXPECT_EQ(fixed(-0.0001, 3), "0.000");
  EXPECT_EQ(fixed(-0.2, 3), "-0.200");
  EXPECT_EQ(fixed(2.0, 0), "2");
}

TEST(Judge, ComparesAgainstTheLimitByKind) {
  IndexRow r;
  r.limit = 0.75;
  r.limit_kind = LimitKind::at_most;
  r.result = 0.75;
  EXPECT_EQ(judge(r), Verdict::pass);
  r.result = 0.76;
  EXPECT_EQ(judge(r), Verdict::fail);
  r.limit_kind = LimitKind::magnitude_at_most;
  r.limit = 0.3;
  r.result = -0.31;
  EXPECT_EQ(judge(r), Verdict::fail);
  r.limit_kind = LimitKind::at_least;
  r.limit = 0.0;
  r.result = -0.01;
  EXPECT_EQ(judge(r), Verdict::fail);
  r.result.reset();
  EXPECT_EQ(judge(r), Verdict::not_available);
  r.limit_kind = LimitKind::none;
  EXPECT_EQ(judge(r), Verdict::info);
}

TEST(IndexRows, CarryTheMetricsAndTheirLimits) {
  const auto rows = index_rows(sample_metrics());
  EXPECT_EQ(judge(find_row(rows, "stopping_error")), Verdict::pass);
  EXPECT_EQ(judge(find_row(rows, "max_deceleration")), Verdict::fail);
  EXPECT_EQ(judge(find_row(rows, "max_jerk")), Verdict::pass);
  EXPECT_DOUBLE_EQ(find_row(rows, "max_jerk").limit, kComfortJerkLimit_mps3);
  EXPECT_DOUBLE_EQ(*find_row(rows, "battery_energy_drawn").result, 1.0); // 3.6 MJ = 1 kWh
  EXPECT_DOUBLE_EQ(*find_row(rows, "battery_energy_per_km").result, 0.5);
  EXPECT_EQ(judge(find_row(rows, "jerk_integral")), Verdict::info);
}

RunReport sample_report() {
  RunReport r;
  r.scenario_name = "reference";
  r.scenario_description = "three \"vehicles\"";
  r.run_status = "completed";
  r.period_s = 0.01;
  r.jerk_window_s = kDefaultJerkWindow_s;
  r.vehicles.push_back(sample_metrics());
  r.notes.push_back("overturning coefficient: not computed");
  return r;
}

TEST(JsonReport, IsStableAndEscaped) {
  const std::string a = json_report(sample_report());
  EXPECT_EQ(a, json_report(sample_report()));
  EXPECT_NE(a.find("\"description\": \"three \\\"vehicles\\\"\""), std::string::npos) << a;
  EXPECT_NE(a.find("\"stopping_error\": {\"result\": -0.200, \"limit\": 0.500, \"limit_kind\": "
                   "\"magnitude_at_most\", \"pass\": true, \"unit\": \"m\""),
            std::string::npos)
      << a;
  EXPECT_NE(a.find("\"max_deceleration\": {\"result\": 1.100, \"limit\": 1.000, \"limit_kind\": "
                   "\"at_most\", \"pass\": false"),
            std::string::npos)
      << a;
}

TEST(MarkdownReport, HasATableRowPerIndexAndTheNotes) {
  const std::string md = markdown_report(sample_report());
  EXPECT_NE(md.find("# Run report: reference"), std::string::npos);
  EXPECT_NE(md.find("| J: maximum \\|da/dt\\| (moving average 0.100 s, Eq. 12) | 0.600 | <= "
                    "0.750 | pass | m/s^3 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- overturning coefficient: not computed"), std::string::npos);
}

TEST(PlotScript, JerkPictureHasBothLimitLinesAndEveryVehicle) {
  const auto specs = plot_specs();
  const auto jerk = std::find_if(specs.begin(), specs.end(),
                                 [](const PlotSpec &s) { return s.kind == PlotKind::jerk_time; });
  ASSERT_NE(jerk, specs.end());
  const std::string gp = plot_script(*jerk, {"V1", "V2"}, 0.75);
  EXPECT_NE(gp.find("set output 'jerk_time.png'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("'V1_jerk.dat'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("'V2_jerk.dat'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("0.7500 with lines"), std::string::npos) << gp;
  EXPECT_NE(gp.find("-0.7500 with lines"), std::string::npos) << gp;
}

TEST(PlotScript, SpeedPositionPictureHasThePermittedSpeedPerVehicle) {
  const auto specs = plot_specs();
  const auto speed_position = std::find_if(specs.begin(), specs.end(), [](const PlotSpec &s) {
    return s.kind == PlotKind::speed_position;
  });
  ASSERT_NE(speed_position, specs.end());
  const std::string gp = plot_script(*speed_position, {"V1"}, 0.75);
  EXPECT_NE(gp.find("'V1.dat' using 2:4"), std::string::npos) << gp;
  EXPECT_NE(gp.find("'V1 permitted'"), std::string::npos) << gp;
}

} // namespace
} // namespace ifom::report
