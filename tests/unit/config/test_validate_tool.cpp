// ifom_validate's exit codes: 0 valid, 2 invalid, 64 wrong usage.
#include "source_dir.hpp"
#include "test_data.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

int run_validate(const std::string &arguments) {
  const std::string command =
      std::string("\"") + IFOM_VALIDATE_EXE + "\" " + arguments + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

using ifom::config::test::kDataDir;
using ifom::test::kSource;

TEST(ValidateTool, GoodScenarioExitsZero) {
  EXPECT_EQ(run_validate(kSource.string() + "/scenarios/one_vehicle.yaml"), 0);
}

TEST(ValidateTool, BadScenarioExitsTwo) {
  EXPECT_EQ(run_validate(kDataDir.string() + "/scenario_negative_load.yaml"), 2);
  EXPECT_EQ(run_validate(kDataDir.string() + "/scenario_malformed.yaml"), 2);
  EXPECT_EQ(run_validate(kDataDir.string() + "/does_not_exist.yaml"), 2);
}

TEST(ValidateTool, ErrorMessageNamesFileFieldAndProblem) {
  const auto err_file = std::filesystem::temp_directory_path() /
                        ("ifom_validate_err_" + std::to_string(::getpid()) + ".txt");
  const std::string command = std::string("\"") + IFOM_VALIDATE_EXE + "\" " + kDataDir.string() +
                              "/scenario_negative_load.yaml >/dev/null 2>\"" + err_file.string() +
                              "\"";
  (void)std::system(command.c_str());
  std::ifstream in(err_file);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(err_file);
  EXPECT_EQ(text.str(), "error: " + kDataDir.string() +
                            "/scenario_negative_load.yaml: vehicles[0].load_kg: must be >= 0, "
                            "got -100\n");
}

TEST(ValidateTool, RecordingsLargerThanTheFreeDiskSpaceNeedTheFlag) {
  // Eight vehicles for a day at 0.1 ms: 8.64e8 steps, up to 7 TB of recordings.
  const auto file = std::filesystem::temp_directory_path() /
                    ("ifom_validate_large_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ifstream in(kSource.string() + "/scenarios/eight_vehicle_ifom.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    const auto replace = [&yaml](const std::string &from, const std::string &to) {
      const auto at = yaml.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      yaml.replace(at, from.size(), to);
    };
    replace("period_s: 0.01", "period_s: 0.0001");
    replace("duration_s: 140", "duration_s: 86400");
    std::size_t at = 0;
    while ((at = yaml.find("../data/", at)) != std::string::npos) {
      yaml.replace(at, 2, kSource.string());
    }
    std::ofstream(file) << yaml;
  }
  const std::string out_dir = std::filesystem::temp_directory_path().string() + "/ifom_run";
  EXPECT_EQ(run_validate(file.string()), 0); // no output folder: not checked
  EXPECT_EQ(run_validate("--output-dir " + out_dir + " " + file.string()), 2);
  EXPECT_EQ(run_validate("--output-dir " + out_dir + " --allow-large-recordings " + file.string()),
            0);
  std::filesystem::remove(file);
  EXPECT_EQ(run_validate("--output-dir " + out_dir + " " + kSource.string() +
                         "/scenarios/one_vehicle.yaml"),
            0);
  EXPECT_EQ(
      run_validate("--allow-large-recordings " + kSource.string() + "/scenarios/one_vehicle.yaml"),
      64);
}

// What the OC would refuse at start-up (oc::check_startup) is refused before a run: 130
// parked vehicles, more than a radar neighbour set holds.
TEST(ValidateTool, WhatTheOcWouldRefuseAtStartUpExitsTwo) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("ifom_validate_fleet_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(file);
    out << "name: too_many\ndescription: \"130 parked vehicles\"\nperiod_s: 0.01\n"
           "duration_s: 1\nseed: 1\n"
           "environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}\n"
        << "line: " << kSource.string() << "/data/lines/two_track_line.yaml\n"
        << "controller: " << kSource.string() << "/data/controllers/vobc_default.yaml\nvehicles:\n";
    for (int i = 0; i < 130; ++i) {
      out << "  - {id: P" << i << ", vehicle: " << kSource.string()
          << "/data/vehicles/straddle_short.yaml, load_kg: 1000, parked_at_m: " << 100 + 45 * i
          << "}\n";
    }
  }
  const auto err_file = std::filesystem::temp_directory_path() /
                        ("ifom_validate_fleet_" + std::to_string(::getpid()) + ".txt");
  const std::string command = std::string("\"") + IFOM_VALIDATE_EXE + "\" " + file.string() +
                              " >/dev/null 2>\"" + err_file.string() + "\"";
  const int status = std::system(command.c_str());
  std::ifstream in(err_file);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(err_file);
  std::filesystem::remove(file);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(text.str().find(": vehicles: the OC's radar neighbour sets hold at most 128"),
            std::string::npos)
      << text.str();
}

TEST(ValidateTool, WrongArgumentsExit64AndHelpExitsZero) {
  EXPECT_EQ(run_validate(""), 64);
  EXPECT_EQ(run_validate("a.yaml b.yaml"), 64);
  EXPECT_EQ(run_validate("--bogus"), 64);
  EXPECT_EQ(run_validate("--help"), 0);
}

} // namespace
