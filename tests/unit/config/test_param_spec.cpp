// The parameter specs (param_spec.hpp): the doc's tables are the spec's, the cores'
// start-up checks take their bounds from it, a scenario that a VOBC would refuse at
// start-up is refused by ifom_validate, and the two-track expansion alone.
#include "ifom/common/line_pieces.hpp"
#include "ifom/common/param_spec.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/vobc/vobc.hpp"
#include "loader_edit.hpp"
#include "process.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace {

using namespace ifom::config;
using ifom::config::test::Edit;
using ifom::test::kSource;

using ifom::test::read_file;

TEST(ParamSpec, TheDocsTablesAreTheSpecs) {
  const std::string doc = read_file(kSource / "docs/configuration.md");
  for (const char *name : {"vehicle", "multibody", "controller", "supervision", "service",
                           "service_direction", "service_band", "station_weights"}) {
    EXPECT_NE(doc.find(std::string("<!-- generated from the parameter spec: ") + name + " -->"),
              std::string::npos)
        << name;
  }
  EXPECT_EQ(with_generated_tables(doc), doc)
      << "docs/configuration.md differs from the parameter spec: run "
         "build/tools/validate/ifom_param_doc docs/configuration.md";
}

TEST(ParamSpec, EveryKeyOfTheShippedFilesIsInTheSpec) {
  const VehicleParams v = load_vehicle_params(kSource / "data/vehicles/straddle_short.yaml");
  const ControllerParams c = load_controller_params(kSource / "data/controllers/vobc_default.yaml");
  EXPECT_NO_THROW(check_params(v, Core::vobc | Core::plant));
  EXPECT_NO_THROW(check_params(c, Core::vobc));
  EXPECT_GT(c.manoeuvre_speed_difference_mps, 0.0);
  EXPECT_LE(c.manoeuvre_acceleration_mps2, c.max_acceleration_mps2);
  EXPECT_LE(c.manoeuvre_jerk_mps3, c.max_jerk_mps3);
  const ControllerParams cacc =
      load_controller_params(kSource / "data/controllers/vobc_ploeg_cacc.yaml");
  EXPECT_NO_THROW(check_params(cacc, Core::vobc));
  EXPECT_EQ(cacc.follower_law, FollowerLaw::ploeg_cacc);
}

TEST(ParamSpec, ACoreChecksOnlyWhatItReliesOn) {
  VehicleParams v = load_vehicle_params(kSource / "data/vehicles/straddle_short.yaml");
  v.battery_capacity_J = 0.0; // the plant's, not the VOBC's
  EXPECT_NO_THROW(check_params(v, Core::vobc));
  try {
    check_params(v, Core::plant);
    FAIL() << "accepted";
  } catch (const ConfigError &e) {
    EXPECT_EQ(e.field(), "battery_capacity_J.value");
    EXPECT_NE(std::string(e.what()).find("must be > 0, got 0"), std::string::npos) << e.what();
  }
}

TEST(ParamSpec, RelationsAreChecked) {
  ControllerParams c = load_controller_params(kSource / "data/controllers/vobc_default.yaml");
  c.leader_max_deceleration_mps2 = 2.0 * c.max_deceleration_mps2;
  try {
    check_params(c, Core::vobc);
    FAIL() << "accepted";
  } catch (const ConfigError &e) {
    EXPECT_EQ(e.field(), "leader_max_deceleration_mps2.value");
    EXPECT_NE(std::string(e.what()).find("(max_deceleration_mps2)"), std::string::npos) << e.what();
  }
}

// A controller whose comfort deceleration the vehicle's service brake cannot give: the
// VOBC would stop at start-up; ifom_validate refuses it with exit status 2.
TEST(StartupChecks, ValidateRefusesWhatTheVobcWouldRefuse) {
  const auto controller = ifom::config::test::edited_copy(
      kSource / "data/controllers/vobc_default.yaml", {{"max_deceleration_mps2.value", "1.3"}},
      "controller_above_service_brake");
  const auto scenario = ifom::config::test::edited_copy(kSource / "scenarios/one_vehicle.yaml",
                                                        {{"controller", controller.c_str()}},
                                                        "scenario_controller_above_service_brake");
  const Scenario s = load_scenario(scenario); // every file is valid on its own
  try {
    ifom::vobc::check_startup(s, s.vehicles.front());
    FAIL() << "accepted";
  } catch (const ConfigError &e) {
    EXPECT_EQ(e.field(), "service_brake_deceleration_mps2.value");
    EXPECT_NE(std::string(e.what()).find("less than the controller's max_deceleration_mps2 1.3"),
              std::string::npos)
        << e.what();
  }
  const std::string command =
      std::string("\"") + IFOM_VALIDATE_EXE + "\" \"" + scenario.string() + "\" >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::filesystem::remove(scenario);
  std::filesystem::remove(controller);
}

// The expansion alone: a 1000 m UP track with one station, one curve, one gradient, one
// tunnel and one limit, and 200 m loops.
TEST(TwoTrackExpansion, MirrorsTheUpTrackIntoTheCircuit) {
  Line line;
  line.length_m = 1000.0;
  line.tracks.push_back({"MAIN", TrackKind::main, line.length_m, "", 0.0});
  Station a;
  a.id = "A";
  a.name = "Alpha";
  a.stopping_point_m = 300.0;
  a.platform_length_m = 60.0;
  line.stations.push_back(a);
  line.curves.push_back({100.0, 200.0, 300.0, 0.05, 10.0, 1});
  line.gradients.push_back({400.0, 600.0, 0.02});
  line.tunnels.push_back({"T", 700.0, 800.0});
  line.speed_limits.push_back({500.0, 550.0, 10.0});
  const TurningLoops loops{200.0, 40.0, 0.06, 20.0, 7.0};
  ifom::expand_two_track(line, loops);

  const double down_end_m = 2200.0; // 2L + T
  EXPECT_DOUBLE_EQ(line.length_m, 2400.0);
  EXPECT_DOUBLE_EQ(line.tracks.front().length_m, 2400.0);
  ASSERT_EQ(line.pieces.size(), 4U);
  EXPECT_EQ(line.pieces[2].id, "DOWN");
  ASSERT_EQ(line.stations.size(), 2U);
  EXPECT_EQ(line.stations[0].id, "A-up");
  EXPECT_EQ(line.stations[1].id, "A-down");
  EXPECT_EQ(line.stations[1].name, "Alpha (down)");
  EXPECT_DOUBLE_EQ(line.stations[1].stopping_point_m, down_end_m - (300.0 - 60.0));
  ASSERT_EQ(line.curves.size(), 4U); // UP, LOOP-D, DOWN, LOOP-A
  EXPECT_DOUBLE_EQ(line.curves[1].start_m, 1000.0);
  EXPECT_DOUBLE_EQ(line.curves[2].start_m, down_end_m - 200.0);
  EXPECT_EQ(line.curves[2].direction, -1);
  ASSERT_EQ(line.gradients.size(), 2U);
  EXPECT_DOUBLE_EQ(line.gradients[1].slope, -0.02);
  EXPECT_DOUBLE_EQ(line.gradients[1].start_m, down_end_m - 600.0);
  ASSERT_EQ(line.tunnels.size(), 2U);
  EXPECT_EQ(line.tunnels[1].id, "T-down");
  ASSERT_EQ(line.speed_limits.size(), 4U);
  EXPECT_DOUBLE_EQ(line.speed_limits[1].limit_mps, 7.0);
  EXPECT_DOUBLE_EQ(line.speed_limits[3].start_m, down_end_m);
}

} // namespace
