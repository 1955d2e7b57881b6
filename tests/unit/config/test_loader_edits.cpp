// Bad configuration files as rows: a good file, the fields set or removed (through
// yaml-cpp, loader_edit.hpp) and the error the loader must give, naming the file, the
// field path and what is wrong. Files that cannot be made by such an edit (malformed
// YAML, CSV, several files at fault) stay fixtures in data/ (test_loader_bad.cpp).
#include "ifom/common/scenario_loader.hpp"
#include "loader_edit.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace ifom::config;
using ifom::config::test::Edit;
using ifom::config::test::kRemove;
using ifom::test::kSource;

struct EditCase {
  const char *name;        // of the test and of the edited copy
  const char *good_file;   // relative to the repository
  std::vector<Edit> edits; // applied in order
  const char *field;       // exact field path of the error
  const char *message;     // text the message must contain
};

void PrintTo(const EditCase &c, std::ostream *os) {
  *os << c.name;
}

// clang-format off
const EditCase edit_cases[] = {
  {"scenario_missing_period", "scenarios/one_vehicle.yaml", {{"period_s", kRemove}}, "period_s", "missing field"},
  {"scenario_zero_period", "scenarios/one_vehicle.yaml", {{"period_s", "0"}}, "period_s", "must be > 0, got 0"},
  {"scenario_duration_not_multiple", "scenarios/one_vehicle.yaml", {{"duration_s", "180.005"}}, "duration_s", "whole multiple of period_s"},
  {"scenario_wrong_type", "scenarios/one_vehicle.yaml", {{"period_s", "fast"}}, "period_s", "expected a number, got the scalar 'fast'"},
  {"scenario_nan_duration", "scenarios/one_vehicle.yaml", {{"duration_s", ".nan"}}, "duration_s", "finite"},
  {"scenario_unknown_key", "scenarios/one_vehicle.yaml", {{"perod_s", "0.01"}}, "perod_s", "unknown field (did you mean 'period_s'?)"},
  {"scenario_negative_seed", "scenarios/one_vehicle.yaml", {{"seed", "-1"}}, "seed", "got -1"},
  {"scenario_negative_load", "scenarios/one_vehicle.yaml", {{"vehicles[0].load_kg", "-100"}}, "vehicles[0].load_kg", "must be >= 0, got -100"},
  {"scenario_load_above_payload", "scenarios/one_vehicle.yaml", {{"vehicles[0].load_kg", "9000"}}, "vehicles[0].load_kg", "must be <= 8000"},
  {"scenario_unknown_start_station", "scenarios/one_vehicle.yaml", {{"vehicles[0].start_station", "Z"}}, "vehicles[0].start_station", "unknown station 'Z'"},
  {"scenario_unknown_destination", "scenarios/one_vehicle.yaml", {{"vehicles[0].destination_station", "E"}}, "vehicles[0].destination_station", "unknown station 'E'"},
  {"scenario_missing_speed_curve", "scenarios/one_vehicle.yaml", {{"vehicles[0].speed_curve", kRemove}}, "vehicles[0].speed_curve", "missing field"},
  {"scenario_unknown_profile", "scenarios/one_vehicle.yaml", {{"vehicles[0].profile", "manual"}}, "vehicles[0].profile", "got 'manual'"},
  {"scenario_missing_environment", "scenarios/one_vehicle.yaml", {{"environment", kRemove}}, "environment", "missing field"},
  {"scenario_formation_duplicate_id", "tests/unit/config/data/scenario_formation_good.yaml", {{"formations[1].id", "F1"}}, "formations[1].id", "duplicate formation id 'F1'"},
  {"scenario_formation_empty_id", "tests/unit/config/data/scenario_formation_good.yaml", {{"formations", "[{id: '', members: [V1, V2, V3]}]"}}, "formations[0].id", "must not be empty"},
  {"scenario_formation_unknown_member", "tests/unit/config/data/scenario_formation_good.yaml", {{"formations", "[{id: F1, members: [V1, V9, V3]}]"}}, "formations[0].members[1]", "unknown vehicle 'V9' (not in vehicles)"},
  {"scenario_formation_member_twice", "tests/unit/config/data/scenario_formation_good.yaml", {{"formations", "[{id: F1, members: [V1, V2, V1]}]"}}, "formations[0].members[2]", "vehicle 'V1' is named twice"},
  {"scenario_formation_member_in_two", "tests/unit/config/data/scenario_formation_good.yaml", {{"formations[1].members[0]", "V2"}}, "formations[1].members[0]", "already a member of formation 'F1'"},
  {"scenario_formation_too_small", "tests/unit/config/data/scenario_formation_good.yaml", {{"formations", "[{id: F1, members: [V1]}]"}}, "formations[0].members", "a formation has 2 to 8 vehicles"},
  {"scenario_formation_too_large", "tests/unit/config/data/scenario_formation_good.yaml", {{"formations", "[{id: F1, members: [V1, V2, V3, V4, V5, V6, V7, V8, V9]}]"}}, "formations[0].members", "got 9"},
  {"scenario_formation_members_not_list", "tests/unit/config/data/scenario_formation_good.yaml", {{"formations", "[{id: F1, members: V1}]"}}, "formations[0].members", "expected a sequence"},
  {"scenario_fault_not_a_process_of_the_run", "scenarios/fault_vobc_crash.yaml", {{"faults[0].process", "vobc.V9"}}, "faults[0].process", "must be ats, oc, or vobc.<id> or plant.<id> of a vehicle of the scenario, got 'vobc.V9'"},
  {"scenario_fault_unknown_vehicle", "scenarios/fault_vobc_crash.yaml", {{"faults[0].process", "vobc.V9"}}, "faults[0].process", "got 'vobc.V9'"},
  {"scenario_fault_twice", "scenarios/fault_vobc_crash.yaml", {{"faults", "[{at_s: 30, process: vobc.V2, kind: crash}, {at_s: 31, process: vobc.V2, kind: hang}]"}}, "faults[1].process", "a second fault of vobc.V2"},
  {"scenario_fault_off_grid", "scenarios/fault_vobc_crash.yaml", {{"faults[0].at_s", "30.005"}}, "faults[0].at_s", "whole multiple of period_s"},
  {"scenario_fault_at_zero", "scenarios/fault_vobc_crash.yaml", {{"faults[0].at_s", "0"}}, "faults[0].at_s", "got 0"},
  {"scenario_fault_after_the_end", "scenarios/fault_vobc_crash.yaml", {{"faults[0].at_s", "50"}}, "faults[0].at_s", "got 50"},
  {"scenario_fault_unknown_kind", "scenarios/fault_vobc_crash.yaml", {{"faults[0].kind", "freeze"}}, "faults[0].kind", "got 'freeze'"},
  {"line_curve_typo_key", "tests/unit/config/data/line_minimal_good.yaml", {{"curves[1].radius_m", kRemove}, {"curves[1].radius", "150"}}, "curves[1].radius", "unknown field (did you mean 'radius_m'?)"},
  {"line_overlapping_curves", "tests/unit/config/data/line_minimal_good.yaml", {{"curves[1].start_m", "350"}}, "curves[1].start_m", "must not overlap"},
  {"line_unsorted_gradients", "tests/unit/config/data/line_minimal_good.yaml", {{"gradients[1].start_m", "0"}}, "gradients[1].start_m", "must be sorted"},
  {"line_limit_outside_line", "tests/unit/config/data/line_minimal_good.yaml", {{"speed_limits[0].end_m", "1200"}}, "speed_limits[0].end_m", "outside the track"},
  {"line_long_transition", "tests/unit/config/data/line_minimal_good.yaml", {{"curves[0].transition_m", "120"}}, "curves[0].transition_m", "at most half the curve"},
  {"line_limit_above_line_speed", "tests/unit/config/data/line_minimal_good.yaml", {{"speed_limits[0].limit_kmh", "90"}}, "speed_limits[0].limit_kmh", "must be <= 80"},
  {"line_unknown_switch", "tests/unit/config/data/line_minimal_good.yaml", {{"side_tracks[0].via_switch", "S9"}}, "side_tracks[0].via_switch", "unknown switch 'S9'"},
  {"line_section_unknown_track", "tests/unit/config/data/line_minimal_good.yaml", {{"sections[2].track", "DEPOT"}}, "sections[2].track", "unknown track 'DEPOT'"},
  {"line_section_gap", "tests/unit/config/data/line_minimal_good.yaml", {{"sections[1].start_m", "550"}}, "sections[1].start_m", "without gaps"},
  {"line_missing_main_track", "tests/unit/config/data/line_minimal_good.yaml", {{"main_track", kRemove}}, "main_track", "missing field"},
  {"line_duplicate_station", "tests/unit/config/data/line_minimal_good.yaml", {{"stations[1].id", "A"}}, "stations[1].id", "duplicate station id 'A'"},
  {"line_station_outside", "tests/unit/config/data/line_minimal_good.yaml", {{"stations[1].stopping_point_m", "1100"}}, "stations[1].stopping_point_m", "outside the line"},
  {"line_bad_direction", "tests/unit/config/data/line_minimal_good.yaml", {{"curves[1].direction", "up"}}, "curves[1].direction", "expected one of left, right, got 'up'"},
  {"line_bad_vertical_curve_radius", "tests/unit/config/data/line_minimal_good.yaml", {{"vertical_curve_radius_m", "0"}}, "vertical_curve_radius_m", "must be > 0, got 0"},
  {"line_missing_vertical_curve_radius", "tests/unit/config/data/line_minimal_good.yaml", {{"vertical_curve_radius_m", kRemove}}, "vertical_curve_radius_m", "missing field"},
  {"line_missing_running_surface", "tests/unit/config/data/line_minimal_good.yaml", {{"running_surface", kRemove}}, "running_surface", "missing field"},
  {"line_surface_psd_outside_class", "tests/unit/config/data/line_minimal_good.yaml", {{"running_surface.psd_at_n0_m3.value", "6.4e-05"}}, "running_surface.psd_at_n0_m3.value", "must lie in ISO 8608 class A, (0, 3.2e-05] m^3, got 6.4e-05"},
  {"line_surface_bad_coherence", "tests/unit/config/data/line_minimal_good.yaml", {{"running_surface.coherence.value", "partial"}}, "running_surface.coherence.value", "expected one of isotropic, one_profile, independent, got 'partial'"},
  {"line_surface_empty_band", "tests/unit/config/data/line_minimal_good.yaml", {{"running_surface.n_max_cpm.value", "0.01"}}, "running_surface.n_max_cpm.value", "must be > n_min_cpm (0.011), got 0.01"},
  {"line_route_unknown_switch", "tests/unit/config/data/line_route_good.yaml", {{"routes[0].switches[0].id", "S9"}}, "routes[0].switches[0].id", "unknown switch 'S9'"},
  {"line_route_missing_throw_time", "tests/unit/config/data/line_route_good.yaml", {{"switches[0].throw_time_s", kRemove}}, "switches[0].throw_time_s", "a line with routes needs every switch's throw time"},
  {"line_route_bad_position", "tests/unit/config/data/line_route_good.yaml", {{"routes[0].switches[0].position", "left"}}, "routes[0].switches[0].position", "expected one of normal, reverse, got 'left'"},
  {"line_route_switch_outside", "tests/unit/config/data/line_route_good.yaml", {{"routes[0].entry_m", "810"}}, "routes[0].switches[0].id", "switch 'S1' [800, 830] lies outside the route's stretch [810, 1000]"},
  {"line_route_exit_before_entry", "tests/unit/config/data/line_route_good.yaml", {{"routes[0].exit_m", "790"}}, "routes[0].exit_m", "got 790"},
  {"line_route_unknown_section", "tests/unit/config/data/line_route_good.yaml", {{"routes[0].sections[0]", "M9"}}, "routes[0].sections[0]", "unknown section 'M9'"},
  {"line_route_duplicate_id", "tests/unit/config/data/line_route_good.yaml", {{"routes[1].id", "S1-MAIN"}}, "routes[1].id", "duplicate route id 'S1-MAIN'"},
  {"line_route_missing_margin", "tests/unit/config/data/line_route_good.yaml", {{"authority_margin_m", kRemove}}, "authority_margin_m", "missing field"},
  {"line_route_unknown_track", "tests/unit/config/data/line_route_good.yaml", {{"routes[1].to_track", "DEPOT"}}, "routes[1].to_track", "unknown track 'DEPOT'"},
  {"line_route_junction_on_one_track", "tests/unit/config/data/line_route_good.yaml", {{"routes[0].join_m", "0"}}, "routes[0].join_m", "only for a route between two tracks"},
  {"line_route_no_reverse_switch", "tests/unit/config/data/line_route_good.yaml", {{"routes[1].switches[0].position", "normal"}}, "routes[1].switches", "needs a switch in reverse that leads to one of them"},
  {"line_route_section_elsewhere", "tests/unit/config/data/line_route_good.yaml", {{"routes[0].sections", "[M2, TB1]"}}, "routes[0].sections[1]", "section 'TB1' is on track 'TB', not on the route's tracks"},
  {"line_two_track_bad_layout", "tests/unit/config/data/line_two_track_good.yaml", {{"layout", "three_track"}}, "layout", "expected one of two_track, got 'three_track'"},
  {"line_two_track_missing_loops", "tests/unit/config/data/line_two_track_good.yaml", {{"turning_loops", kRemove}}, "turning_loops", "missing field"},
  {"line_turning_loops_without_layout", "tests/unit/config/data/line_minimal_good.yaml", {{"turning_loops", "{length_m: 200, limit_kmh: 25, radius_m: 40, superelevation_rad: 0.06, transition_m: 20}"}}, "turning_loops", "only for a line with layout: two_track"},
  {"line_two_track_loop_limit", "tests/unit/config/data/line_two_track_good.yaml", {{"turning_loops.limit_kmh", "90"}}, "turning_loops.limit_kmh", "must be <= 80 (line_speed_limit_kmh), got 90"},
  {"line_two_track_station_outside", "tests/unit/config/data/line_two_track_good.yaml", {{"stations[1].stopping_point_m", "1100"}}, "stations[1].stopping_point_m", "must be <= 1000 (main_track.length_m), got 1100"},
  {"line_two_track_grade_into_loop", "tests/unit/config/data/line_two_track_good.yaml", {{"gradients[0].end_m", "990"}}, "gradients[0].end_m", "the vertical curve at the grade change at 990 m [960, 1020] reaches beyond the UP track [0, 1000] into a turning loop"},
  {"line_two_track_grade_at_start", "tests/unit/config/data/line_two_track_good.yaml", {{"gradients[0].start_m", "0"}}, "gradients[0].start_m", "the vertical curve at the grade change at 0 m [-30, 30] reaches beyond the UP track [0, 1000]"},
  {"line_side_track_section_before_start", "tests/unit/config/data/line_two_track_good.yaml", {{"sections[5].start_m", "0"}}, "sections[5].start_m", "without gaps: expected 520, got 0"},
  {"line_side_track_uncovered_end", "tests/unit/config/data/line_two_track_good.yaml", {{"sections[5].end_m", "700"}}, "sections", "sections on track 'DEPOT' leave [700, 800] uncovered"},
  {"line_stabling_unknown_track", "tests/unit/config/data/line_two_track_good.yaml", {{"stabling_points[0].track", "MAIN"}}, "stabling_points[0].track", "unknown side track 'MAIN'"},
  {"line_stabling_outside", "tests/unit/config/data/line_two_track_good.yaml", {{"stabling_points[1].stopping_point_m", "810"}}, "stabling_points[1].stopping_point_m", "must be in [520, 800], got 810"},
  {"line_stabling_station_id", "tests/unit/config/data/line_two_track_good.yaml", {{"stabling_points[1].id", "B-down"}}, "stabling_points[1].id", "'B-down' is a station id"},
  {"line_stabling_duplicate", "tests/unit/config/data/line_two_track_good.yaml", {{"stabling_points[1].id", "S1"}}, "stabling_points[1].id", "duplicate stabling point id 'S1'"},
  {"vehicle_zero_mass", "data/vehicles/straddle_short.yaml", {{"empty_mass_kg.value", "0"}}, "empty_mass_kg.value", "must be > 0, got 0"},
  {"vehicle_missing_field", "data/vehicles/straddle_short.yaml", {{"empty_mass_kg", kRemove}}, "empty_mass_kg", "missing field"},
  {"vehicle_missing_source", "data/vehicles/straddle_short.yaml", {{"motor_efficiency.source", kRemove}}, "motor_efficiency.source", "missing field"},
  {"vehicle_bad_efficiency", "data/vehicles/straddle_short.yaml", {{"motor_efficiency.value", "1.2"}}, "motor_efficiency.value", "must be in (0, 1], got 1.2"},
  {"vehicle_soc_above_one", "data/vehicles/straddle_short.yaml", {{"battery_initial_soc.value", "1.5"}}, "battery_initial_soc.value", "must be in [0, 1], got 1.5"},
  {"vehicle_flat_value", "data/vehicles/straddle_short.yaml", {{"length_m", "13.5"}}, "length_m", "expected a documented parameter"},
  {"vehicle_emergency_below_service", "data/vehicles/straddle_short.yaml", {{"emergency_brake_deceleration_mps2.value", "1.0"}}, "emergency_brake_deceleration_mps2.value", "must be >= 1.2 (service_brake_deceleration_mps2), got 1"},
  {"vehicle_unknown_key", "data/vehicles/straddle_short.yaml", {{"max_traction_powr_W", "{source: 'estimate: 4 traction motors of 100 kW, constant force up to about 12 m/s, cf. rubber-tyred metro and monorail cars with 4 x 80-130 kW', value: 400000}"}}, "max_traction_powr_W", "did you mean 'max_traction_power_W'?"},
  {"vehicle_infinite_value", "data/vehicles/straddle_short.yaml", {{"rolling_coefficient.value", ".inf"}}, "rolling_coefficient.value", "finite"},
  {"vehicle_multibody_missing", "data/vehicles/straddle_short.yaml", {{"multibody", kRemove}}, "multibody", "missing field"},
  {"vehicle_multibody_heavy_bogies", "data/vehicles/straddle_short.yaml", {{"multibody.bogie_mass_kg.value", "9000"}}, "multibody.bogie_mass_kg.value", "two bogies must weigh less than empty_mass_kg (16000), got 2 x 9000"},
  {"vehicle_multibody_stabilizing_above_guide", "data/vehicles/straddle_short.yaml", {{"multibody.stabilizing_wheel_height_m.value", "-0.2"}}, "multibody.stabilizing_wheel_height_m.value", "must be < guide_wheel_height_m (-0.35), got -0.2"},
  {"vehicle_multibody_negative_stiffness", "data/vehicles/straddle_short.yaml", {{"multibody.secondary_vertical_stiffness_N_per_m.value", "-350000"}}, "multibody.secondary_vertical_stiffness_N_per_m.value", "must be > 0, got -350000"},
  {"vehicle_multibody_unknown_key", "data/vehicles/straddle_short.yaml", {{"multibody.l_fzz_m", "{source: 'estimate: body CG about 1.6 m above the beam top (floor about 1.1 m), 0.8 m above the air springs (paper Eq. 28: l_fz)', value: 0.8}"}}, "multibody.l_fzz_m", "did you mean 'l_fz_m'?"},
  {"vehicle_multibody_guide_above_beam", "data/vehicles/straddle_short.yaml", {{"multibody.guide_wheel_height_m.value", "0.1"}}, "multibody.guide_wheel_height_m.value", "must be < 0, got 0.1"},
  {"controller_stop_decel_above_max", "data/controllers/vobc_default.yaml", {{"stopping_deceleration_mps2.value", "1.3"}}, "stopping_deceleration_mps2.value", "max_deceleration_mps2"},
  {"controller_negative_gain", "data/controllers/vobc_default.yaml", {{"speed_gain_per_s.value", "-0.8"}}, "speed_gain_per_s.value", "must be > 0, got -0.8"},
  {"controller_manoeuvre_jerk_above_max", "data/controllers/vobc_default.yaml", {{"manoeuvre_jerk_mps3.value", "0.8"}}, "manoeuvre_jerk_mps3.value", "must be <= 0.6 (max_jerk_mps3), got 0.8"},
  {"controller_missing_manoeuvre_speed", "data/controllers/vobc_default.yaml", {{"manoeuvre_speed_difference_mps", kRemove}}, "manoeuvre_speed_difference_mps", "missing field"},
  {"controller_leader_deceleration_above_max", "data/controllers/vobc_default.yaml", {{"leader_max_deceleration_mps2.value", "1.1"}}, "leader_max_deceleration_mps2.value", "must be <= 1 (max_deceleration_mps2), got 1.1"},
  {"controller_formation_size_one", "data/controllers/vobc_default.yaml", {{"max_formation_size.value", "1"}}, "max_formation_size.value", "got 1"},
  {"controller_bad_follower_law", "data/controllers/vobc_default.yaml", {{"follower_law", "pid"}}, "follower_law", "got 'pid'"},
  {"controller_cacc_missing_kp", "data/controllers/vobc_ploeg_cacc.yaml", {{"cacc_kp_per_s2", kRemove}}, "cacc_kp_per_s2", "required with follower_law ploeg_cacc"},
  {"controller_cacc_missing_lag", "data/controllers/vobc_ploeg_cacc.yaml", {{"cacc_actuator_lag_s", kRemove}}, "cacc_actuator_lag_s", "required with follower_law ploeg_cacc"},
  {"controller_cacc_negative_kp", "data/controllers/vobc_ploeg_cacc.yaml", {{"cacc_kp_per_s2.value", "-0.2"}}, "cacc_kp_per_s2.value", "must be > 0, got -0.2"},
  {"controller_cacc_kd_unstable", "data/controllers/vobc_ploeg_cacc.yaml", {{"cacc_kd_per_s.value", "0.02"}}, "cacc_kd_per_s.value", "must be > cacc_kp_per_s2 x cacc_actuator_lag_s = 0.02"},
  {"controller_cacc_zero_time_gap", "data/controllers/vobc_ploeg_cacc.yaml", {{"time_gap_s.value", "0"}}, "time_gap_s.value", "must be > 0 with follower_law ploeg_cacc"},
  {"controller_cacc_kd_without_source", "data/controllers/vobc_ploeg_cacc.yaml", {{"cacc_kd_per_s.source", kRemove}}, "cacc_kd_per_s.source", "missing field"},
  {"scenario_vehicle_controller_missing_file", "scenarios/three_vehicle_ifom_cacc.yaml", {{"vehicles[1].controller", "no_such_controller.yaml"}}, "vehicles[1].controller", "no_such_controller.yaml' (resolved to '"},
  {"scenario_vehicle_controller_typo", "scenarios/three_vehicle_ifom_cacc.yaml", {{"vehicles[2].controler", "../data/controllers/vobc_ploeg_cacc.yaml"}}, "vehicles[2].controler", "did you mean 'controller'?"},
  {"scenario_vehicle_controller_not_text", "scenarios/three_vehicle_ifom_cacc.yaml", {{"vehicles[1].controller", "[a, b]"}}, "vehicles[1].controller", "expected"},
  {"supervision_negative_kq", "data/supervision/ats_default.yaml", {{"adjustment_coefficient.value", "-1"}}, "adjustment_coefficient.value", "must be > 0, got -1"},
  {"supervision_missing_source", "data/supervision/ats_default.yaml", {{"ats_cycle_s.source", kRemove}}, "ats_cycle_s.source", "missing field"},
  {"supervision_unknown_key", "data/supervision/ats_default.yaml", {{"hold", "{value: 1, source: x}"}}, "hold", "did you mean 'hold_s'?"},
  {"service_band_gap", "data/service/two_track_morning.yaml", {{"bands[1].start_s", "25300"}}, "bands[1].start_s", "must equal the previous band's end_s 25200 (bands are contiguous and in time order), got 25300"},
  {"service_band_end_before_start", "data/service/two_track_morning.yaml", {{"bands[2].end_s", "30000"}}, "bands[2].end_s", "must be > start_s (30600), got 30000"},
  {"service_duplicate_band", "data/service/two_track_morning.yaml", {{"bands[2].id", "peak"}}, "bands[2].id", "duplicate band id 'peak'"},
  {"service_band_missing_source", "data/service/two_track_morning.yaml", {{"bands[0].source", kRemove}}, "bands[0].source", "missing field"},
  {"service_dwell_min_above_max", "data/service/two_track_morning.yaml", {{"bands[0].up.dwell_min_s.value", "45"}}, "bands[0].up.dwell_max_s.value", "must be >= 45 (dwell_min_s), got 40"},
  {"service_zero_headway", "data/service/two_track_morning.yaml", {{"bands[1].down.headway_s.value", "0"}}, "bands[1].down.headway_s.value", "must be > 0, got 0"},
  {"service_last_before_first", "data/service/two_track_morning.yaml", {{"up.last_departure_s.value", "21000"}}, "up.last_departure_s.value", "must be >= 21600 (first_departure_s), got 21000"},
  {"service_departure_after_bands", "data/service/two_track_morning.yaml", {{"down.last_departure_s.value", "33000"}}, "down.last_departure_s.value", "must lie inside the bands [21600, 32400] s of day, got 33000"},
  {"service_day_start_outside_bands", "data/service/two_track_morning.yaml", {{"day_start_s.value", "20000"}}, "day_start_s.value", "must lie in the bands [21600, 32400) s of day, got 20000"},
  {"service_fractional_doors", "data/service/two_track_morning.yaml", {{"doors_per_vehicle.value", "1.5"}}, "doors_per_vehicle.value", "expected an integer, got the scalar '1.5'"},
  {"service_missing_source", "data/service/two_track_morning.yaml", {{"kc_window_s.source", kRemove}}, "kc_window_s.source", "missing field"},
  {"service_unknown_key", "data/service/two_track_morning.yaml", {{"standing_limit", "{value: 1, source: x}"}}, "standing_limit", "unknown field"},
  {"service_unknown_station", "data/service/two_track_morning.yaml", {{"stations[0].id", "Z-up"}}, "stations[0].id", "unknown station 'Z-up'"},
  {"service_station_twice", "data/service/two_track_morning.yaml", {{"stations[1].id", "A-up"}}, "stations[1].id", "station 'A-up' is named twice"},
  {"service_station_left_out", "data/service/two_track_morning.yaml", {{"stations", "[{id: A-up, arrival_weight: {value: 1, source: x}, alighting_weight: {value: 0, source: x}}]"}}, "stations", "station 'B-up' of"},
  {"service_no_arrivals_down", "data/service/two_track_morning.yaml", {{"stations[4].arrival_weight.value", "0"}, {"stations[5].arrival_weight.value", "0"}, {"stations[6].arrival_weight.value", "0"}}, "stations", "the arrival weights of the down direction sum to 0"},
  {"service_negative_weight", "data/service/two_track_morning.yaml", {{"stations[2].alighting_weight.value", "-1"}}, "stations[2].alighting_weight.value", "must be >= 0, got -1"},
  {"scenario_service_fleet_too_large", "tests/unit/config/data/scenario_two_track_good.yaml", {{"service_plan", "../../../../data/service/two_track_morning.yaml"}}, "service_plan", "the plan puts 5 vehicles in service at the start"},
  {"scenario_service_plan_missing", "scenarios/two_track_day.yaml", {{"service_plan", "../data/service/none.yaml"}}, "service_plan", "file not found"},
  {"scenario_formation_follower_start", "tests/unit/config/data/scenario_formation_good.yaml", {{"vehicles[1].start_station", "B"}}, "vehicles[1].start_station", "must equal the leader's 'A', got 'B'"},
  {"scenario_formation_follower_destination", "tests/unit/config/data/scenario_formation_good.yaml", {{"vehicles[0].destination_station", "C"}}, "vehicles[0].destination_station", "must equal the leader's 'B', got 'C'"},
  {"scenario_formation_follower_departure", "tests/unit/config/data/scenario_formation_good.yaml", {{"vehicles[1].departure_time_s", "5"}}, "vehicles[1].departure_time_s", "must equal the leader's 0, got 5"},
  {"scenario_formation_follower_profile", "tests/unit/config/data/scenario_formation_good.yaml", {{"vehicles[1].profile", "ato"}}, "vehicles[1].profile", "must equal the leader's speed_curve, got ato"},
  {"scenario_formation_follower_speed_curve", "tests/unit/config/data/scenario_formation_good.yaml", {{"vehicles[1].speed_curve", "../../../../data/curves/leader_A_to_B.csv"}}, "vehicles[1].speed_curve", "not allowed for a formation follower"},
  {"scenario_formation_follower_missing_load", "tests/unit/config/data/scenario_formation_good.yaml", {{"vehicles[1].load_kg", kRemove}}, "vehicles[1].load_kg", "missing field"},
  {"scenario_alone_missing_start", "tests/unit/config/data/scenario_formation_good.yaml", {{"vehicles[3].start_station", kRemove}}, "vehicles[3].start_station", "missing field"},
  {"scenario_emergency_stop_after_end", "tests/unit/config/data/scenario_formation_good.yaml", {{"vehicles[2].emergency_stop_at_s", "200"}}, "vehicles[2].emergency_stop_at_s", "must be in [0, 180], got 200"},
  {"scenario_service_without_supervision", "tests/unit/config/data/scenario_formation_good.yaml", {{"vehicles[2].service_until_s", "100"}}, "vehicles[2].service_until_s", "needs the scenario's supervision parameters"},
  {"scenario_service_after_end", "scenarios/circulation.yaml", {{"vehicles[0].service_until_s", "300"}}, "vehicles[0].service_until_s", "must be in [0, 280], got 300"},
  {"scenario_service_of_a_follower", "scenarios/circulation.yaml", {{"vehicles[4].service_until_s", "100"}}, "vehicles[4].service_until_s", "a formation is in service through its leader"},
  {"scenario_emergency_stop_nan", "tests/unit/config/data/scenario_formation_good.yaml", {{"vehicles[2].emergency_stop_at_s", ".nan"}}, "vehicles[2].emergency_stop_at_s", "finite"},
  {"scenario_destination_behind", "scenarios/one_vehicle.yaml", {{"vehicles[0].start_station", "C"}}, "vehicles[0].destination_station", "not ahead"},
  {"scenario_too_fast_curve", "scenarios/one_vehicle.yaml", {{"vehicles[0].speed_curve", "../tests/unit/config/data/curve_too_fast.csv"}}, "vehicles[0].speed_curve", "exceeds the vehicle's max_speed_mps 22"},
  {"scenario_short_curve", "scenarios/one_vehicle.yaml", {{"vehicles[0].speed_curve", "../tests/unit/config/data/curve_too_short.csv"}}, "vehicles[0].speed_curve", "covers 500 m, less than the 1600 m from A to B"},
  {"vehicle_missing_min_curve_radius", "data/vehicles/straddle_short.yaml", {{"min_curve_radius_m", kRemove}}, "min_curve_radius_m", "missing field"},
  {"vehicle_zero_min_curve_radius", "data/vehicles/straddle_short.yaml", {{"min_curve_radius_m.value", "0"}}, "min_curve_radius_m.value", "must be > 0, got 0"},
  {"scenario_missing_line_file", "scenarios/one_vehicle.yaml", {{"line", "no_such_line.yaml"}}, "line", "no_such_line.yaml' (resolved to '"},
};
// clang-format on

