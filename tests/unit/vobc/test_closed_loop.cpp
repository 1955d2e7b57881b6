// Closed loop: the VOBC drives a vehicle from A to B on the test line, through a 150 m
// radius curve limited to 12 m/s, a 3 % climb and a 4 % descent, with vertical curves.
//
// The vehicle model: point_mass_vehicle.hpp. The VOBC's estimate uses the same model:
// what the loop must show is that the demand and the acceleration it produces stay
// within the comfort limits, including the jerk after the report's filter
// (tools/report/README.md) and at the stop itself.
#include "ifom/vobc/vobc.hpp"

#include "point_mass_vehicle.hpp"
#include "vobc_test_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

namespace ifom::vobc {
namespace {

using test::max_filtered_jerk_mps3;
using test::Peak;
using test::PointMassVehicle;

using test::kAirDensity_kgpm3;
using test::kGravity_mps2;
using test::kPeriod_s;
constexpr double kDeparture_s = 5.0;
constexpr double kRunLimit_s = 400.0;
constexpr double kSettle_s = 5.0; // dwell this long before the run counts as ended
using test::kStopTolerance_m;
constexpr double kJerkTolerance_mps3 = 1e-9; // on the demand
using test::kVehicleJerkTolerance_mps3;      // on the vehicle's jerk
// The acceleration the vehicle has just before it comes to rest (FinalStop's floor of
// 0.01 m/s^2 and one period of discretisation) [m/s^2].
constexpr double kMaxStopDeceleration_mps2 = 0.02;

struct RunResult {
  double stop_error_m{};           // front minus stopping point [m]
  double max_demand_jerk_mps3{};   // max |d a_dem / dt| [m/s^3]
  double max_demand_mps2{};        // [m/s^2]
  double min_demand_mps2{};        // [m/s^2]
  double max_overspeed_mps{};      // max (v - limit over length), < 0 means always below [m/s]
  double max_acceleration_mps2{};  // of the vehicle, sampled at the period ends [m/s^2]
  double max_deceleration_mps2{};  // [m/s^2]
  double max_jerk_mps3{};          // of the vehicle, the report's filter [m/s^3]
  double max_jerk_time_s{};        // where [s]
  double stop_deceleration_mps2{}; // in the last period before standstill [m/s^2]
  double run_time_s{};             // departure to dwelling [s]
  bool protection_intervened{false};
  bool saw_station_stop{false};
  VobcState final_state{VobcState::waiting};
};

struct Case {
  config::DrivingProfile profile;
  bool full_load;
  double curve_cruise_extension_s; // later braking: the curve runs past the stopping point [s]
};

std::string case_name(const ::testing::TestParamInfo<Case> &info) {
  return std::string(info.param.profile == config::DrivingProfile::ato ? "Ato" : "SpeedCurve") +
         (info.param.full_load ? "FullLoad" : "Empty") +
         (info.param.curve_cruise_extension_s > 0.0 ? "CurveOverruns" : "");
}

RunResult run_a_to_b(const Case &c) {
  const config::Line line = test::make_line();
  const config::VehicleParams vehicle = test::make_vehicle();
  const config::ControllerParams controller = test::make_controller();
  const double load_kg = c.full_load ? vehicle.max_payload_kg : 0.0;
  config::SpeedCurve curve = test::make_speed_curve();
  const std::size_t last = curve.time_s.size() - 1;
  curve.time_s[last - 1] += c.curve_cruise_extension_s;
  curve.time_s[last] += c.curve_cruise_extension_s;
  const config::Environment environment{kGravity_mps2, kAirDensity_kgpm3, 0.0};
  Vobc vobc(controller, vehicle, load_kg, line, curve, environment);
  PointMassVehicle plant(vehicle, load_kg, environment, vobc.geometry(), test::kStationA_m);

  OperationCommand command;
  command.revision = 1;
  command.mode = OperationMode::svom;
  command.profile = c.profile;
  command.destination_station = "B";
  command.departure_time_s = kDeparture_s;

  RunResult result;
  double previous_demand_mps2 = 0.0;
  std::vector<double> acceleration_mps2; // at every period end
  double dwelling_s = 0.0;
  const int steps = static_cast<int>(kRunLimit_s / kPeriod_s);
  for (int k = 0; k < steps && dwelling_s < kSettle_s; ++k) {
    const double time_s = k * kPeriod_s;
    const VobcOutput out = vobc.update(test::inputs(time_s, plant.state(), command), kPeriod_s);
    result.max_demand_jerk_mps3 =
        std::max(result.max_demand_jerk_mps3,
                 std::abs(out.demanded_acceleration_mps2 - previous_demand_mps2) / kPeriod_s);
    previous_demand_mps2 = out.demanded_acceleration_mps2;
    result.max_demand_mps2 = std::max(result.max_demand_mps2, out.demanded_acceleration_mps2);
    result.min_demand_mps2 = std::min(result.min_demand_mps2, out.demanded_acceleration_mps2);
    result.protection_intervened |= out.source == ControlSource::protection || out.emergency_brake;
    result.saw_station_stop |= out.source == ControlSource::station_stop;
    if (out.state == VobcState::dwelling) {
      if (dwelling_s == 0.0) {
        result.run_time_s = time_s - kDeparture_s;
      }
      dwelling_s += kPeriod_s;
    }
    const double speed_before_mps = plant.state().speed_mps;
    plant.step(out, kPeriod_s);
    const MeasuredState after = plant.state();
    acceleration_mps2.push_back(after.acceleration_mps2);
    result.max_acceleration_mps2 = std::max(result.max_acceleration_mps2, after.acceleration_mps2);
    result.max_deceleration_mps2 = std::max(result.max_deceleration_mps2, -after.acceleration_mps2);
    if (speed_before_mps > 0.0 && after.speed_mps == 0.0) {
      result.stop_deceleration_mps2 = -acceleration_mps2[acceleration_mps2.size() - 2];
    }
  }
  const Peak jerk = max_filtered_jerk_mps3(acceleration_mps2, kPeriod_s);
  result.max_jerk_mps3 = jerk.value;
  result.max_jerk_time_s = (static_cast<double>(jerk.index) + 1.5) * kPeriod_s;
  result.stop_error_m = plant.state().position_m - test::kStationB_m;
  result.max_overspeed_mps = plant.max_overspeed_mps();
  result.final_state = vobc.state();
  EXPECT_EQ(plant.state().speed_mps, 0.0);
  return result;
}

class ClosedLoop : public ::testing::TestWithParam<Case> {};

TEST_P(ClosedLoop, StopsPreciselyWithinLimitsAndComfort) {
  const config::ControllerParams controller = test::make_controller();
  const RunResult r = run_a_to_b(GetParam());
  std::cout << "  stop error " << r.stop_error_m << " m, max demand jerk " << r.max_demand_jerk_mps3
            << " m/s^3, demand [" << r.min_demand_mps2 << ", " << r.max_demand_mps2
            << "] m/s^2, acceleration [" << -r.max_deceleration_mps2 << ", "
            << r.max_acceleration_mps2 << "] m/s^2, max jerk " << r.max_jerk_mps3
            << " m/s^3 at t = " << r.max_jerk_time_s << " s, deceleration at the stop "
            << r.stop_deceleration_mps2 << " m/s^2, max speed above limit " << r.max_overspeed_mps
            << " m/s, run time " << r.run_time_s << " s\n";
  EXPECT_EQ(r.final_state, VobcState::dwelling);
  EXPECT_LE(std::abs(r.stop_error_m), kStopTolerance_m);
  EXPECT_LE(r.max_overspeed_mps, 0.0);
  EXPECT_FALSE(r.protection_intervened);
  EXPECT_TRUE(r.saw_station_stop);
  EXPECT_LE(r.max_demand_jerk_mps3, controller.max_jerk_mps3 + kJerkTolerance_mps3);
  EXPECT_LE(r.max_demand_mps2, controller.max_acceleration_mps2);
  EXPECT_GE(r.min_demand_mps2, -controller.max_deceleration_mps2);
  EXPECT_LE(r.max_acceleration_mps2, controller.max_acceleration_mps2);
  EXPECT_LE(r.max_deceleration_mps2, controller.max_deceleration_mps2);
  EXPECT_LE(r.max_jerk_mps3, controller.max_jerk_mps3 + kVehicleJerkTolerance_mps3);
  EXPECT_LE(std::abs(r.stop_deceleration_mps2), kMaxStopDeceleration_mps2);
}

INSTANTIATE_TEST_SUITE_P(AToB, ClosedLoop,
                         ::testing::Values(Case{config::DrivingProfile::speed_curve, false, 0.0},
                                           Case{config::DrivingProfile::speed_curve, true, 0.0},
                                           Case{config::DrivingProfile::speed_curve, true, 3.0},
                                           Case{config::DrivingProfile::ato, false, 0.0},
                                           Case{config::DrivingProfile::ato, true, 0.0}),
                         case_name);

} // namespace
} // namespace ifom::vobc
