// Every bad fixture in data/ is rejected with a ConfigError that names the file at
// fault, the field path and what is wrong.
#include "ifom/common/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

using namespace ifom::config;
const std::filesystem::path data_dir{IFOM_TEST_DATA_DIR};

enum class Kind { scenario, line, vehicle, controller, curve };

struct BadCase {
  const char *fixture;       // file handed to the loader
  Kind kind;                 // which loader
  const char *file_at_fault; // file name the error must name
  const char *field;         // exact field path ("" for file-level errors)
  const char *message;       // text the message must contain
};

void PrintTo(const BadCase &c, std::ostream *os) {
  *os << c.fixture;
}

// clang-format off
const BadCase bad_cases[] = {
  {"scenario_missing_period.yaml", Kind::scenario, "scenario_missing_period.yaml", "period_s", "missing field"},
  {"scenario_zero_period.yaml", Kind::scenario, "scenario_zero_period.yaml", "period_s", "must be > 0, got 0"},
  {"scenario_duration_not_multiple.yaml", Kind::scenario, "scenario_duration_not_multiple.yaml", "duration_s", "whole multiple of period_s"},
  {"scenario_wrong_type.yaml", Kind::scenario, "scenario_wrong_type.yaml", "period_s", "expected a number, got the scalar 'fast'"},
  {"scenario_nan_duration.yaml", Kind::scenario, "scenario_nan_duration.yaml", "duration_s", "finite"},
  {"scenario_unknown_key.yaml", Kind::scenario, "scenario_unknown_key.yaml", "perod_s", "unknown field (did you mean 'period_s'?)"},
  {"scenario_negative_seed.yaml", Kind::scenario, "scenario_negative_seed.yaml", "seed", "got -1"},
  {"scenario_negative_load.yaml", Kind::scenario, "scenario_negative_load.yaml", "vehicles[0].load_kg", "must be >= 0, got -100"},
  {"scenario_load_above_payload.yaml", Kind::scenario, "scenario_load_above_payload.yaml", "vehicles[0].load_kg", "must be <= 8000"},
  {"scenario_unknown_start_station.yaml", Kind::scenario, "scenario_unknown_start_station.yaml", "vehicles[0].start_station", "unknown station 'Z'"},
  {"scenario_unknown_destination.yaml", Kind::scenario, "scenario_unknown_destination.yaml", "vehicles[0].destination_station", "unknown station 'E'"},
  {"scenario_destination_behind.yaml", Kind::scenario, "scenario_destination_behind.yaml", "vehicles[0].destination_station", "not ahead"},
  {"scenario_missing_speed_curve.yaml", Kind::scenario, "scenario_missing_speed_curve.yaml", "vehicles[0].speed_curve", "missing field"},
  {"scenario_unknown_profile.yaml", Kind::scenario, "scenario_unknown_profile.yaml", "vehicles[0].profile", "got 'manual'"},
  {"scenario_malformed.yaml", Kind::scenario, "scenario_malformed.yaml", "", "malformed YAML at line"},
  {"scenario_duplicate_vehicle.yaml", Kind::scenario, "scenario_duplicate_vehicle.yaml", "vehicles[1].id", "duplicate vehicle id 'V1'"},
  {"scenario_missing_environment.yaml", Kind::scenario, "scenario_missing_environment.yaml", "environment", "missing field"},
  {"scenario_non_monotonic_curve.yaml", Kind::scenario, "curve_non_monotonic.csv", "line 4, time_s", "strictly increasing"},
  {"scenario_negative_speed_curve.yaml", Kind::scenario, "curve_negative_speed.csv", "line 4, speed_mps", "must be >= 0, got -0.2"},
  {"scenario_too_fast_curve.yaml", Kind::scenario, "scenario_too_fast_curve.yaml", "vehicles[0].speed_curve", "exceeds the vehicle's max_speed_mps 22"},
  {"scenario_short_curve.yaml", Kind::scenario, "scenario_short_curve.yaml", "vehicles[0].speed_curve", "covers 500 m, less than the 1600 m from A to B"},
  {"scenario_bad_line.yaml", Kind::scenario, "line_zero_radius.yaml", "curves[1].radius_m", "must be > 0, got 0"},
  {"scenario_bad_vehicle.yaml", Kind::scenario, "vehicle_negative_mass.yaml", "empty_mass_kg.value", "must be > 0, got -16000"},
  {"scenario_bad_controller.yaml", Kind::scenario, "controller_missing_source.yaml", "apf_k1_mps2.source", "missing field"},
  {"scenario_missing_line_file.yaml", Kind::scenario, "scenario_missing_line_file.yaml", "line", "file not found: 'no_such_line.yaml'"},
  {"scenario_formation_duplicate_id.yaml", Kind::scenario, "scenario_formation_duplicate_id.yaml", "formations[1].id", "duplicate formation id 'F1'"},
  {"scenario_formation_empty_id.yaml", Kind::scenario, "scenario_formation_empty_id.yaml", "formations[0].id", "must not be empty"},
  {"scenario_formation_unknown_member.yaml", Kind::scenario, "scenario_formation_unknown_member.yaml", "formations[0].members[1]", "unknown vehicle 'V9' (not in vehicles)"},
  {"scenario_parked_with_destination.yaml", Kind::scenario, "scenario_parked_with_destination.yaml", "vehicles[1].destination_station", "not allowed for a parked vehicle"},
  {"scenario_parked_overlap.yaml", Kind::scenario, "scenario_parked_overlap.yaml", "vehicles[1].parked_at_m", "would stand on vehicle 'V1'"},
  {"scenario_parked_before_start.yaml", Kind::scenario, "scenario_parked_before_start.yaml", "vehicles[0].parked_at_m", "must be in [13.5, 6500], got 10"},
  {"scenario_bad_supervision.yaml", Kind::scenario, "supervision_negative_kq.yaml", "adjustment_coefficient.value", "must be > 0"},
  {"scenario_ats_cycle_off_grid.yaml", Kind::scenario, "ats_default.yaml", "ats_cycle_s", "must be a whole multiple of period_s"},
  {"scenario_interlocking_cycle_off_grid.yaml", Kind::scenario, "reference_line.yaml", "interlocking_cycle_s", "must be a whole multiple of period_s"},
  {"scenario_formation_member_twice.yaml", Kind::scenario, "scenario_formation_member_twice.yaml", "formations[0].members[2]", "vehicle 'V1' is named twice"},
  {"scenario_formation_member_in_two.yaml", Kind::scenario, "scenario_formation_member_in_two.yaml", "formations[1].members[0]", "already a member of formation 'F1'"},
  {"scenario_formation_too_small.yaml", Kind::scenario, "scenario_formation_too_small.yaml", "formations[0].members", "a formation has 2 to 8 vehicles"},
  {"scenario_formation_too_large.yaml", Kind::scenario, "scenario_formation_too_large.yaml", "formations[0].members", "got 9"},
  {"scenario_formation_members_not_list.yaml", Kind::scenario, "scenario_formation_members_not_list.yaml", "formations[0].members", "expected a sequence"},
  {"scenario_formation_follower_start.yaml", Kind::scenario, "scenario_formation_follower_start.yaml", "vehicles[1].start_station", "must equal the leader's 'A', got 'B'"},
  {"scenario_formation_follower_destination.yaml", Kind::scenario, "scenario_formation_follower_destination.yaml", "vehicles[2].destination_station", "must equal the leader's 'B', got 'C'"},
  {"scenario_formation_follower_departure.yaml", Kind::scenario, "scenario_formation_follower_departure.yaml", "vehicles[1].departure_time_s", "must equal the leader's 0, got 5"},
  {"scenario_formation_follower_profile.yaml", Kind::scenario, "scenario_formation_follower_profile.yaml", "vehicles[1].profile", "must equal the leader's ato, got speed_curve"},
  {"scenario_formation_follower_speed_curve.yaml", Kind::scenario, "scenario_formation_follower_speed_curve.yaml", "vehicles[1].speed_curve", "not allowed for a formation follower"},
  {"scenario_formation_follower_missing_load.yaml", Kind::scenario, "scenario_formation_follower_missing_load.yaml", "vehicles[1].load_kg", "missing field"},
  {"scenario_formation_before_chainage_0.yaml", Kind::scenario, "scenario_formation_before_chainage_0.yaml", "formations[0].members[5]", "rear at -6 m, before chainage 0"},
  {"scenario_alone_missing_start.yaml", Kind::scenario, "scenario_alone_missing_start.yaml", "vehicles[1].start_station", "missing field"},
  {"scenario_emergency_stop_after_end.yaml", Kind::scenario, "scenario_emergency_stop_after_end.yaml", "vehicles[0].emergency_stop_at_s", "must be in [0, 180], got 200"},
  {"scenario_emergency_stop_nan.yaml", Kind::scenario, "scenario_emergency_stop_nan.yaml", "vehicles[0].emergency_stop_at_s", "finite"},
  {"line_zero_radius.yaml", Kind::line, "line_zero_radius.yaml", "curves[1].radius_m", "must be > 0, got 0"},
  {"line_curve_typo_key.yaml", Kind::line, "line_curve_typo_key.yaml", "curves[1].radius", "unknown field (did you mean 'radius_m'?)"},
  {"line_overlapping_curves.yaml", Kind::line, "line_overlapping_curves.yaml", "curves[1].start_m", "must not overlap"},
  {"line_unsorted_gradients.yaml", Kind::line, "line_unsorted_gradients.yaml", "gradients[1].start_m", "must be sorted"},
  {"line_limit_outside_line.yaml", Kind::line, "line_limit_outside_line.yaml", "speed_limits[0].end_m", "outside the track"},
  {"line_long_transition.yaml", Kind::line, "line_long_transition.yaml", "curves[0].transition_m", "at most half the curve"},
  {"line_limit_above_line_speed.yaml", Kind::line, "line_limit_above_line_speed.yaml", "speed_limits[0].limit_kmh", "must be <= 80"},
  {"line_unknown_switch.yaml", Kind::line, "line_unknown_switch.yaml", "side_tracks[0].via_switch", "unknown switch 'S9'"},
  {"line_section_unknown_track.yaml", Kind::line, "line_section_unknown_track.yaml", "sections[2].track", "unknown track 'DEPOT'"},
  {"line_section_gap.yaml", Kind::line, "line_section_gap.yaml", "sections[1].start_m", "without gaps"},
  {"line_missing_main_track.yaml", Kind::line, "line_missing_main_track.yaml", "main_track", "missing field"},
  {"line_duplicate_station.yaml", Kind::line, "line_duplicate_station.yaml", "stations[1].id", "duplicate station id 'A'"},
  {"line_station_outside.yaml", Kind::line, "line_station_outside.yaml", "stations[1].stopping_point_m", "outside the line"},
  {"line_bad_direction.yaml", Kind::line, "line_bad_direction.yaml", "curves[1].direction", "expected one of left, right, got 'up'"},
  {"line_bad_vertical_curve_radius.yaml", Kind::line, "line_bad_vertical_curve_radius.yaml", "vertical_curve_radius_m", "must be > 0, got 0"},
  {"line_missing_vertical_curve_radius.yaml", Kind::line, "line_missing_vertical_curve_radius.yaml", "vertical_curve_radius_m", "missing field"},
  {"line_missing_running_surface.yaml", Kind::line, "line_missing_running_surface.yaml", "running_surface", "missing field"},
  {"line_surface_psd_outside_class.yaml", Kind::line, "line_surface_psd_outside_class.yaml", "running_surface.psd_at_n0_m3.value", "must lie in ISO 8608 class A, (0, 3.2e-05] m^3, got 6.4e-05"},
  {"line_surface_bad_coherence.yaml", Kind::line, "line_surface_bad_coherence.yaml", "running_surface.coherence.value", "expected one of isotropic, one_profile, independent, got 'partial'"},
  {"line_surface_empty_band.yaml", Kind::line, "line_surface_empty_band.yaml", "running_surface.n_max_cpm.value", "must be > n_min_cpm (0.011), got 0.01"},
  {"scenario_wheel_lines_mismatch.yaml", Kind::scenario, "scenario_wheel_lines_mismatch.yaml", "vehicles[0].vehicle", "its running tyres are 0.46 m apart"},
  {"line_overlapping_vertical_curves.yaml", Kind::line, "line_overlapping_vertical_curves.yaml", "vertical_curve_radius_m", "the vertical curves at the grade changes at 300 m and 340 m overlap"},
  {"line_route_unknown_switch.yaml", Kind::line, "line_route_unknown_switch.yaml", "routes[0].switches[0].id", "unknown switch 'S9'"},
  {"line_route_missing_throw_time.yaml", Kind::line, "line_route_missing_throw_time.yaml", "switches[0].throw_time_s", "a line with routes needs every switch's throw time"},
  {"line_route_bad_position.yaml", Kind::line, "line_route_bad_position.yaml", "routes[0].switches[0].position", "expected one of normal, reverse, got 'left'"},
  {"line_route_switch_outside.yaml", Kind::line, "line_route_switch_outside.yaml", "routes[0].switches[0].id", "switch 'S1' [800, 830] lies outside the route's stretch [810, 1000]"},
  {"line_route_exit_before_entry.yaml", Kind::line, "line_route_exit_before_entry.yaml", "routes[0].exit_m", "got 790"},
  {"line_route_unknown_section.yaml", Kind::line, "line_route_unknown_section.yaml", "routes[0].sections[0]", "unknown section 'M9'"},
  {"line_route_duplicate_id.yaml", Kind::line, "line_route_duplicate_id.yaml", "routes[1].id", "duplicate route id 'S1-MAIN'"},
  {"line_route_missing_margin.yaml", Kind::line, "line_route_missing_margin.yaml", "authority_margin_m", "missing field"},
  {"line_route_unknown_track.yaml", Kind::line, "line_route_unknown_track.yaml", "routes[1].to_track", "unknown track 'DEPOT'"},
  {"line_route_junction_on_one_track.yaml", Kind::line, "line_route_junction_on_one_track.yaml", "routes[0].join_m", "only for a route between two tracks"},
  {"line_route_no_reverse_switch.yaml", Kind::line, "line_route_no_reverse_switch.yaml", "routes[1].switches", "needs a switch in reverse that leads to one of them"},
  {"line_route_section_elsewhere.yaml", Kind::line, "line_route_section_elsewhere.yaml", "routes[0].sections[1]", "section 'TB1' is on track 'TB', not on the route's tracks"},
  {"line_two_track_bad_layout.yaml", Kind::line, "line_two_track_bad_layout.yaml", "layout", "expected one of two_track, got 'three_track'"},
  {"line_two_track_missing_loops.yaml", Kind::line, "line_two_track_missing_loops.yaml", "turning_loops", "missing field"},
  {"line_turning_loops_without_layout.yaml", Kind::line, "line_turning_loops_without_layout.yaml", "turning_loops", "only for a line with layout: two_track"},
  {"line_two_track_loop_limit.yaml", Kind::line, "line_two_track_loop_limit.yaml", "turning_loops.limit_kmh", "must be <= 80 (line_speed_limit_kmh), got 90"},
  {"line_two_track_station_outside.yaml", Kind::line, "line_two_track_station_outside.yaml", "stations[1].stopping_point_m", "must be <= 1000 (main_track.length_m), got 1100"},
  {"line_two_track_grade_into_loop.yaml", Kind::line, "line_two_track_grade_into_loop.yaml", "gradients[0].end_m", "the vertical curve at the grade change at 990 m [960, 1020] reaches beyond the UP track [0, 1000] into a turning loop"},
  {"line_two_track_grade_at_start.yaml", Kind::line, "line_two_track_grade_at_start.yaml", "gradients[0].start_m", "the vertical curve at the grade change at 0 m [-30, 30] reaches beyond the UP track [0, 1000]"},
  {"line_side_track_section_before_start.yaml", Kind::line, "line_side_track_section_before_start.yaml", "sections[5].start_m", "without gaps: expected 520, got 0"},
  {"line_side_track_uncovered_end.yaml", Kind::line, "line_side_track_uncovered_end.yaml", "sections", "sections on track 'DEPOT' leave [700, 800] uncovered"},
  {"line_stabling_unknown_track.yaml", Kind::line, "line_stabling_unknown_track.yaml", "stabling_points[0].track", "unknown side track 'MAIN'"},
  {"line_stabling_outside.yaml", Kind::line, "line_stabling_outside.yaml", "stabling_points[1].stopping_point_m", "must be in [520, 800], got 810"},
  {"line_stabling_station_id.yaml", Kind::line, "line_stabling_station_id.yaml", "stabling_points[1].id", "'B-down' is a station id"},
  {"line_stabling_duplicate.yaml", Kind::line, "line_stabling_duplicate.yaml", "stabling_points[1].id", "duplicate stabling point id 'S1'"},
  {"scenario_parked_at_unknown.yaml", Kind::scenario, "scenario_parked_at_unknown.yaml", "vehicles[1].parked_at", "unknown stabling point 'S9'"},
  {"scenario_parked_at_and_m.yaml", Kind::scenario, "scenario_parked_at_and_m.yaml", "vehicles[1].parked_at_m", "not allowed together with parked_at"},
  {"scenario_parked_at_overlap.yaml", Kind::scenario, "scenario_parked_at_overlap.yaml", "vehicles[2].parked_at", "vehicle 'P2' would stand on vehicle 'P1' (776.5 to 790 m on DEPOT)"},
  {"scenario_parked_at_with_start.yaml", Kind::scenario, "scenario_parked_at_with_start.yaml", "vehicles[1].start_station", "not allowed for a parked vehicle (parked_at)"},
  {"vehicle_negative_mass.yaml", Kind::vehicle, "vehicle_negative_mass.yaml", "empty_mass_kg.value", "must be > 0, got -16000"},
  {"vehicle_zero_mass.yaml", Kind::vehicle, "vehicle_zero_mass.yaml", "empty_mass_kg.value", "must be > 0, got 0"},
  {"vehicle_missing_field.yaml", Kind::vehicle, "vehicle_missing_field.yaml", "empty_mass_kg", "missing field"},
  {"vehicle_missing_source.yaml", Kind::vehicle, "vehicle_missing_source.yaml", "motor_efficiency.source", "missing field"},
  {"vehicle_bad_efficiency.yaml", Kind::vehicle, "vehicle_bad_efficiency.yaml", "motor_efficiency.value", "must be in (0, 1], got 1.2"},
  {"vehicle_soc_above_one.yaml", Kind::vehicle, "vehicle_soc_above_one.yaml", "battery_initial_soc.value", "must be in [0, 1], got 1.5"},
  {"vehicle_flat_value.yaml", Kind::vehicle, "vehicle_flat_value.yaml", "length_m", "expected a documented parameter"},
  {"vehicle_emergency_below_service.yaml", Kind::vehicle, "vehicle_emergency_below_service.yaml", "emergency_brake_deceleration_mps2.value", "service_brake_deceleration_mps2"},
  {"vehicle_unknown_key.yaml", Kind::vehicle, "vehicle_unknown_key.yaml", "max_traction_powr_W", "did you mean 'max_traction_power_W'?"},
  {"vehicle_infinite_value.yaml", Kind::vehicle, "vehicle_infinite_value.yaml", "rolling_coefficient.value", "finite"},
  {"vehicle_multibody_missing.yaml", Kind::vehicle, "vehicle_multibody_missing.yaml", "multibody", "missing field"},
  {"vehicle_multibody_heavy_bogies.yaml", Kind::vehicle, "vehicle_multibody_heavy_bogies.yaml", "multibody.bogie_mass_kg.value", "two bogies must weigh less than empty_mass_kg (16000), got 2 x 9000"},
  {"vehicle_multibody_stabilizing_above_guide.yaml", Kind::vehicle, "vehicle_multibody_stabilizing_above_guide.yaml", "multibody.stabilizing_wheel_height_m.value", "must be < guide_wheel_height_m (-0.35), got -0.2"},
  {"vehicle_multibody_negative_stiffness.yaml", Kind::vehicle, "vehicle_multibody_negative_stiffness.yaml", "multibody.secondary_vertical_stiffness_N_per_m.value", "must be > 0, got -350000"},
  {"vehicle_multibody_unknown_key.yaml", Kind::vehicle, "vehicle_multibody_unknown_key.yaml", "multibody.l_fzz_m", "did you mean 'l_fz_m'?"},
  {"vehicle_multibody_guide_above_beam.yaml", Kind::vehicle, "vehicle_multibody_guide_above_beam.yaml", "multibody.guide_wheel_height_m.value", "must be < 0, got 0.1"},
  {"controller_missing_source.yaml", Kind::controller, "controller_missing_source.yaml", "apf_k1_mps2.source", "missing field"},
  {"controller_stop_decel_above_max.yaml", Kind::controller, "controller_stop_decel_above_max.yaml", "stopping_deceleration_mps2.value", "max_deceleration_mps2"},
  {"controller_negative_gain.yaml", Kind::controller, "controller_negative_gain.yaml", "speed_gain_per_s.value", "must be > 0, got -0.8"},
  {"curve_non_monotonic.csv", Kind::curve, "curve_non_monotonic.csv", "line 4, time_s", "1 after 1"},
  {"curve_negative_speed.csv", Kind::curve, "curve_negative_speed.csv", "line 4, speed_mps", "must be >= 0"},
  {"curve_bad_header.csv", Kind::curve, "curve_bad_header.csv", "line 1", "expected the header 'time_s,speed_mps'"},
  {"curve_not_number.csv", Kind::curve, "curve_not_number.csv", "line 3, speed_mps", "expected a number, got 'fast'"},
};
// clang-format on

