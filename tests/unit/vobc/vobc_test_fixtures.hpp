// Hand-built line, vehicle and controller parameters for the VOBC unit tests (no data
// files). Plausible values for a short rubber-tyred straddle vehicle.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/vobc/vobc.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ifom::vobc::test {

inline constexpr double kPeriod_s = 0.01;          // the VOBC's (and the lock-step's) period [s]
inline constexpr double kGravity_mps2 = 9.81;      // [m/s^2]
inline constexpr double kAirDensity_kgpm3 = 1.225; // still air at sea level [kg/m^3]
inline constexpr double kTight = 1e-12;            // round-off of hand-made cases
// How far from its target a closed-loop run may stop [m], and how much the vehicle's
// jerk may exceed the controller's. The fixture's controller jerk is the Eq. 12 limit
// itself, and the acceleration also changes with the running resistance within a period
// (the force is held) and when a brake onset falls inside a period: a few 1e-3 m/s^3
// here. The controller file (data/controllers) leaves room for it with 0.6 m/s^3.
inline constexpr double kStopTolerance_m = 0.1;
inline constexpr double kVehicleJerkTolerance_mps3 = 0.01;

// Line speed, and the limits of the 150 m and 400 m radius curves [m/s].
inline constexpr double kLineSpeed_mps = 22.0;
inline constexpr double kTightCurveLimit_mps = 12.0;
inline constexpr double kWideCurveLimit_mps = 17.0;
inline constexpr double kTightCurveLimitStart_m = 580.0;
inline constexpr double kTightCurveLimitEnd_m = 820.0;
inline constexpr double kWideCurveLimitStart_m = 990.0;
inline constexpr double kStationA_m = 100.0;
inline constexpr double kStationB_m = 1500.0;
inline constexpr double kDownhillSlope = -0.04;
inline constexpr double kVerticalCurveRadius_m = 3000.0;

// 2 km of main track: station A at 100 m, a 3 % climb, a 150 m radius curve limited to
// 12 m/s, a 4 % descent with a 400 m radius curve limited to 17 m/s, station B at 1500 m.
// Vertical curves of 3000 m radius: [205, 295], [405, 495], [840, 960], [1140, 1260].
inline config::Line make_line() {
  config::Line line;
  line.id = "test";
  line.main_track_id = "main";
  line.length_m = 2000.0;
  line.line_speed_limit_mps = kLineSpeed_mps;
  line.stations = {{"A", "Alpha", kStationA_m, 60.0, 30.0},
                   {"B", "Bravo", kStationB_m, 60.0, 30.0}};
  line.curves = {{600.0, 800.0, 150.0, 0.08, 20.0, 1}, {1000.0, 1150.0, 400.0, 0.05, 25.0, -1}};
  line.gradients = {{250.0, 450.0, 0.03}, {900.0, 1200.0, kDownhillSlope}};
  line.vertical_curve_radius_m = kVerticalCurveRadius_m;
  line.speed_limits = {{kTightCurveLimitStart_m, kTightCurveLimitEnd_m, kTightCurveLimit_mps},
                       {kWideCurveLimitStart_m, 1160.0, kWideCurveLimit_mps}};
  line.tracks = {{"main", config::TrackKind::main, 2000.0, ""}};
  return line;
}

inline config::VehicleParams make_vehicle() {
  config::VehicleParams v;
  v.type_id = "test";
  v.length_m = 12.0;
  v.empty_mass_kg = 16000.0;
  v.max_payload_kg = 9000.0;
  v.rotating_mass_factor = 1.08;
  v.max_speed_mps = kLineSpeed_mps;
  v.rolling_coefficient = 0.012;
  // 4 guide wheels of 3000 N and 4 stabilizing wheels of 1000 N (Eq. 13: 16 kN of
  // preloads, as 4 x 3000 + 2 x 2000 N before the counts came from the multibody block).
  v.guide_wheel_preload_N = 3000.0;
  v.multibody.guide_wheels_per_bogie_side = 1;
  v.stabilizing_wheel_preload_N = 1000.0;
  v.multibody.stabilizing_wheels_per_bogie_side = 1;
  v.drag_coefficient = 0.9;
  v.frontal_area_m2 = 8.5;
  v.cornering_stiffness_N_per_rad = 960000.0;
  v.bogie_half_wheelbase_m = 0.75;
  v.tunnel_resistance_N_per_kN_per_m = 0.00013;
  v.max_traction_force_N = 45000.0;
  v.max_traction_power_W = 450000.0;
  v.service_brake_deceleration_mps2 = 1.3;
  v.emergency_brake_deceleration_mps2 = 1.5;
  v.service_brake_idle_time_s = 0.3;
  v.emergency_brake_idle_time_s = 1.0;
  v.command_deadline_s = 0.5;
  return v;
}

