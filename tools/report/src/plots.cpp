#include "ifom/report/plots.hpp"

#include "ifom/report/report.hpp"

#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace ifom::report {

namespace {

constexpr int kDataDecimals = 4;
constexpr int kExitCouldNotStart = 127;
constexpr const char *kTerminal = "set terminal pngcairo size 1280,720 noenhanced font ',11'";
constexpr const char *kLogFile = "gnuplot.log";

// Columns of <ID>.dat (1-based, as gnuplot counts).
constexpr int kColTime = 1;
constexpr int kColPosition = 2;
constexpr int kColSpeed = 3;
constexpr int kColPermitted = 4;
constexpr int kColAcceleration = 5;
constexpr int kColOverturning = 6; // only with the multibody columns
// Columns of <ID>_jerk.dat.
constexpr int kJerkColTime = 1;
constexpr int kJerkColJerk = 2;
// Columns of the pair files.
constexpr int kPairColTime = 1;
constexpr int kPairColSpeedDifference = 2;
constexpr int kPairColGap = 3;
constexpr int kPairColMinimumSafeGap = 4;
constexpr int kPairColDesiredGap = 5;
constexpr int kPairColSpacingError = 6;

std::string using_columns(int x, int y) {
  return " using " + std::to_string(x) + ":" + std::to_string(y);
}

std::string quoted(const std::string &text) {
  return "'" + text + "'";
}

void write_or_throw(const std::filesystem::path &file, const std::string &text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) {
    throw std::runtime_error(file.string() + ": cannot write the file");
  }
}

std::string fixed_data(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", kDataDecimals, value);
  return text;
}

} // namespace

std::vector<PlotSpec> plot_specs(bool with_formation, bool with_multibody) {
  const std::vector<PlotSpec> all = {
      {PlotKind::speed_time, "speed_time", "Speed vs time (Fig. 6)"},
      {PlotKind::speed_difference_time, "speed_difference_time",
       "Speed difference K_vij = v_j - v_i vs time, with the Eq. 3-6 limits (Fig. 7)", true},
      {PlotKind::position_time, "position_time", "Front position vs time (Fig. 8)"},
      {PlotKind::gap_time, "gap_time",
       "Gap D_vij (solid) and minimum safe distance D_vminij (dashed) vs time (Fig. 9)", true},
      {PlotKind::overturning_time, "overturning_time",
       "Overturning coefficient D = (P2 - P1)/(P2 + P1) vs time, larger bogie, limit 0.8 "
       "(Fig. 10)"},
      {PlotKind::acceleration_time, "acceleration_time",
       "Acceleration vs time, as recorded (Fig. 11)"},
      {PlotKind::jerk_time, "jerk_time",
       "Jerk vs time, smoothed acceleration differentiated (Fig. 12)"},
      {PlotKind::speed_position, "speed_position",
       "Speed and permitted speed (over the vehicle length) vs front position"},
      {PlotKind::spacing_error_time, "spacing_error_time",
       "Spacing error e_ij = D_vij - d_ij vs time (Eq. 24-25)", true},
  };
  std::vector<PlotSpec> out;
  for (const auto &spec : all) {
    if ((with_formation || !spec.per_pair) &&
        (with_multibody || spec.kind != PlotKind::overturning_time)) {
      out.push_back(spec);
    }
  }
  return out;
}

PairPlot pair_plot(const PairMetrics &pair) {
  return {"pair_" + pair.front_id + "_" + pair.rear_id, pair.front_id + "-" + pair.rear_id};
}

std::string plot_script(const PlotSpec &spec, const std::vector<std::string> &vehicle_ids,
                        double jerk_limit_mps3) {
  return plot_script(spec, vehicle_ids, {}, {}, jerk_limit_mps3);
}

