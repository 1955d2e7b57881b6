// The shipped service plan (data/service/two_track_morning.yaml) loads with its values,
// a scenario names it (service_plan) and ifom_validate checks it. Bad plans: rows of
// test_loader_edits.cpp.
#include "ifom/common/scenario_loader.hpp"
#include "loader_edit.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace {

using namespace ifom::config;
using ifom::test::kSource;

TEST(ServicePlan, TheMorningPlanLoads) {
  const Line line = load_line(kSource / "data/lines/two_track_line.yaml");
  const ServicePlan plan = load_service_plan(kSource / "data/service/two_track_morning.yaml", line);
  ASSERT_EQ(plan.bands.size(), 3U);
  EXPECT_EQ(plan.bands[1].id, "peak");
  EXPECT_DOUBLE_EQ(plan.bands[1].up.headway_s, 180.0);
  EXPECT_DOUBLE_EQ(plan.params.day_start_s, 21600.0);
  EXPECT_EQ(plan.params.capacity_pax(), 114);
  EXPECT_EQ(plan.up.fleet_at_start, 3);
  EXPECT_EQ(plan.stations.size(), line.stations.size());
  // The band at a time of day: [start, end), the last also at its end.
  EXPECT_EQ(plan.band_at(21599.0), nullptr);
  EXPECT_EQ(plan.band_at(21600.0)->id, "early");
  EXPECT_EQ(plan.band_at(25200.0)->id, "peak");
  EXPECT_EQ(plan.band_at(32400.0)->id, "after_peak");
  EXPECT_EQ(plan.band_at(32400.5), nullptr);
}

TEST(ServicePlan, AScenarioNamesItAndIfomValidateChecksIt) {
  using ifom::config::test::edited_copy;
  const std::filesystem::path day = kSource / "scenarios/two_track_day.yaml";
  const auto good = edited_copy(day, {{"service_plan", "../data/service/two_track_morning.yaml"}},
                                "service_plan_good");
  const Scenario s = load_scenario(good);
  ASSERT_TRUE(s.service_plan.has_value());
  EXPECT_EQ(s.service_plan->bands.back().id, "after_peak");
  EXPECT_FALSE(load_scenario(day).service_plan.has_value());
  const auto too_few =
      edited_copy(kSource / "tests/unit/config/data/scenario_two_track_good.yaml",
                  {{"service_plan", "../../../../data/service/two_track_morning.yaml"}},
                  "service_plan_too_few");
  const auto validate = [](const std::filesystem::path &file) {
    const std::string command =
        std::string("\"") + IFOM_VALIDATE_EXE + "\" \"" + file.string() + "\" >/dev/null 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(validate(good), 0);
  EXPECT_EQ(validate(too_few), 2); // 5 vehicles in service at the start, 4 in the scenario
  std::filesystem::remove(good);
  std::filesystem::remove(too_few);
}

} // namespace
