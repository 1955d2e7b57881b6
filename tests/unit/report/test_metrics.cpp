#include "ifom/report/metrics.hpp"
#include "report_test_helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ifom::report {
namespace {

constexpr double kStep_s = 0.01;
using test::kTight;

// A line 2000 m long, 80 km/h (22.222 m/s), with a 10 m/s limit on [1000, 1200) m
// and stations A at 100 m and B at 1800 m.
config::Line hand_built_line() {
  config::Line line;
  line.id = "test";
  line.source_file = "test_line.yaml";
  line.length_m = 2000.0;
  line.line_speed_limit_mps = 80.0 / 3.6;
  line.speed_limits.push_back({1000.0, 1200.0, 10.0});
  line.stations.push_back({"A", "Alpha", 100.0, 60.0, 30.0});
  line.stations.push_back({"B", "Beta", 1800.0, 60.0, 30.0});
  return line;
}

TEST(FindTravel, DepartureIsFirstMovingRowArrivalIsStartOfFinalStop) {
  const std::vector<double> v = {0, 0, 0.5, 1, 0.5, 0, 0, 1, 0.005, 0, 0};
  const Travel t = find_travel(v);
  ASSERT_TRUE(t.departure_index);
  ASSERT_TRUE(t.arrival_index);
  EXPECT_EQ(*t.departure_index, 2u);
  EXPECT_EQ(*t.arrival_index, 8u); // the stop at rows 5-6 is not for good
}

TEST(FindTravel, NoDepartureWhenNeverMoving) {
  const Travel t = find_travel({0, 0.005, 0});
  EXPECT_FALSE(t.departure_index);
  EXPECT_FALSE(t.arrival_index);
}

TEST(FindTravel, NoArrivalWhenStillMovingAtTheEnd) {
  const Travel t = find_travel({0, 1, 2, 0.5});
  ASSERT_TRUE(t.departure_index);
  EXPECT_FALSE(t.arrival_index);
}

TEST(StoppingError, ShortOfTheStoppingPointIsNegative) {
  EXPECT_NEAR(stopping_error_m(1799.8, 1800.0), -0.2, kTight);
  EXPECT_NEAR(stopping_error_m(1800.3, 1800.0), 0.3, kTight);
}

TEST(Extremes, FirstRowOfTheExtremeIsReported) {
  const std::vector<double> a = {0.1, 0.9, -1.2, 0.9, -1.2};
  EXPECT_EQ(max_of(a).index, 1u);
  EXPECT_DOUBLE_EQ(max_of(a).value, 0.9);
  EXPECT_EQ(min_of(a).index, 2u);
  EXPECT_THROW((void)max_of({}), std::invalid_argument);
}

TEST(PermittedSpeed, IsTheMostRestrictiveLimitOverTheVehicleLength) {
  const LineGeometry line(hand_built_line());
  constexpr double kLength_m = 10.0;
  const std::vector<double> front_m = {995.0, 1005.0, 1205.0, 1215.0};
  const auto permitted = permitted_speed_mps(front_m, kLength_m, line);
  ASSERT_EQ(permitted.size(), 4u);
  EXPECT_NEAR(permitted[0], 80.0 / 3.6, kTight); // limit not reached by the front
  EXPECT_NEAR(permitted[1], 10.0, kTight);       // front inside
  EXPECT_NEAR(permitted[2], 10.0, kTight);       // rear still inside
  EXPECT_NEAR(permitted[3], 80.0 / 3.6, kTight); // whole vehicle past it
}

TEST(SpeedMargin, SmallestMarginAndWhere) {
  const LineGeometry line(hand_built_line());
  const std::vector<double> front_m = {995.0, 1005.0, 1205.0, 1215.0};
  const std::vector<double> speed_mps = {15.0, 9.8, 10.5, 21.0};
  const auto permitted = permitted_speed_mps(front_m, 10.0, line);
  const SpeedMargin m = smallest_speed_margin(speed_mps, permitted);
  EXPECT_EQ(m.index, 2u);
  EXPECT_NEAR(m.margin_mps, -0.5, kTight); // 0.5 m/s over with the rear in the limit
}

TEST(MovingAverage, LeavesALinearSeriesUnchangedIncludingTheEnds) {
  const auto t = test::times(101, kStep_s);
  std::vector<double> a;
  for (const double ts : t) {
    a.push_back(0.3 + 0.5 * ts);
  }
  const auto s = centred_moving_average(t, a, 0.1);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(s[i], a[i], kTight) << "row " << i;
  }
}