std::string plot_script(const PlotSpec &spec, const std::vector<std::string> &vehicle_ids,
                        const std::vector<PairPlot> &pairs,
                        const std::vector<SpeedDifferenceLimits> &pair_limits,
                        double jerk_limit_mps3) {
  std::ostringstream gp;
  gp << kTerminal << "\n";
  gp << "set output " << quoted(spec.name + ".png") << "\n";
  gp << "set title " << quoted(spec.title) << "\n";
  gp << "set grid\nset key outside right top\n";
  std::vector<std::string> curves;
  for (std::size_t i = 0; i < vehicle_ids.size(); ++i) {
    const std::string &id = vehicle_ids[i];
    const std::string data = quoted(id + ".dat");
    const std::string colour = " lc " + std::to_string(i + 1);
    switch (spec.kind) {
    case PlotKind::speed_position:
      curves.push_back(data + " using " + std::to_string(kColPosition) + ":" +
                       std::to_string(kColSpeed) + " with lines lw 2" + colour + " title " +
                       quoted(id + " speed"));
      curves.push_back(data + " using " + std::to_string(kColPosition) + ":" +
                       std::to_string(kColPermitted) + " with lines dt 2" + colour + " title " +
                       quoted(id + " permitted"));
      break;
    case PlotKind::speed_time:
      curves.push_back(data + " using " + std::to_string(kColTime) + ":" +
                       std::to_string(kColSpeed) + " with lines lw 2" + colour + " title " +
                       quoted(id));
      break;
    case PlotKind::acceleration_time:
      curves.push_back(data + " using " + std::to_string(kColTime) + ":" +
                       std::to_string(kColAcceleration) + " with lines lw 1.5" + colour +
                       " title " + quoted(id));
      break;
    case PlotKind::jerk_time:
      curves.push_back(quoted(id + "_jerk.dat") + " using " + std::to_string(kJerkColTime) + ":" +
                       std::to_string(kJerkColJerk) + " with lines lw 1.5" + colour + " title " +
                       quoted(id));
      break;
    case PlotKind::position_time:
      curves.push_back(data + using_columns(kColTime, kColPosition) + " with lines lw 2" + colour +
                       " title " + quoted(id));
      break;
    case PlotKind::overturning_time:
      curves.push_back(data + using_columns(kColTime, kColOverturning) + " with lines lw 1.5" +
                       colour + " title " + quoted(id));
      break;
    case PlotKind::speed_difference_time:
    case PlotKind::gap_time:
    case PlotKind::spacing_error_time:
      break;
    }
  }
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const std::string data = quoted(pairs[q].stem + ".dat");
    const std::string colour = " lc " + std::to_string(q + 1);
    const std::string &label = pairs[q].label;
    switch (spec.kind) {
    case PlotKind::speed_difference_time:
      curves.push_back(data + using_columns(kPairColTime, kPairColSpeedDifference) +
                       " with lines lw 2" + colour + " title " + quoted("K " + label));
      if (q < pair_limits.size()) {
        const std::string plus = fixed_data(pair_limits[q].positive_mps);
        const std::string minus = fixed_data(pair_limits[q].negative_mps);
        curves.push_back(plus + " with lines dt 3" + colour + " title " +
                         quoted(label + " K+ limit " + plus));
        curves.push_back(minus + " with lines dt 3" + colour + " title " +
                         quoted(label + " K- limit " + minus));
      }
      break;
    case PlotKind::gap_time:
      curves.push_back(data + using_columns(kPairColTime, kPairColGap) + " with lines lw 2" +
                       colour + " title " + quoted("D_v " + label));
      curves.push_back(data + using_columns(kPairColTime, kPairColMinimumSafeGap) +
                       " with lines dt 2 lw 1.5" + colour + " title " + quoted("D_vmin " + label));
      break;
    case PlotKind::spacing_error_time:
      curves.push_back(data + using_columns(kPairColTime, kPairColSpacingError) +
                       " with lines lw 2" + colour + " title " + quoted("e " + label));
      curves.push_back(data + using_columns(kPairColTime, kPairColDesiredGap) +
                       " with lines dt 2 lw 1" + colour + " title " + quoted("d_ij " + label));
      break;
    default:
      break;
    }
  }
  switch (spec.kind) {
  case PlotKind::speed_position:
    gp << "set xlabel 'front position [m]'\nset ylabel 'speed [m/s]'\n";
    break;
  case PlotKind::speed_time:
    gp << "set xlabel 'time [s]'\nset ylabel 'speed [m/s]'\n";
    break;
  case PlotKind::acceleration_time:
    gp << "set xlabel 'time [s]'\nset ylabel 'acceleration [m/s^2]'\n";
    break;
  case PlotKind::position_time:
    gp << "set xlabel 'time [s]'\nset ylabel 'front position [m]'\n";
    break;
  case PlotKind::overturning_time:
    gp << "set xlabel 'time [s]'\nset ylabel 'overturning coefficient D [-]'\n"
       << "set yrange [0:1]\n"; // D is in [0, 1]; the 0.8 line off the border
    curves.push_back(fixed_data(kOverturningLimit) + " with lines dt 3 lw 1.5 lc rgb 'red' title " +
                     quoted("limit " + fixed_data(kOverturningLimit)));
    break;
  case PlotKind::speed_difference_time:
    gp << "set xlabel 'time [s]'\nset ylabel 'K = v_rear - v_front [m/s]'\n";
    gp << "set offsets graph 0, graph 0, graph 0.05, graph 0.05\n"; // limit lines off the border
    break;
  case PlotKind::gap_time:
    gp << "set xlabel 'time [s]'\nset ylabel 'distance [m]'\n";
    break;
  case PlotKind::spacing_error_time:
    gp << "set xlabel 'time [s]'\nset ylabel 'spacing error, desired gap [m]'\n";
    break;
  case PlotKind::jerk_time: {
    const std::string limit = fixed_data(jerk_limit_mps3);
    gp << "set xlabel 'time [s]'\nset ylabel 'jerk [m/s^3]'\n";
    curves.push_back(limit + " with lines dt 3 lw 1.5 lc rgb 'red' title " +
                     quoted("+" + limit + " limit"));
    curves.push_back("-" + limit + " with lines dt 3 lw 1.5 lc rgb 'red' title " +
                     quoted("-" + limit + " limit"));
    break;
  }
  }
  gp << "plot ";
  for (std::size_t c = 0; c < curves.size(); ++c) {
    gp << (c == 0 ? "" : ", \\\n     ") << curves[c];
  }
  gp << "\n";
  return gp.str();
}

