// The ATS reads the states of the OC's cycle steps only (docs/design.md, "Time"), so
// its cycle must be a whole multiple of the interlocking cycle: the loader refuses
// other pairs, naming the supervision file and the line's cycle.
#include "ifom/common/scenario_loader.hpp"
#include "process.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using ifom::test::kSource;

using ifom::test::read_file;

void replace_once(std::string &text, const std::string &from, const std::string &to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// regrouping_day.yaml (ATS cycle 1 s) on a copy of the reference line whose
// interlocking cycle is `cycle_text` s; the scenario's ../data paths reach the
// project's data through a link.
fs::path scenario_with_interlocking_cycle(const std::string &cycle_text) {
  const fs::path dir = fs::path(testing::TempDir()) / ("cycle_grid_" + cycle_text);
  fs::remove_all(dir);
  fs::create_directories(dir / "scenarios");
  fs::create_directories(dir / "lines");
  fs::create_directory_symlink(kSource / "data", dir / "data");
  std::string line = read_file(kSource / "data/lines/reference_line.yaml");
  replace_once(line, "interlocking_cycle_s: {value: 0.2,",
               "interlocking_cycle_s: {value: " + cycle_text + ",");
  std::ofstream(dir / "lines/line.yaml") << line;
  std::string scenario = read_file(kSource / "scenarios/regrouping_day.yaml");
  replace_once(scenario, "line: ../data/lines/reference_line.yaml", "line: ../lines/line.yaml");
  std::ofstream(dir / "scenarios/scenario.yaml") << scenario;
  return dir / "scenarios/scenario.yaml";
}

TEST(CycleGrid, TheAtsCycleMustBeAWholeMultipleOfTheInterlockingCycle) {
  try {
    (void)ifom::config::load_scenario(scenario_with_interlocking_cycle("0.3"));
    FAIL() << "an ATS cycle of 1 s on an interlocking cycle of 0.3 s was accepted";
  } catch (const ifom::config::ConfigError &e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ats_default.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("ats_cycle_s"), std::string::npos) << what;
    EXPECT_NE(what.find("must be a whole multiple of interlocking_cycle_s"), std::string::npos)
        << what;
  }
}

TEST(CycleGrid, AWholeMultipleLoads) {
  const auto s = ifom::config::load_scenario(scenario_with_interlocking_cycle("0.25"));
  EXPECT_EQ(s.interlocking_cycle_steps(), 25u);
  EXPECT_EQ(s.ats_cycle_steps(), 100u);
}

} // namespace