TEST(MovingAverage, AveragesElevenRowsForATenthOfASecondAt10ms) {
  const auto t = test::times(21, kStep_s);
  std::vector<double> a(21, 0.0);
  a[10] = 1.1;
  const auto s = centred_moving_average(t, a, 0.1);
  EXPECT_NEAR(s[10], 0.1, kTight);
  EXPECT_NEAR(s[5], 0.1, kTight); // 0.05 s away: still inside
  EXPECT_NEAR(s[4], 0.0, kTight); // 0.06 s away: outside
  EXPECT_NEAR(s[0], 0.0, kTight); // the end row averages itself only
}

TEST(Jerk, LinearRampOf05GivesMaxJerk05AndIntegralEqualToTheChange) {
  const auto t = test::times(201, kStep_s); // 0 .. 2 s
  std::vector<double> a;
  for (const double ts : t) {
    a.push_back(0.5 * ts);
  }
  const JerkSummary j = summarize_jerk(jerk_series(t, a, kDefaultJerkWindow_s));
  EXPECT_NEAR(j.max_abs_mps3, 0.5, 1e-6);
  EXPECT_NEAR(j.integral_abs_mps2, 1.0, 1e-9); // a(2 s) - a(0) = 1.0 m/s^2
}

TEST(Jerk, StepIsSpreadOverTheWindowNotDifferencedRaw) {
  const auto t = test::times(301, kStep_s);
  std::vector<double> a(301, 0.0);
  for (std::size_t i = 150; i < a.size(); ++i) {
    a[i] = 0.5;
  }
  const JerkSeries raw = jerk_series(t, a, 0.0);
  EXPECT_NEAR(summarize_jerk(raw).max_abs_mps3, 50.0, 1e-6); // 0.5 m/s^2 in 10 ms
  const JerkSummary smoothed = summarize_jerk(jerk_series(t, a, 0.1));
  // the moving average turns the step into a ramp over 11 rows (0.11 s)
  EXPECT_NEAR(smoothed.max_abs_mps3, 0.5 / (11 * kStep_s), 1e-6);
  EXPECT_NEAR(smoothed.integral_abs_mps2, 0.5, 1e-9);
  EXPECT_NEAR(summarize_jerk(raw).integral_abs_mps2, 0.5, 1e-9);
}

TEST(Jerk, IntegralIsTheTotalVariationUpAndDown) {
  const auto t = test::times(5, kStep_s);
  const std::vector<double> a = {0.0, 0.2, 0.1, 0.4, 0.4};
  const JerkSeries jerk = jerk_series(t, a, 0.0);
  ASSERT_EQ(jerk.time_s.size(), 4u);
  EXPECT_NEAR(jerk.time_s[0], 0.005, kTight); // interval mid time
  EXPECT_NEAR(jerk.jerk_mps3[1], -10.0, 1e-9);
  const JerkSummary j = summarize_jerk(jerk);
  EXPECT_NEAR(j.integral_abs_mps2, 0.2 + 0.1 + 0.3, 1e-9);
  EXPECT_NEAR(j.max_abs_mps3, 30.0, 1e-9);
  EXPECT_NEAR(j.time_of_max_s, 0.025, kTight);
}

TEST(EmergencyBrakes, CountsApplicationsNotRows) {
  const std::vector<double> t = {0, 1, 2, 3, 4, 5};
  const EmergencyBrakes e = count_emergency_brakes(t, {0, 1, 1, 0, 1, 0});
  EXPECT_EQ(e.count, 2);
  ASSERT_TRUE(e.first_time_s);
  EXPECT_DOUBLE_EQ(*e.first_time_s, 1.0);
  EXPECT_EQ(count_emergency_brakes({0, 1}, {1, 1}).count, 1);
  EXPECT_FALSE(count_emergency_brakes({0, 1}, {0, 0}).first_time_s);
}

