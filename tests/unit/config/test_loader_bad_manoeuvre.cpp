// The controller's manoeuvre parameters (joining and splitting, docs/equations.md): a
// bad value or a missing one is rejected with a ConfigError naming the file, the field
// path and the problem.
#include "ifom/common/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

using namespace ifom::config;
const std::filesystem::path data_dir{IFOM_TEST_DATA_DIR};

void expect_rejected(const char *fixture, const std::string &field, const std::string &message) {
  try {
    (void)load_controller_params(data_dir / fixture);
    FAIL() << fixture << " was accepted";
  } catch (const ConfigError &e) {
    EXPECT_EQ(std::filesystem::path(e.file()).filename().string(), fixture) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(e.file() + ": " + field + ": ", 0), 0U) << e.what();
  }
}

TEST(ManoeuvreParameters, JerkAboveTheControllerJerkIsRejected) {
  expect_rejected("controller_manoeuvre_jerk_above_max.yaml", "manoeuvre_jerk_mps3.value",
                  "must be <= 0.6 (max_jerk_mps3), got 0.8");
}

TEST(ManoeuvreParameters, AMissingSpeedDifferenceIsRejected) {
  expect_rejected("controller_missing_manoeuvre_speed.yaml", "manoeuvre_speed_difference_mps",
                  "missing field");
}

TEST(ManoeuvreParameters, TheDefaultControllerHasThem) {
  const ControllerParams c = load_controller_params(std::filesystem::path(IFOM_SOURCE_DIR) /
                                                    "data/controllers/vobc_default.yaml");
  EXPECT_GT(c.manoeuvre_speed_difference_mps, 0.0);
  EXPECT_LE(c.manoeuvre_acceleration_mps2, c.max_acceleration_mps2);
  EXPECT_LE(c.manoeuvre_jerk_mps3, c.max_jerk_mps3);
}

} // namespace
