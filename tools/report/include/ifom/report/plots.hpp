// The pictures of a run, drawn by gnuplot: per-vehicle data files and one script per
// picture kind under <run>/plots/, all vehicles in one picture. The scripts name
// their files relative to plots/, so `cd plots && gnuplot speed_time.gp` redraws one.
#pragma once

#include "ifom/report/formation.hpp"
#include "ifom/report/metrics.hpp"
#include "ifom/report/time_series.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace ifom::report {

enum class PlotKind {
  speed_time,            // Fig. 6
  speed_difference_time, // Fig. 7, per pair
  position_time,         // Fig. 8
  gap_time,              // Fig. 9, per pair
  overturning_time,      // Fig. 10, only with the multibody columns
  acceleration_time,     // Fig. 11
  jerk_time,             // Fig. 12
  speed_position,
  spacing_error_time // per pair
};

struct PlotSpec {
  PlotKind kind;
  std::string name; // base of the script and picture file names
  std::string title;
  bool per_pair{false}; // drawn from the formation's pair files, only with a formation
};

// The picture kinds, in report order (the paper's figure order first); the per-pair
// kinds only if with_formation, the overturning coefficient (Fig. 10) only if
// with_multibody (every vehicle's record has the multibody columns).
std::vector<PlotSpec> plot_specs(bool with_formation = false, bool with_multibody = false);

// One pair's data file: <stem>.dat with columns time_s speed_difference_mps gap_m
// min_safe_gap_m desired_gap_m spacing_error_m.
struct PairPlot {
  std::string stem;  // file name without .dat
  std::string label; // e.g. "V1-V2"
};
PairPlot pair_plot(const PairMetrics &pair);

// The gnuplot script of one picture over the vehicles' data files (<ID>.dat with
// columns time_s position_m speed_mps permitted_mps acceleration_mps2 and, with the
// multibody columns, overturning_coefficient, <ID>_jerk.dat
// with time_s jerk_mps3) or the pairs' files. The jerk picture carries the
// +/- jerk_limit_mps3 lines, the speed-difference picture each pair's K limits.
std::string plot_script(const PlotSpec &spec, const std::vector<std::string> &vehicle_ids,
                        double jerk_limit_mps3);
std::string plot_script(const PlotSpec &spec, const std::vector<std::string> &vehicle_ids,
                        const std::vector<PairPlot> &pairs,
                        const std::vector<SpeedDifferenceLimits> &pair_limits,
                        double jerk_limit_mps3);

// Writes the data file of one pair into plots_dir.
void write_pair_plot_data(const std::filesystem::path &plots_dir, const PairMetrics &pair);

// Writes the data files of one vehicle into plots_dir.
void write_plot_data(const std::filesystem::path &plots_dir, const TimeSeries &series,
                     const VehicleMetrics &metrics);

// The full path of an executable found on PATH, empty if none.
std::filesystem::path find_on_path(const std::string &program);

// Runs `gnuplot <script>` in plots_dir, its output appended to plots_dir/gnuplot.log.
// Returns the exit status (127 if it could not be started).
int run_gnuplot(const std::filesystem::path &gnuplot, const std::filesystem::path &plots_dir,
                const std::string &script_file);

} // namespace ifom::report
