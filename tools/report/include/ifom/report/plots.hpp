// The pictures of a run, drawn by gnuplot: per-vehicle data files and one script per
// picture kind under <run>/plots/, all vehicles in one picture. The scripts name
// their files relative to plots/, so `cd plots && gnuplot speed_time.gp` redraws one.
#pragma once

#include "ifom/report/metrics.hpp"
#include "ifom/report/time_series.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace ifom::report {

enum class PlotKind { speed_position, speed_time, acceleration_time, jerk_time };

struct PlotSpec {
  PlotKind kind;
  std::string name; // base of the script and picture file names
  std::string title;
};

// The picture kinds, in report order.
std::vector<PlotSpec> plot_specs();

// The gnuplot script of one picture over the vehicles' data files (<ID>.dat with
// columns time_s position_m speed_mps permitted_mps acceleration_mps2, <ID>_jerk.dat
// with time_s jerk_mps3). The jerk picture carries the +/- jerk_limit_mps3 lines.
std::string plot_script(const PlotSpec &spec, const std::vector<std::string> &vehicle_ids,
                        double jerk_limit_mps3);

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
