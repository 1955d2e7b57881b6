// The columns of a vehicle's recording <run>/vehicles/<id>.csv, one row per control step
// (docs/configuration.md), written by the plant's recorder and read by the report:
// defined here once.
#pragma once

#include <string_view>
#include <vector>

namespace ifom::records {

inline const std::vector<std::string_view> kVehicleColumns{"step",
                                                           "time_s",
                                                           "position_m",
                                                           "speed_mps",
                                                           "acceleration_mps2",
                                                           "traction_force_N",
                                                           "brake_force_N",
                                                           "emergency_brake",
                                                           "rolling_N",
                                                           "air_N",
                                                           "grade_N",
                                                           "curve_running_N",
                                                           "curve_horizontal_N",
                                                           "tunnel_N",
                                                           "resistance_total_N",
                                                           "grade",
                                                           "curve_radius_m",
                                                           "superelevation_rad",
                                                           "in_tunnel",
                                                           "battery_soc",
                                                           "battery_energy_J",
                                                           "regenerated_energy_J",
                                                           "traction_energy_J",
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
                                                           "overturning_coefficient",
                                                           "overturning_front",
                                                           "overturning_rear",
                                                           "body_lateral_acceleration_mps2",
                                                           "body_vertical_acceleration_mps2",
                                                           "body_roll_rad",
                                                           "track_index",
                                                           "lap"};

} // namespace ifom::records