// The loader for the kind of file the good file is.
void load_like(const std::filesystem::path &good_file, const std::filesystem::path &file) {
  const std::string folder = good_file.parent_path().filename().string();
  const std::string stem = good_file.filename().string();
  if (folder == "scenarios" || stem.rfind("scenario_", 0) == 0) {
    (void)load_scenario(file);
  } else if (folder == "lines" || stem.rfind("line_", 0) == 0) {
    (void)load_line(file);
  } else if (folder == "vehicles") {
    (void)load_vehicle_params(file);
  } else if (folder == "controllers") {
    (void)load_controller_params(file);
  } else if (folder == "service") {
    (void)load_service_plan(file, load_line(kSource / "data/lines/two_track_line.yaml"));
  } else {
    (void)load_supervision_params(file);
  }
}

class EditedFile : public testing::TestWithParam<EditCase> {};

TEST_P(EditedFile, IsRejectedNamingFileFieldAndProblem) {
  const EditCase &c = GetParam();
  const std::filesystem::path good = kSource / c.good_file;
  ASSERT_NO_THROW(load_like(good, good)) << "the good file " << c.good_file << " is not good";
  const std::filesystem::path file = ifom::config::test::edited_copy(good, c.edits, c.name);
  try {
    load_like(good, file);
    FAIL() << c.name << " was accepted";
  } catch (const ConfigError &e) {
    EXPECT_EQ(std::filesystem::path(e.file()).filename(), file.filename()) << e.what();
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(e.file() + ": " + e.field() + ": ", 0), 0U) << e.what();
  }
  std::filesystem::remove(file);
}