inline config::ControllerParams make_controller() {
  config::ControllerParams c;
  c.max_acceleration_mps2 = 1.0;
  c.max_deceleration_mps2 = 1.0;
  c.max_jerk_mps3 = 0.75;
  c.speed_gain_per_s = 0.8;
  c.limit_margin_mps = 0.5;
  c.overspeed_eb_margin_mps = 1.0;
  c.stopping_deceleration_mps2 = 0.8;
  c.stop_hold_speed_mps = 0.05;
  c.safety_margin_m = 2.0;
  c.apf_k1_mps2 = 0.5;
  c.apf_k2_mps2 = 1.0;
  c.apf_feedforward_gain = 1.0;
  c.safe_gap_margin_m = 1.5;
  c.spacing_preview_s = 5.0;
  c.leader_max_acceleration_mps2 = 0.8;
  c.leader_max_deceleration_mps2 = 0.8;
  c.standstill_distance_m = 5.0;
  c.time_gap_s = 0.25;
  c.v2v_timeout_s = 0.5;
  c.max_formation_size = 8;
  c.manoeuvre_speed_difference_mps = 3.0;
  c.manoeuvre_acceleration_mps2 = 0.2;
  c.manoeuvre_jerk_mps3 = 0.2;
  return c;
}

// An IFOM order (revision 1) for the member at `position` of formation F1 of `size`.
inline OperationCommand formation_order(config::DrivingProfile profile,
                                        const std::string &destination_station,
                                        std::uint8_t position, std::uint8_t size,
                                        const std::string &vehicle_ahead_id,
                                        const std::string &formation_rear_id = "") {
  OperationCommand command;
  command.revision = 1;
  command.mode = OperationMode::ifom;
  command.profile = profile;
  command.destination_station = destination_station;
  command.formation_id = "F1";
  command.position_in_formation = position;
  command.formation_size = size;
  command.vehicle_ahead_id = vehicle_ahead_id;
  command.formation_rear_id = formation_rear_id;
  return command;
}

// The inputs of a single vehicle: time, own state and the command in force.
inline VobcInputs inputs(double time_s, const MeasuredState &own,
                         const std::optional<OperationCommand> &command) {
  VobcInputs in;
  in.sim_time_s = time_s;
  in.own = own;
  in.command = command;
  return in;
}

// From A to B as a timetable planner would draw it: 0.8 m/s^2 to 15 m/s, 0.6 m/s^2 down
// to 11.5 m/s 20 m before the 12 m/s limit, 11.5 m/s until the rear has cleared it
// (plus 8 m), 0.8 m/s^2 back to 15 m/s, 0.6 m/s^2 to rest 5 m short of B: the creep speed
// and the station braking curve must finish the stop.
inline config::SpeedCurve make_speed_curve() {
  config::SpeedCurve curve;
  curve.source_file = "test";
  curve.time_s = {0.0, 18.75, 34.89, 40.72, 65.07, 69.45, 96.75, 121.75};
  curve.speed_mps = {0.0, 15.0, 15.0, 11.5, 11.5, 15.0, 15.0, 0.0};
  return curve;
}

// A flat straight line of length_m with stations at the given chainages ("S1", "S2", ...).
inline config::Line flat_line(double length_m, const std::vector<double> &stations_m) {
  config::Line line;
  line.id = "flat";
  line.main_track_id = "main";
  line.length_m = length_m;
  line.line_speed_limit_mps = 22.0;
  for (std::size_t i = 0; i < stations_m.size(); ++i) {
    const std::string id = "S" + std::to_string(i + 1);
    line.stations.push_back({id, id, stations_m[i], 60.0, 30.0});
  }
  line.tracks = {{"main", config::TrackKind::main, length_m, ""}};
  return line;
}

} // namespace ifom::vobc::test
