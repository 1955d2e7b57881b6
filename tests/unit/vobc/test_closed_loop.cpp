// Closed loop: the VOBC drives a point-mass vehicle from A to B on the test line, through
// a 150 m radius curve limited to 12 m/s, a 3 % climb and a 4 % descent.
//
// The vehicle model: delta M dv/dt = F_t - F_b - F_e - M g S(centre) - F_rolling, with
// F_rolling = (M g + 4 F_spre + 2 F_wpre) f opposing motion (static at standstill), the
// service brake delayed by its idle time when applied from release, the emergency brake
// delta M a_e after t_free, forward running only. Explicit Euler at 1 ms substeps.
#include "ifom/vobc/vobc.hpp"

#include "vobc_test_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <string>

namespace ifom::vobc {
namespace {

constexpr double kGravity_mps2 = 9.81;
constexpr double kPeriod_s = 0.01;
constexpr int kSubsteps = 10; // 1 ms
constexpr double kDeparture_s = 5.0;
constexpr double kRunLimit_s = 400.0;
constexpr double kSettle_s = 5.0; // dwell this long before the run counts as ended
constexpr double kStopTolerance_m = 0.1;
constexpr double kJerkTolerance_mps3 = 1e-9;

class PointMassVehicle {
public:
  PointMassVehicle(const config::VehicleParams &vehicle, double load_kg,
                   const LineGeometry &geometry, double position_m)
      : vehicle_(vehicle), geometry_(geometry), mass_kg_(vehicle.empty_mass_kg + load_kg),
        position_m_(position_m) {}

  MeasuredState state() const { return {position_m_, speed_mps_, acceleration_mps2_}; }
  // Largest speed above the limit over the vehicle's length seen so far [m/s].
  double max_overspeed_mps() const { return max_overspeed_mps_; }

  void step(const VobcOutput &command, double dt_s) {
    const double h_s = dt_s / kSubsteps;
    const double effective_mass_kg = vehicle_.rotating_mass_factor * mass_kg_;
    const double preload_N =
        vehicle_.guide_wheel_count * vehicle_.guide_wheel_preload_N +
        vehicle_.stabilizing_wheel_count * vehicle_.stabilizing_wheel_preload_N;
    const double rolling_N = (mass_kg_ * kGravity_mps2 + preload_N) * vehicle_.rolling_coefficient;
    for (int i = 0; i < kSubsteps; ++i) {
      brake_requested_s_ = command.brake_force_N > 0.0 ? brake_requested_s_ + h_s : 0.0;
      emergency_requested_s_ = command.emergency_brake ? emergency_requested_s_ + h_s : 0.0;
      double resisting_N = rolling_N;
      if (brake_requested_s_ > vehicle_.service_brake_idle_time_s) {
        resisting_N += command.brake_force_N;
      }
      if (emergency_requested_s_ > vehicle_.emergency_brake_idle_time_s) {
        resisting_N += effective_mass_kg * vehicle_.emergency_brake_deceleration_mps2;
      }
      const double traction_N = command.emergency_brake ? 0.0 : command.traction_force_N;
      const double centre_m = position_m_ - 0.5 * vehicle_.length_m;
      const double driving_N =
          traction_N - mass_kg_ * kGravity_mps2 * geometry_.conditions_at(centre_m).grade;
      double net_N = driving_N - resisting_N;
      if (speed_mps_ <= 0.0 && std::abs(driving_N) <= resisting_N) {
        net_N = 0.0; // static: brakes and rolling hold the vehicle
      }
      acceleration_mps2_ = net_N / effective_mass_kg;
      const double new_speed_mps = std::max(0.0, speed_mps_ + acceleration_mps2_ * h_s);
      acceleration_mps2_ = (new_speed_mps - speed_mps_) / h_s;
      position_m_ += 0.5 * (speed_mps_ + new_speed_mps) * h_s;
      speed_mps_ = new_speed_mps;
      const double limit_mps =
          geometry_.speed_limit_over(position_m_ - vehicle_.length_m, position_m_);
      max_overspeed_mps_ = std::max(max_overspeed_mps_, speed_mps_ - limit_mps);
    }
  }

private:
  config::VehicleParams vehicle_;
  const LineGeometry &geometry_;
  double mass_kg_;
  double position_m_;
  double speed_mps_{};
  double acceleration_mps2_{};
  double brake_requested_s_{};
  double emergency_requested_s_{};
  double max_overspeed_mps_{-1e9};
};

struct RunResult {
  double stop_error_m{};         // front minus stopping point [m]
  double max_demand_jerk_mps3{}; // max |d a_dem / dt| [m/s^3]
  double max_demand_mps2{};      // [m/s^2]
  double min_demand_mps2{};      // [m/s^2]
  double max_overspeed_mps{};    // max (v - limit over length), < 0 means always below [m/s]
  double run_time_s{};           // departure to dwelling [s]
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
  Vobc vobc(controller, vehicle, load_kg, line, curve, kGravity_mps2);
  PointMassVehicle plant(vehicle, load_kg, vobc.geometry(), test::kStationA_m);

  OperationCommand command;
  command.revision = 1;
  command.mode = OperationMode::svom;
  command.profile = c.profile;
  command.destination_station = "B";
  command.departure_time_s = kDeparture_s;

  RunResult result;
  double previous_demand_mps2 = 0.0;
  double dwelling_s = 0.0;
  const int steps = static_cast<int>(kRunLimit_s / kPeriod_s);
  for (int k = 0; k < steps && dwelling_s < kSettle_s; ++k) {
    const double time_s = k * kPeriod_s;
    const VobcOutput out = vobc.update({time_s, plant.state(), command}, kPeriod_s);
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
    plant.step(out, kPeriod_s);
  }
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
            << "] m/s^2, max speed above limit " << r.max_overspeed_mps << " m/s, run time "
            << r.run_time_s << " s\n";
  EXPECT_EQ(r.final_state, VobcState::dwelling);
  EXPECT_LE(std::abs(r.stop_error_m), kStopTolerance_m);
  EXPECT_LE(r.max_overspeed_mps, 0.0);
  EXPECT_FALSE(r.protection_intervened);
  EXPECT_TRUE(r.saw_station_stop);
  EXPECT_LE(r.max_demand_jerk_mps3, controller.max_jerk_mps3 + kJerkTolerance_mps3);
  EXPECT_LE(r.max_demand_mps2, controller.max_acceleration_mps2);
  EXPECT_GE(r.min_demand_mps2, -controller.max_deceleration_mps2);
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