std::string edit_case_name(const testing::TestParamInfo<EditCase> &info) {
  return ifom::config::test::test_name(info.param.name);
}

INSTANTIATE_TEST_SUITE_P(GoodFilePlusEdit, EditedFile, testing::ValuesIn(edit_cases),
                         edit_case_name);

// A cross-file rule: the vehicle file's min_curve_radius_m against the line's curves
// (one_vehicle.yaml's reference line: the tightest curve R 150 m at 900-1100 m).
TEST(VehicleOnLine, ACurveTighterThanTheVehicleMayRunIsRefused) {
  std::vector<std::filesystem::path> files;
  const auto scenario_with_min_radius = [&files](const std::string &radius_m) {
    files.push_back(ifom::config::test::edited_copy(
        kSource / "data/vehicles/straddle_short.yaml",
        {{"min_curve_radius_m", ("{value: " + radius_m + ", source: test}").c_str()}},
        "vehicle_min_radius_" + radius_m));
    files.push_back(ifom::config::test::edited_copy(kSource / "scenarios/one_vehicle.yaml",
                                                    {{"vehicles[0].vehicle", files.back().c_str()}},
                                                    "scenario_min_radius_" + radius_m));
    return files.back();
  };
  try {
    (void)load_scenario(scenario_with_min_radius("160"));
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError &e) {
    EXPECT_EQ(e.field(), "vehicles[0].vehicle") << e.what();
    EXPECT_NE(std::string(e.what()).find("min_curve_radius_m 160 m"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("radius 150 m of the curve at 900-1100 m"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW((void)load_scenario(scenario_with_min_radius("150"))); // the tightest: allowed
  for (const auto &file : files) {
    std::filesystem::remove(file);
  }
}

} // namespace