void write_plot_data(const std::filesystem::path &plots_dir, const TimeSeries &series,
                     const VehicleMetrics &metrics) {
  const auto &time_s = series.column(column::time);
  const auto &position_m = series.column(column::position);
  const auto &speed_mps = series.column(column::speed);
  const auto &acceleration_mps2 = series.column(column::acceleration);
  const bool multibody = series.has_column(column::overturning);
  const std::vector<double> none;
  const auto &overturning = multibody ? series.column(column::overturning) : none;
  std::ostringstream data;
  data << "# vehicle " << metrics.vehicle_id
       << ": time_s position_m speed_mps permitted_mps acceleration_mps2"
       << (multibody ? " overturning_coefficient" : "") << "\n";
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    data << fixed_data(time_s[i]) << ' ' << fixed_data(position_m[i]) << ' '
         << fixed_data(speed_mps[i]) << ' ' << fixed_data(metrics.permitted_mps[i]) << ' '
         << fixed_data(acceleration_mps2[i]);
    if (multibody) {
      data << ' ' << fixed_data(overturning[i]);
    }
    data << '\n';
  }
  write_or_throw(plots_dir / (metrics.vehicle_id + ".dat"), data.str());

  std::ostringstream jerk;
  jerk << "# vehicle " << metrics.vehicle_id << ": time_s jerk_mps3 (centred moving average "
       << fixed_data(metrics.jerk_window_s) << " s, then differences)\n";
  for (std::size_t i = 0; i < metrics.jerk_curve.time_s.size(); ++i) {
    jerk << fixed_data(metrics.jerk_curve.time_s[i]) << ' '
         << fixed_data(metrics.jerk_curve.jerk_mps3[i]) << '\n';
  }
  write_or_throw(plots_dir / (metrics.vehicle_id + "_jerk.dat"), jerk.str());
}

void write_pair_plot_data(const std::filesystem::path &plots_dir, const PairMetrics &pair) {
  std::ostringstream data;
  data << "# pair " << pair.front_id << " (front) - " << pair.rear_id
       << " (rear): time_s speed_difference_mps gap_m min_safe_gap_m desired_gap_m "
          "spacing_error_m\n";
  for (std::size_t k = 0; k < pair.time_s.size(); ++k) {
    data << fixed_data(pair.time_s[k]) << ' ' << fixed_data(pair.speed_difference_mps[k]) << ' '
         << fixed_data(pair.gap_m[k]) << ' ' << fixed_data(pair.minimum_safe_gap_m[k]) << ' '
         << fixed_data(pair.desired_gap_m[k]) << ' ' << fixed_data(pair.spacing_error_m[k]) << '\n';
  }
  write_or_throw(plots_dir / (pair_plot(pair).stem + ".dat"), data.str());
}

std::filesystem::path find_on_path(const std::string &program) {
  const char *path = std::getenv("PATH");
  if (path == nullptr) {
    return {};
  }
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::filesystem::path candidate =
        std::filesystem::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
  }
  return {};
}

int run_gnuplot(const std::filesystem::path &gnuplot, const std::filesystem::path &plots_dir,
                const std::string &script_file) {
  const std::string log = (plots_dir / kLogFile).string();
  const pid_t pid = ::fork();
  if (pid < 0) {
    return kExitCouldNotStart;
  }
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    if (::chdir(plots_dir.c_str()) != 0) {
      ::_exit(kExitCouldNotStart);
    }
    const std::string program = gnuplot.string();
    char *const argv[] = {const_cast<char *>(program.c_str()),
                          const_cast<char *>(script_file.c_str()), nullptr};
    ::execv(program.c_str(), argv);
    ::_exit(kExitCouldNotStart);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) {
    return kExitCouldNotStart;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : kExitCouldNotStart;
}

} // namespace ifom::report
