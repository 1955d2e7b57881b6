// The SVOM scale series (scenarios/scale/, issue 11): the committed files are what
// scenarios/scale/make_scale.sh writes, each loads, and every vehicle is a single
// vehicle with a journey ahead of it, started on the main track L_safe and more from
// every other one.
#include "ifom/common/scenario_loader.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

using ifom::test::kSource;
const int kSizes[] = {1, 2, 4, 8, 16, 32};

std::string contents(const fs::path &file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ScaleSeries, TheCommittedFilesAreTheGeneratorsOutput) {
  const fs::path out =
      fs::temp_directory_path() / ("ifom_scale_series_" + std::to_string(::getpid()));
  const std::string command =
      "bash " + (kSource / "scenarios/scale/make_scale.sh").string() + " " + out.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  for (const int n : kSizes) {
    const std::string name = "scale_" + std::to_string(n) + ".yaml";
    EXPECT_EQ(contents(out / name), contents(kSource / "scenarios/scale" / name))
        << name << ": run scenarios/scale/make_scale.sh after changing it";
  }
  fs::remove_all(out);
}

TEST(ScaleSeries, EveryVehicleIsSingleWithAJourneyAndStartsApart) {
  for (const int n : kSizes) {
    const auto s = ifom::config::load_scenario(kSource / "scenarios/scale" /
                                               ("scale_" + std::to_string(n) + ".yaml"));
    ASSERT_EQ(s.vehicles.size(), static_cast<std::size_t>(n));
    EXPECT_TRUE(s.formations.empty());
    std::vector<double> fronts_m;
    for (const auto &v : s.vehicles) {
      EXPECT_FALSE(v.parked) << v.id;
      EXPECT_EQ(v.initial_track_id, s.line.main_track_id) << v.id;
      const auto destination =
          std::find_if(s.line.stations.begin(), s.line.stations.end(),
                       [&v](const auto &station) { return station.id == v.destination_station; });
      ASSERT_NE(destination, s.line.stations.end()) << v.id;
      // at least 500 m to run (make_scale.sh), so every vehicle moves in the run
      EXPECT_GE(destination->stopping_point_m - v.initial_position_m, 500.0) << v.id;
      EXPECT_LT(v.departure_time_s, s.duration_s) << v.id;
      fronts_m.push_back(v.initial_position_m);
    }
    std::sort(fronts_m.begin(), fronts_m.end());
    for (std::size_t i = 1; i < fronts_m.size(); ++i) {
      EXPECT_GE(fronts_m[i] - fronts_m[i - 1], 150.0) << "scale_" << n;
    }
  }
}

} // namespace