void load(Kind kind, const std::filesystem::path &file) {
  switch (kind) {
  case Kind::scenario:
    (void)load_scenario(file);
    break;
  case Kind::line:
    (void)load_line(file);
    break;
  case Kind::vehicle:
    (void)load_vehicle_params(file);
    break;
  case Kind::controller:
    (void)load_controller_params(file);
    break;
  case Kind::curve:
    (void)load_speed_curve(file);
    break;
  }
}

class BadFixture : public testing::TestWithParam<BadCase> {};

TEST_P(BadFixture, IsRejectedNamingFileFieldAndProblem) {
  const BadCase &c = GetParam();
  try {
    load(c.kind, data_dir / c.fixture);
    FAIL() << c.fixture << " was accepted";
  } catch (const ConfigError &e) {
    EXPECT_EQ(std::filesystem::path(e.file()).filename().string(), c.file_at_fault) << e.what();
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    const std::string prefix =
        e.file() + ": " + (e.field().empty() ? std::string{} : e.field() + ": ");
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0U) << e.what();
  }
}

std::string case_name(const testing::TestParamInfo<BadCase> &info) {
  std::string name = info.param.fixture;
  for (char &ch : name) {
    ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(AllFixtures, BadFixture, testing::ValuesIn(bad_cases), case_name);

TEST(BadFixtures, MinimalGoodLineIsAccepted) {
  EXPECT_NO_THROW((void)load_line(data_dir / "line_minimal_good.yaml"));
}

TEST(BadFixtures, MalformedYamlReportsLineAndColumn) {
  try {
    (void)load_scenario(data_dir / "scenario_malformed.yaml");
    FAIL() << "accepted";
  } catch (const ConfigError &e) {
    EXPECT_NE(std::string(e.what()).find(", column "), std::string::npos) << e.what();
  }
}

TEST(BadFixtures, RouteLineIsAcceptedWithItsRoutes) {
  const Line line = load_line(data_dir / "line_route_good.yaml");
  EXPECT_DOUBLE_EQ(line.switches[0].throw_time_s, 15.0);
  EXPECT_DOUBLE_EQ(line.authority_margin_m, 5.0);
  ASSERT_EQ(line.routes.size(), 2u);
  const Route &main = line.routes[0];
  EXPECT_EQ(main.id, "S1-MAIN");
  EXPECT_EQ(main.to_track, "MAIN");
  ASSERT_EQ(main.switches.size(), 1u);
  EXPECT_FALSE(main.switches[0].reverse);
  EXPECT_DOUBLE_EQ(main.leave_m, 800.0); // one track: the junction is the entry
  EXPECT_DOUBLE_EQ(main.exit_m, 1000.0);
  const Route &turnback = line.routes[1];
  EXPECT_EQ(turnback.to_track, "TB");
  EXPECT_TRUE(turnback.switches[0].reverse);
  EXPECT_DOUBLE_EQ(turnback.leave_m, 830.0);
  EXPECT_DOUBLE_EQ(turnback.join_m, 0.0);
  EXPECT_EQ(turnback.sections, (std::vector<std::string>{"M2", "TB1"}));
}

} // namespace
