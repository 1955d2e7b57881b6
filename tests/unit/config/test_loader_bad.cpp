// The bad fixtures in data/ that no edit of a good file can make (test_loader_edits.cpp
// has those): malformed YAML, CSV files, and scenarios naming a bad file. Each is
// rejected with a ConfigError that names the file at fault, the field path and what is
// wrong.
#include "ifom/common/scenario_loader.hpp"
#include "loader_edit.hpp"
#include "test_data.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

using namespace ifom::config;
using ifom::config::test::kDataDir;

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
  {"scenario_malformed.yaml", Kind::scenario, "scenario_malformed.yaml", "", "malformed YAML at line"},
  {"scenario_duplicate_vehicle.yaml", Kind::scenario, "scenario_duplicate_vehicle.yaml", "vehicles[1].id", "duplicate vehicle id 'V1'"},
  {"scenario_non_monotonic_curve.yaml", Kind::scenario, "curve_non_monotonic.csv", "line 4, time_s", "strictly increasing"},
  {"scenario_negative_speed_curve.yaml", Kind::scenario, "curve_negative_speed.csv", "line 4, speed_mps", "must be >= 0, got -0.2"},
  {"scenario_bad_line.yaml", Kind::scenario, "line_zero_radius.yaml", "curves[1].radius_m", "must be > 0, got 0"},
  {"scenario_bad_vehicle.yaml", Kind::scenario, "vehicle_negative_mass.yaml", "empty_mass_kg.value", "must be > 0, got -16000"},
  {"scenario_bad_controller.yaml", Kind::scenario, "controller_missing_source.yaml", "apf_k1_mps2.source", "missing field"},
  {"scenario_parked_with_destination.yaml", Kind::scenario, "scenario_parked_with_destination.yaml", "vehicles[1].destination_station", "not allowed for a parked vehicle"},
  {"scenario_parked_overlap.yaml", Kind::scenario, "scenario_parked_overlap.yaml", "vehicles[1].parked_at_m", "would stand on vehicle 'V1'"},
  {"scenario_parked_before_start.yaml", Kind::scenario, "scenario_parked_before_start.yaml", "vehicles[0].parked_at_m", "must be in [13.5, 6500], got 10"},
  {"scenario_bad_supervision.yaml", Kind::scenario, "supervision_negative_kq.yaml", "adjustment_coefficient.value", "must be > 0"},
  {"scenario_ats_cycle_off_grid.yaml", Kind::scenario, "ats_default.yaml", "ats_cycle_s", "must be a whole multiple of period_s"},
  {"scenario_interlocking_cycle_off_grid.yaml", Kind::scenario, "reference_line.yaml", "interlocking_cycle_s", "must be a whole multiple of period_s"},
  {"scenario_formation_before_chainage_0.yaml", Kind::scenario, "scenario_formation_before_chainage_0.yaml", "formations[0].members[5]", "rear at -6 m, before chainage 0"},
  {"line_zero_radius.yaml", Kind::line, "line_zero_radius.yaml", "curves[1].radius_m", "must be > 0, got 0"},
  {"scenario_wheel_lines_mismatch.yaml", Kind::scenario, "scenario_wheel_lines_mismatch.yaml", "vehicles[0].vehicle", "its running tyres are 0.46 m apart"},
  {"line_overlapping_vertical_curves.yaml", Kind::line, "line_overlapping_vertical_curves.yaml", "vertical_curve_radius_m", "the vertical curves at the grade changes at 300 m and 340 m overlap"},
  {"scenario_parked_at_unknown.yaml", Kind::scenario, "scenario_parked_at_unknown.yaml", "vehicles[1].parked_at", "unknown stabling point 'S9'"},
  {"scenario_parked_at_and_m.yaml", Kind::scenario, "scenario_parked_at_and_m.yaml", "vehicles[1].parked_at_m", "not allowed together with parked_at"},
  {"scenario_parked_at_overlap.yaml", Kind::scenario, "scenario_parked_at_overlap.yaml", "vehicles[2].parked_at", "vehicle 'P2' would stand on vehicle 'P1' (776.5 to 790 m on DEPOT)"},
  {"scenario_parked_at_with_start.yaml", Kind::scenario, "scenario_parked_at_with_start.yaml", "vehicles[1].start_station", "not allowed for a parked vehicle (parked_at)"},
  {"vehicle_negative_mass.yaml", Kind::vehicle, "vehicle_negative_mass.yaml", "empty_mass_kg.value", "must be > 0, got -16000"},
  {"controller_missing_source.yaml", Kind::controller, "controller_missing_source.yaml", "apf_k1_mps2.source", "missing field"},
  {"curve_non_monotonic.csv", Kind::curve, "curve_non_monotonic.csv", "line 4, time_s", "1 after 1"},
  {"curve_negative_speed.csv", Kind::curve, "curve_negative_speed.csv", "line 4, speed_mps", "must be >= 0"},
  {"curve_bad_header.csv", Kind::curve, "curve_bad_header.csv", "line 1", "expected the header 'time_s,speed_mps'"},
  {"curve_not_number.csv", Kind::curve, "curve_not_number.csv", "line 3, speed_mps", "expected a number, got 'fast'"},
};
// clang-format on

void load_as(Kind kind, const std::filesystem::path &file) {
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
    load_as(c.kind, kDataDir / c.fixture);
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

std::string bad_case_name(const testing::TestParamInfo<BadCase> &info) {
  return ifom::config::test::test_name(info.param.fixture);
}

INSTANTIATE_TEST_SUITE_P(AllFixtures, BadFixture, testing::ValuesIn(bad_cases), bad_case_name);

TEST(BadFixtures, MinimalGoodLineIsAccepted) {
  EXPECT_NO_THROW((void)load_line(kDataDir / "line_minimal_good.yaml"));
}

TEST(BadFixtures, MalformedYamlReportsLineAndColumn) {
  try {
    (void)load_scenario(kDataDir / "scenario_malformed.yaml");
    FAIL() << "accepted";
  } catch (const ConfigError &e) {
    EXPECT_NE(std::string(e.what()).find(", column "), std::string::npos) << e.what();
  }
}

TEST(BadFixtures, RouteLineIsAcceptedWithItsRoutes) {
  const Line line = load_line(kDataDir / "line_route_good.yaml");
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
