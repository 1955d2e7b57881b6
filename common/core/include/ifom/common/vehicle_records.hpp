// The columns of a vehicle's recording <run>/vehicles/<id>.csv, one row per control step
// (docs/configuration.md), written by the plant's recorder and read by the report:
// defined here once.
#pragma once

#include <string_view>
#include <vector>

namespace ifom::records {

// The columns that programs other than the recorder look up by name.
namespace column {
inline constexpr std::string_view step = "step";
inline constexpr std::string_view time = "time_s";
inline constexpr std::string_view position = "position_m";
inline constexpr std::string_view speed = "speed_mps";
inline constexpr std::string_view acceleration = "acceleration_mps2";
inline constexpr std::string_view emergency_brake = "emergency_brake";
inline constexpr std::string_view grade = "grade"; // under the vehicle, rise/run, + uphill
inline constexpr std::string_view battery_soc = "battery_soc";
inline constexpr std::string_view battery_energy = "battery_energy_J";
inline constexpr std::string_view regenerated_energy = "regenerated_energy_J";
inline constexpr std::string_view traction_energy = "traction_energy_J";
inline constexpr std::string_view overturning = "overturning_coefficient";
inline constexpr std::string_view body_lateral_acceleration = "body_lateral_acceleration_mps2";
inline constexpr std::string_view body_vertical_acceleration = "body_vertical_acceleration_mps2";
inline constexpr std::string_view lap = "lap"; // times the front passed a circuit's chainage 0
// Empty + passengers [kg]: only in runs with a service plan (the ATS changes the loads at
// its stops), after lap, the last column; every other run has the columns below alone.
inline constexpr std::string_view mass = "mass_kg";
} // namespace column

// <run>/vehicles/<id>.fail_safe.csv, written by the plant only when its VOBC failed
// (docs/design.md, "Faults"), one row: from which step it had no command, from which
// step it applied the emergency brake of its own (steps and simulated seconds).
inline const std::vector<std::string_view> kFailSafeColumns{"vehicle_id",
                                                            "failed_process",
                                                            "commands_lost_from_step",
                                                            "commands_lost_from_s",
                                                            "emergency_brake_from_step",
                                                            "emergency_brake_from_s"};
inline constexpr std::string_view kFailSafeSuffix = ".fail_safe.csv";

inline const std::vector<std::string_view> kVehicleColumns{column::step,
                                                           column::time,
                                                           column::position,
                                                           column::speed,
                                                           column::acceleration,
                                                           "traction_force_N",
                                                           "brake_force_N",
                                                           column::emergency_brake,
                                                           "rolling_N",
                                                           "air_N",
                                                           "grade_N",
                                                           "curve_running_N",
                                                           "curve_horizontal_N",
                                                           "tunnel_N",
                                                           "resistance_total_N",
                                                           column::grade,
                                                           "curve_radius_m",
                                                           "superelevation_rad",
                                                           "in_tunnel",
                                                           column::battery_soc,
                                                           column::battery_energy,
                                                           column::regenerated_energy,
                                                           column::traction_energy,
                                                           "cmd_traction_N",
                                                           "cmd_brake_N",
                                                           "cmd_emergency",
                                                           "cmd_source",
                                                           "cmd_demanded_acceleration_mps2",
                                                           "cmd_target_speed_mps",
                                                           "cmd_speed_limit_mps",
                                                           "cmd_distance_to_stop_m",
                                                           "wheel_load_left_N",
                                                           "wheel_load_right_N",
                                                           column::overturning,
                                                           "overturning_front",
                                                           "overturning_rear",
                                                           column::body_lateral_acceleration,
                                                           column::body_vertical_acceleration,
                                                           "body_roll_rad",
                                                           "track_index",
                                                           column::lap};

} // namespace ifom::records