// A hand-made run: 1 s standing at 100 m, then constant speed 10 m/s for 2 s,
// stopping at 1799.8 m (the position jumps: only the indices are checked).
TimeSeries hand_made_run() {
  const std::size_t n = 6;
  std::vector<double> time_s = {0, 1, 2, 3, 4, 5};
  std::vector<double> position_m = {100, 100, 110, 120, 1799.8, 1799.8};
  std::vector<double> speed_mps = {0, 0, 10, 10, 0, 0};
  std::vector<double> acceleration_mps2 = {0, 0.8, 0, 0, -1.0, 0};
  std::vector<double> eb(n, 0.0);
  std::vector<double> soc = {0.9, 0.9, 0.89, 0.88, 0.88, 0.88};
  std::vector<double> battery_J = {0, 0, 1e6, 2e6, 1.7e6, 1.7e6};
  std::vector<double> regen_J = {0, 0, 0, 0, 3e5, 3e5};
  std::vector<double> traction_J = {0, 0, 9e5, 1.8e6, 1.8e6, 1.8e6};
  return TimeSeries(
      "hand_made.csv",
      column_names({column::time, column::position, column::speed, column::acceleration,
                    column::emergency_brake, column::battery_soc, column::battery_energy,
                    column::regenerated_energy, column::traction_energy}),
      {time_s, position_m, speed_mps, acceleration_mps2, eb, soc, battery_J, regen_J, traction_J});
}

config::ScenarioVehicle hand_made_vehicle() {
  config::ScenarioVehicle v;
  v.id = "V1";
  v.params.length_m = 10.0;
  v.params.max_speed_mps = 22.0;
  v.destination_station = "B";
  return v;
}

TEST(VehicleMetrics, HandMadeRunGivesTheHandComputedIndices) {
  const LineGeometry line(hand_built_line());
  config::ControllerParams controller;
  controller.max_acceleration_mps2 = 1.0;
  controller.max_deceleration_mps2 = 1.0;
  const auto m = compute_vehicle_metrics(hand_made_run(), hand_made_vehicle(), controller, line,
                                         kDefaultJerkWindow_s);
  ASSERT_TRUE(m.departure_time_s && m.arrival_time_s && m.travel_time_s && m.stopping_error_m);
  EXPECT_DOUBLE_EQ(*m.departure_time_s, 2.0);
  EXPECT_DOUBLE_EQ(*m.arrival_time_s, 4.0);
  EXPECT_DOUBLE_EQ(*m.travel_time_s, 2.0);
  EXPECT_NEAR(*m.stopping_error_m, -0.2, kTight);
  EXPECT_DOUBLE_EQ(m.max_speed_mps, 10.0);
  EXPECT_DOUBLE_EQ(m.max_speed_position_m, 110.0);
  EXPECT_NEAR(m.min_speed_margin_mps, 80.0 / 3.6 - 10.0, kTight);
  EXPECT_DOUBLE_EQ(m.max_acceleration_mps2, 0.8);
  EXPECT_DOUBLE_EQ(m.max_deceleration_mps2, 1.0);
  EXPECT_DOUBLE_EQ(m.max_deceleration_time_s, 4.0);
  EXPECT_EQ(m.emergency.count, 0);
  EXPECT_DOUBLE_EQ(m.energy.battery_drawn_J, 1.7e6);
  EXPECT_DOUBLE_EQ(m.energy.regenerated_J, 3e5);
  EXPECT_DOUBLE_EQ(m.energy.distance_m, 1699.8);
  ASSERT_TRUE(m.energy.battery_drawn_J_per_m);
  EXPECT_NEAR(*m.energy.battery_drawn_J_per_m, 1.7e6 / 1699.8, 1e-9);
}

TEST(VehicleMetrics, MissingColumnIsAnInputErrorNamingTheColumn) {
  const TimeSeries series("short.csv", column_names({column::time, column::speed}),
                          {{0, 1}, {0, 1}});
  const LineGeometry line(hand_built_line());
  try {
    (void)compute_vehicle_metrics(series, hand_made_vehicle(), {}, line, kDefaultJerkWindow_s);
    FAIL() << "expected InputError";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("short.csv: missing column 'position_m'"),
              std::string::npos)
        << e.what();
  }
}

TEST(VehicleMetrics, TimeThatDoesNotIncreaseIsAnInputError) {
  TimeSeries run = hand_made_run();
  std::vector<std::vector<double>> columns;
  for (const auto &name : run.names()) {
    columns.push_back(run.column(name));
  }
  columns[0][3] = columns[0][2];
  const TimeSeries bad("bad_time.csv", run.names(), columns);
  const LineGeometry line(hand_built_line());
  EXPECT_THROW((void)compute_vehicle_metrics(bad, hand_made_vehicle(), {}, line, 0.1), InputError);
}

} // namespace
} // namespace ifom::report
