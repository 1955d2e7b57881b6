// The report of one run folder (launch_scripts/run_scenario.sh): reads the scenario
// and vehicles/<ID>.csv, computes the indices and writes report.md, report.json and
// plots/ into the run folder.
#pragma once

#include "ifom/report/metrics.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace ifom::report {

struct ReportOptions {
  std::filesystem::path run_dir;
  // The scenario the run was made from. The copy in the run folder cannot always be
  // loaded: the paths it names are relative to the original's folder.
  std::filesystem::path scenario_file;
  double jerk_window_s{kDefaultJerkWindow_s};
  // The formations, each front to back by vehicle id; empty: the scenario's
  // formations (none there: SVOM). Every id must be a scenario vehicle, named once
  // over all formations, and each formation needs at least two.
  std::vector<std::vector<std::string>> formations;
};

struct ReportFiles {
  std::filesystem::path markdown;
  std::filesystem::path json;
  bool pictures_drawn{false}; // false if gnuplot is missing or failed (report.md says)
};

// Throws InputError or config::ConfigError on bad input (each naming its file) and
// std::runtime_error if an output file cannot be written.
ReportFiles make_report(const ReportOptions &options);

} // namespace ifom::report
