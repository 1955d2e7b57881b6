// ifom_bench: the simulator's speed, measured in one run on this machine.
//
// 1. the raw Fast DDS round trip between two processes (ifom_pingpong, the lock-step
//    QoS and the VehicleState type);
// 2. the wall time per simulated step of the one-vehicle scenario, the three-vehicle
//    SVOM scenario and the three- and eight-vehicle formations (IFOM), run as real
//    processes by the launcher (each plant times its step loop from its first command
//    on, so discovery is excluded);
// 3. the peak resident memory of each kind of process (each node logs its own);
// 4. the plant's physics in-process, without DDS: the reference vehicle (full load) on
//    the reference line driven along the reference leader's speed curve, once by a
//    longitudinal-only LongitudinalPlant and once by a VehiclePlant (longitudinal and
//    the 12-DOF multibody model), in the same run; plus the per-step split each plant
//    process logs in the scenario runs.
// Every figure is repeated --repeat times and the median is printed, with the per-step
// cost as a multiple of the round trip measured in the same repetition.
//
// --scale runs only the SVOM scale series instead (scenarios/scale/scale_<N>.yaml, 1 to
// 32 single vehicles on the two-track line): per N the wall time per step, the cost per
// vehicle and step, the real-time factor and the deliveries per step (the sum of every
// process's "deliveries:" log line, where the processes log it); writes scale.csv,
// scale.gp and, with gnuplot on the PATH, scale.svg into build/bench/scale/.
#include "ifom/common/cli.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/dds/domain_lock.hpp"
#include "ifom/plant/plant.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <sched.h>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Options {
  fs::path source_dir = IFOM_SOURCE_DIR;
  fs::path build_dir = IFOM_BUILD_DIR;
  int repeat = 3;
  int samples = 3000;
  bool core_only = false; // only the in-process plant figures (4.)
  // Another build (e.g. of an earlier commit) measured in the same repetitions, so that
  // the ratio of the two is taken on the same machine load.
  std::optional<fs::path> baseline_build_dir;
  std::string placement = "free"; // the launcher's --placement
  // The baseline's placement (with this build unless --baseline-build is given).
  std::optional<std::string> baseline_placement;
  std::vector<std::string> scenarios{"one_vehicle", "three_vehicle_svom", "three_vehicle_ifom",
                                     "eight_vehicle_ifom", "two_track_day"};
  bool scale = false;              // only the SVOM scale series
  double startup_timeout_s = 60.0; // the launcher's --startup-timeout
  bool discovery_server = false;   // the launcher's --discovery-server
  std::vector<int> scale_sizes{1, 2, 4, 8, 16, 32};
  bool record = false;     // also each scenario with the launcher's --record
  bool record_bus = false; // also each scenario with the launcher's --record-bus
  bool statistics = false; // also each scenario with the launcher's --statistics
};

// What one measurement runs: the programs of a build, placed on the CPUs as the
// launcher's --placement says (the round trip's two processes likewise).
struct Setup {
  fs::path build_dir;
  std::string placement;
};

// The command prefix that places both processes of the round trip as `placement` does a
// vehicle's plant and VOBC: on one CPU (the first this process may use), SCHED_BATCH.
std::string placement_prefix(const std::string &placement) {
  if (placement != "paired") {
    return "";
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) {
    throw std::runtime_error("cannot read this process's CPU list");
  }
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &set)) {
      return "taskset --cpu-list " + std::to_string(cpu) + " chrt --batch 0 ";
    }
  }
  throw std::runtime_error("this process may use no CPU");
}

constexpr const char *kDescription =
    "Measures the DDS round trip, the wall time per simulated step of scenarios run as\n"
    "real processes, and the peak memory per kind of process; prints medians of N\n"
    "repetitions (default 3). Scenarios are names under scenarios/ (default:\n"
    "one_vehicle three_vehicle_svom three_vehicle_ifom eight_vehicle_ifom two_track_day;\n"
    "two_track_day runs without its forecast replay, so without regrouping).\n"
    "Also times the plant's physics in-process (longitudinal only, and with the\n"
    "multibody model) on the reference trip; --core-only runs only that.\n"
    "--scale: only the SVOM scale series (scenarios/scale/scale_<N>.yaml for each N of\n"
    "--sizes): wall time per step, per vehicle and step, real-time factor and\n"
    "deliveries per step (medians of N repetitions); writes scale.csv, scale.gp and\n"
    "scale.svg (with gnuplot) into <build-dir>/bench/scale/. Every run of the series\n"
    "must complete: a failed run is listed and the exit status is 1.\n"
    "--record, --record-bus, --statistics: each scenario also runs with the launcher's\n"
    "--record (ifom_record, the nodes' taps), --record-bus (ifom_record reading every\n"
    "topic over DDS) or --statistics (Fast DDS statistics and ifom_stats) in the same\n"
    "repetition; prints the cost as ratios of the wall time per step (with / without).";

std::string capture(const std::string &command) {
  FILE *pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    throw std::runtime_error("cannot run " + command);
  }
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) {
    output += buffer;
  }
  const int status = pclose(pipe);
  if (status != 0) {
    throw std::runtime_error("command failed (" + std::to_string(status) + "): " + command + "\n" +
                             output);
  }
  return output;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double round_trip_us(const Options &options, const Setup &setup) {
  auto domain = ifom::dds::DomainLock::acquire();
  const std::string out = capture(placement_prefix(setup.placement) +
                                  (setup.build_dir / "tools/pingpong/ifom_pingpong").string() +
                                  " --role both --domain " + std::to_string(domain.id()) +
                                  " --samples " + std::to_string(options.samples) + " 2>&1");
  std::smatch match;
  if (!std::regex_search(out, match, std::regex("RESULT rtt_median_us=([0-9.eE+-]+)"))) {
    throw std::runtime_error("no RESULT line from ifom_pingpong:\n" + out);
  }
  return std::stod(match[1]);
}

struct ScenarioFigures {
  double us_per_step{};
  double loop_wall_s{}; // the slowest plant's step loop, from its first command on
  // the sum over the processes that log "deliveries: ..." of their samples received per
  // step; none if no process logs it
  std::optional<double> deliveries_per_step;
  double real_time_factor{};
  double plant_longitudinal_us{}; // per step, the slowest plant's
  double plant_multibody_us{};
  std::map<std::string, double> peak_kB; // by kind: plant, vobc, ats, oc
};

// Runs `scenario` through the launcher into the run folder `run` and reads the figures
// from the processes' logs.
// `extra`: more launcher options (" --record").
ScenarioFigures run_scenario_file(const Options &options, const Setup &setup,
                                  const fs::path &scenario, const fs::path &run,
                                  const std::string &extra = "") {
  fs::remove_all(run);
  capture("bash " + (options.source_dir / "launch_scripts/run_scenario.sh").string() + " " +
          scenario.string() + " --no-report --out " + run.string() + " --build-dir " +
          setup.build_dir.string() + " --placement " + setup.placement + " --startup-timeout " +
          std::to_string(options.startup_timeout_s) +
          (options.discovery_server ? " --discovery-server" : "") + extra + " 2>&1");
  ScenarioFigures figures;
  const std::regex deliveries("deliveries: [0-9]+ samples received in [0-9]+ steps "
                              "\\(([0-9.eE+-]+) per step\\)");
  const std::regex step_loop(
      "step loop: [0-9]+ steps in ([0-9.eE+-]+) s wall time \\(([0-9.eE+-]+) "
      "us per step, real-time factor ([0-9.eE+-]+)\\)");
  const std::regex memory("peak resident memory ([0-9]+) kB");
  const std::regex physics("wall time per step ([0-9.eE+-]+) us longitudinal, ([0-9.eE+-]+) us "
                           "multibody");
  for (const auto &entry : fs::directory_iterator(run / "logs")) {
    const std::string file = entry.path().filename().string();
    const std::string kind = file.substr(0, file.find_first_of(".")) == "plant"
                                 ? "plant"
                                 : file.substr(0, file.find_first_of("."));
    std::ifstream in(entry.path());
    for (std::string line; std::getline(in, line);) {
      std::smatch match;
      if (std::regex_search(line, match, step_loop)) {
        // the run's cost is its slowest plant's
        figures.loop_wall_s = std::max(figures.loop_wall_s, std::stod(match[1]));
        figures.us_per_step = std::max(figures.us_per_step, std::stod(match[2]));
        figures.real_time_factor = figures.real_time_factor == 0.0
                                       ? std::stod(match[3])
                                       : std::min(figures.real_time_factor, std::stod(match[3]));
      } else if (std::regex_search(line, match, physics)) {
        figures.plant_longitudinal_us =
            std::max(figures.plant_longitudinal_us, std::stod(match[1]));
        figures.plant_multibody_us = std::max(figures.plant_multibody_us, std::stod(match[2]));
      } else if (std::regex_search(line, match, memory)) {
        figures.peak_kB[kind] = std::max(figures.peak_kB[kind], std::stod(match[1]));
      } else if (std::regex_search(line, match, deliveries)) {
        figures.deliveries_per_step =
            figures.deliveries_per_step.value_or(0.0) + std::stod(match[1]);
      }
    }
  }
  if (figures.us_per_step == 0.0) {
    throw std::runtime_error("no step-loop figure in the plant logs of " + run.string());
  }
  return figures;
}

// The run folder is build/bench/<name>-<repetition><suffix>.
ScenarioFigures run_scenario(const Options &options, const Setup &setup, const std::string &name,
                             int repetition, const std::string &suffix,
                             const std::string &extra = "") {
  return run_scenario_file(
      options, setup, options.source_dir / "scenarios" / (name + ".yaml"),
      options.build_dir / "bench" / (name + "-" + std::to_string(repetition) + suffix), extra);
}

std::string text_or_na(const std::optional<double> &value) {
  if (!value) {
    return "n/a";
  }
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << *value;
  return out.str();
}

// The median of the values that are there; none if no repetition has one.
std::optional<double> median_of_present(const std::vector<std::optional<double>> &values) {
  std::vector<double> present;
  for (const auto &v : values) {
    if (v) {
      present.push_back(*v);
    }
  }
  return present.empty() ? std::nullopt : std::optional<double>(median(present));
}

// The SVOM scale series (--scale): each N of options.scale_sizes, --repeat times, the
// sizes interleaved within a repetition so that a change of machine load spreads over
// all of them. Returns the process exit status: 0 if every run completed.
int run_scale_series(const Options &options) {
  const fs::path out_dir = options.build_dir / "bench" / "scale";
  fs::create_directories(out_dir);
  struct Row {
    std::vector<double> us_per_step, rtf;
    std::vector<double> outside_loop_s; // the run's wall time outside the step loop
    std::vector<std::optional<double>> deliveries;
    std::vector<std::string> failures;
  };
  std::map<int, Row> rows;
  int failed = 0;
  for (int r = 1; r <= options.repeat; ++r) {
    for (const int n : options.scale_sizes) {
      const std::string name = "scale_" + std::to_string(n);
      const fs::path run = out_dir / (name + "-" + std::to_string(r));
      const auto start = std::chrono::steady_clock::now();
      try {
        const auto f =
            run_scenario_file(options, {options.build_dir, options.placement},
                              options.source_dir / "scenarios/scale" / (name + ".yaml"), run);
        rows[n].us_per_step.push_back(f.us_per_step);
        rows[n].rtf.push_back(f.real_time_factor);
        rows[n].deliveries.push_back(f.deliveries_per_step);
        rows[n].outside_loop_s.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() -
            f.loop_wall_s);
        std::cerr << "repetition " << r << ": " << name << " " << f.us_per_step << " us/step, "
                  << text_or_na(f.deliveries_per_step) << " deliveries/step";
      } catch (const std::exception &error) {
        ++failed;
        std::ifstream status_file(run / "status.txt");
        std::string status = "no status.txt";
        std::getline(status_file, status);
        rows[n].failures.push_back("repetition " + std::to_string(r) + ": " + status);
        std::cerr << "repetition " << r << ": " << name << " FAILED (" << status << "), run folder "
                  << run.string();
      }
      const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
      std::cerr << " (" << std::setprecision(0) << std::fixed << wall.count() << " s wall)\n"
                << std::defaultfloat << std::setprecision(6);
    }
  }
  std::ofstream csv(out_dir / "scale.csv");
  csv << "vehicles,runs_completed,runs,us_per_step,us_per_vehicle_step,real_time_factor,"
         "deliveries_per_step,startup_and_end_s\n";
  std::cout << std::fixed << std::setprecision(1) << "ifom_bench --scale: SVOM scale series, "
            << "medians of the completed runs of " << options.repeat << " repetitions\n"
            << "| N | runs completed | wall per step [us] | per-vehicle-step cost [us] | "
               "real-time factor | deliveries per step | start-up and end [s] |\n"
            << "|---:|---:|---:|---:|---:|---:|---:|\n";
  bool any_deliveries = false;
  for (const int n : options.scale_sizes) {
    const Row &row = rows[n];
    const auto completed = row.us_per_step.size();
    const std::string runs = std::to_string(completed) + " of " + std::to_string(options.repeat);
    if (completed == 0) {
      std::cout << "| " << n << " | " << runs
                << " | failed | failed | failed | failed | failed |\n";
      csv << n << ',' << completed << ',' << options.repeat << ",,,,,\n";
      continue;
    }
    const double us = median(row.us_per_step);
    const double rtf = median(row.rtf);
    const auto deliveries = median_of_present(row.deliveries);
    any_deliveries = any_deliveries || deliveries.has_value();
    std::cout << "| " << n << " | " << runs << " | " << us << " | " << us / n << " | "
              << std::setprecision(2) << rtf << std::setprecision(1) << " | "
              << text_or_na(deliveries) << " | " << median(row.outside_loop_s) << " |\n";
    csv << n << ',' << completed << ',' << options.repeat << ',' << us << ',' << us / n << ','
        << rtf << ',' << (deliveries ? std::to_string(*deliveries) : std::string()) << ','
        << median(row.outside_loop_s) << '\n';
  }
  csv.close();
  for (const int n : options.scale_sizes) {
    for (const auto &failure : rows[n].failures) {
      std::cout << "failed: N = " << n << ", " << failure << "\n";
    }
  }
  // The picture, drawn by gnuplot as the report draws its plots (tools/report): cost per
  // step (and per vehicle and step) on the left axis, deliveries per step on the right.
  std::ofstream gp(out_dir / "scale.gp");
  gp << "# SVOM scale series (ifom_bench --scale); redraw: cd " << out_dir.string()
     << " && gnuplot scale.gp\n"
     << "set terminal svg size 900,540 dynamic font 'sans,12'\n"
     << "set output 'scale.svg'\n"
     << "set datafile separator ','\n"
     << "set key top left\n"
     << "set logscale x 2\n"
     << "set logscale y 10\n"
     << "set xlabel 'single vehicles N'\n"
     << "set ylabel 'wall time [us]'\n"
     << "set grid\n"
     << (any_deliveries ? "set y2label 'deliveries per step'\nset ytics nomirror\nset y2tics\n"
                        : "")
     << "set title 'SVOM scale series: cost per step and deliveries per step against N'\n"
     << "plot 'scale.csv' every ::1 using 1:4 with linespoints lw 2 title 'wall time per step', "
        "\\\n"
     << "     '' every ::1 using 1:5 with linespoints lw 2 title 'per vehicle and step'";
  if (any_deliveries) {
    gp << ", \\\n     '' every ::1 using 1:7 axes x1y2 with linespoints lw 2 dt 2 title "
          "'deliveries per step (right)'";
  } else {
    gp << "\n# no deliveries per step: no process logged its \"deliveries:\" line";
  }
  gp << "\n";
  gp.close();
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    const std::string draw = "cd '" + out_dir.string() + "' && gnuplot scale.gp";
    if (std::system(draw.c_str()) != 0) {
      std::cerr << "ifom_bench: gnuplot failed on " << (out_dir / "scale.gp").string() << "\n";
    }
  } else {
    std::cerr << "ifom_bench: no gnuplot on the PATH: scale.svg not drawn (scale.gp is there)\n";
  }
  std::cout << "written: " << (out_dir / "scale.csv").string() << ", "
            << (out_dir / "scale.svg").string() << "\n";
  return failed == 0 ? 0 : 1;
}

// "1,2,4" -> {1, 2, 4}; each a positive whole number.
std::vector<int> parse_sizes(const std::string &text) {
  std::vector<int> sizes;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto n = ifom::cli::parse_integer(item);
    if (!n || *n < 1 || *n > std::numeric_limits<int>::max()) {
      throw std::invalid_argument("--sizes: expected positive whole numbers, got '" + text + "'");
    }
    sizes.push_back(static_cast<int>(*n));
  }
  return sizes;
}

// Wall time per 10 ms step of the plant's physics, in-process [us].
struct CoreFigures {
  double longitudinal_only_us{}; // LongitudinalPlant alone
  double with_multibody_us{};    // VehiclePlant: both models
  double multibody_us{};         // the multibody part of the VehiclePlant
  long multibody_substeps{};     // the multibody stepper's substeps in the run
  long multibody_mode_changes{}; // its contact mode changes
  double simulated_s{};
};

// The reference vehicle at full load from A along the leader's speed curve: a demand
// that tracks it (feedforward of its slope plus 1/s on the speed error, on the
// effective mass), the same demands for both plants.
CoreFigures plant_core_cost(const Options &options) {
  using Clock = std::chrono::steady_clock;
  const auto vehicle =
      ifom::config::load_vehicle_params(options.source_dir / "data/vehicles/straddle_short.yaml");
  const auto line = ifom::config::load_line(options.source_dir / "data/lines/reference_line.yaml");
  const auto curve =
      ifom::config::load_speed_curve(options.source_dir / "data/curves/leader_A_to_B.csv");
  const auto speed_at = [&curve](double t_s) {
    return ifom::config::speed_curve_at(curve, t_s).speed_mps;
  };
  const ifom::config::Environment env;
  const double load_kg = vehicle.max_payload_kg;
  const double start_m = 200.0; // station A
  const double period_s = 0.01;
  const double effective_mass_kg = vehicle.rotating_mass_factor * (vehicle.empty_mass_kg + load_kg);
  const double speed_gain_per_s = 1.0;
  const auto steps = static_cast<int>(curve.time_s.back() / period_s);
  const auto demand_at = [&](int k, double v_mps) {
    const double t = k * period_s;
    const double a = (speed_at(t + period_s) - speed_at(t)) / period_s +
                     speed_gain_per_s * (speed_at(t) - v_mps);
    const double force_N = effective_mass_kg * a;
    return ifom::plant::Demand{std::max(force_N, 0.0), std::max(-force_N, 0.0), false};
  };
  CoreFigures figures;
  figures.simulated_s = steps * period_s;
  {
    ifom::plant::LongitudinalPlant plant(vehicle, load_kg, line, env, start_m);
    const auto start = Clock::now();
    for (int k = 0; k < steps; ++k) {
      plant.step(demand_at(k, plant.state().speed_mps), period_s);
    }
    figures.longitudinal_only_us =
        1e6 * std::chrono::duration<double>(Clock::now() - start).count() / steps;
  }
  {
    ifom::plant::VehiclePlant plant(vehicle, load_kg, line, env, start_m,
                                    ifom::plant::running_surface_seed(3));
    const auto start = Clock::now();
    for (int k = 0; k < steps; ++k) {
      plant.step(demand_at(k, plant.state().speed_mps), period_s);
    }
    figures.with_multibody_us =
        1e6 * std::chrono::duration<double>(Clock::now() - start).count() / steps;
    figures.multibody_us = 1e6 * plant.cost().multibody_s / steps;
    figures.multibody_substeps = plant.multibody().stepper_statistics().substeps;
    figures.multibody_mode_changes = plant.multibody().stepper_statistics().mode_changes;
  }
  return figures;
}

} // namespace

int main(int argc, char **argv) {
  Options options;
  ifom::cli::CommandLine command_line("ifom_bench", kDescription);
  CLI::App &app = command_line.app();
  int repeat = options.repeat;
  int samples = options.samples;
  double startup_timeout_s = options.startup_timeout_s;
  command_line.add_integer("--repeat", repeat, "repetitions (default 3; at least 1)")
      ->type_name("N");
  command_line
      .add_integer("--samples", samples,
                   "DDS round trips per repetition (default 3000; at least 100)")
      ->type_name("N");
  app.add_option("--build-dir", options.build_dir, "where the programs were built")
      ->type_name("DIR");
  app.add_option("--scenario", options.scenarios,
                 "a scenario under scenarios/ (repeatable; given, replaces the default list)")
      ->type_name("NAME")
      ->expected(1)
      ->allow_extra_args(false) // one value per --scenario, as often as given
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_flag("--core-only", options.core_only, "only the in-process plant figures");
  app.add_option("--baseline-build", options.baseline_build_dir,
                 "also measures the round trip and the scenarios with the programs of DIR "
                 "(another build) in each repetition and prints the ratios")
      ->type_name("DIR");
  command_line
      .add_number("--startup-timeout", startup_timeout_s,
                  "passed to the launcher: wall seconds for discovery and the first inputs "
                  "(default 60; at least 1)")
      ->type_name("S");
  const std::map<std::string, std::string> placements{{"free", "free"}, {"paired", "paired"}};
  app.add_option("--placement", options.placement,
                 "passed to the launcher (free, the default, or paired); paired also runs the "
                 "round trip's two processes on one CPU, SCHED_BATCH")
      ->transform(CLI::CheckedTransformer(placements))
      ->type_name("P");
  app.add_option("--baseline-placement", options.baseline_placement,
                 "also measures everything with this --placement (and the --baseline-build, "
                 "if given) in each repetition and prints the ratios")
      ->transform(CLI::CheckedTransformer(placements))
      ->type_name("P");
  app.add_flag("--discovery-server", options.discovery_server,
               "passed to the launcher (discovery through a Fast DDS discovery server)");
  app.add_flag("--scale", options.scale, "only the SVOM scale series");
  app.add_flag("--record", options.record,
               "also runs each scenario with the launcher's --record (ifom_record) in each "
               "repetition and prints the ratios of the wall time per step");
  app.add_flag("--record-bus", options.record_bus,
               "also runs each scenario with the launcher's --record-bus (every sample read "
               "over DDS) in each repetition and prints the ratios");
  app.add_flag("--statistics", options.statistics,
               "also runs each scenario with the launcher's --statistics (Fast DDS statistics, "
               "ifom_stats) in each repetition and prints the ratios");
  app.add_option_function<std::string>(
         "--sizes",
         [&options](const std::string &text) {
           try {
             options.scale_sizes = parse_sizes(text);
           } catch (const std::invalid_argument &error) {
             throw CLI::ValidationError("--sizes", error.what());
           }
         },
         "vehicles of each run of the scale series (default 1,2,4,8,16,32)")
      ->type_name("1,2,4,...");
  if (const auto status = command_line.parse(argc, argv)) {
    return *status;
  }
  options.repeat = std::max(1, repeat);
  options.samples = std::max(100, samples);
  options.startup_timeout_s = std::max(1.0, startup_timeout_s);
  try {
    if (options.scale) {
      return run_scale_series(options);
    }
    std::vector<double> rtts;
    std::map<std::string, std::vector<ScenarioFigures>> per_scenario;
    std::map<std::string, std::vector<double>> ratios;
    std::vector<double> core_longitudinal;
    std::vector<double> core_both;
    std::vector<double> core_multibody;
    CoreFigures core;
    for (int r = 1; r <= options.repeat; ++r) {
      core = plant_core_cost(options);
      core_longitudinal.push_back(core.longitudinal_only_us);
      core_both.push_back(core.with_multibody_us);
      core_multibody.push_back(core.multibody_us);
      std::cerr << "repetition " << r << ": plant core " << core.longitudinal_only_us
                << " us/step longitudinal only, " << core.with_multibody_us
                << " us/step with the multibody model (" << core.multibody_us << " us multibody)\n";
    }
    std::cout << std::fixed << std::setprecision(1);
    std::cout << "ifom_bench: plant physics in-process (reference vehicle, full load, reference "
                 "trip A-B, "
              << core.simulated_s << " s simulated, 10 ms steps), medians of " << options.repeat
              << " repetitions\n"
              << "| plant | wall time per 10 ms step [us] | per simulated second [ms] |\n"
              << "|---|---:|---:|\n"
              << "| longitudinal only (LongitudinalPlant) | " << median(core_longitudinal) << " | "
              << std::setprecision(2) << median(core_longitudinal) / 10.0 << std::setprecision(1)
              << " |\n"
              << "| longitudinal + multibody (VehiclePlant) | " << median(core_both) << " | "
              << std::setprecision(2) << median(core_both) / 10.0 << std::setprecision(1) << " |\n"
              << "| of which the multibody model | " << median(core_multibody) << " | "
              << std::setprecision(2) << median(core_multibody) / 10.0 << std::setprecision(1)
              << " |\n"
              << "multibody substeps in the trip: " << core.multibody_substeps << " ("
              << std::setprecision(2)
              << static_cast<double>(core.multibody_substeps) / (core.simulated_s / 0.01)
              << " per 10 ms step), contact mode changes: " << core.multibody_mode_changes << "\n\n"
              << std::setprecision(1);
    if (options.core_only) {
      return 0;
    }
    // Ratios to the baseline (another build, another placement, or both), taken within
    // each repetition: round trip, scenarios.
    const Setup setup{options.build_dir, options.placement};
    std::optional<Setup> baseline_setup;
    if (options.baseline_build_dir || options.baseline_placement) {
      baseline_setup = Setup{options.baseline_build_dir.value_or(options.build_dir),
                             options.baseline_placement.value_or(options.placement)};
    }
    std::vector<double> rtt_speedups;
    std::map<std::string, std::vector<double>> speedups;
    // The observers' cost: wall time per step with / without, per repetition.
    std::vector<std::pair<std::string, std::string>> observers; // name, launcher option
    if (options.record) {
      observers.emplace_back("record", " --record");
    }
    if (options.record_bus) {
      observers.emplace_back("record-bus", " --record-bus");
    }
    if (options.statistics) {
      observers.emplace_back("statistics", " --statistics");
    }
    std::map<std::pair<std::string, std::string>, std::vector<double>> observer_costs;
    for (int r = 1; r <= options.repeat; ++r) {
      const double rtt = round_trip_us(options, setup);
      rtts.push_back(rtt);
      std::cerr << "repetition " << r << ": round trip " << rtt << " us";
      std::optional<double> baseline_rtt;
      if (baseline_setup) {
        baseline_rtt = round_trip_us(options, *baseline_setup);
        rtt_speedups.push_back(*baseline_rtt / rtt);
        std::cerr << " (baseline " << *baseline_rtt << " us)";
      }
      for (const auto &name : options.scenarios) {
        const auto figures = run_scenario(options, setup, name, r, "");
        per_scenario[name].push_back(figures);
        ratios[name].push_back(figures.us_per_step / rtt);
        std::cerr << ", " << name << " " << figures.us_per_step << " us/step";
        if (baseline_setup) {
          const auto baseline = run_scenario(options, *baseline_setup, name, r, "-baseline");
          speedups[name].push_back(baseline.us_per_step / figures.us_per_step);
          std::cerr << " (baseline " << baseline.us_per_step << ")";
        }
        for (const auto &[observer, option] : observers) {
          const auto with = run_scenario(options, setup, name, r, "-" + observer, option);
          observer_costs[{observer, name}].push_back(with.us_per_step / figures.us_per_step);
          std::cerr << " (" << observer << " " << with.us_per_step << ")";
        }
      }
      std::cerr << "\n";
    }
    std::cout << "ifom_bench: medians of " << options.repeat << " repetitions\n"
              << "DDS round trip (2 processes, VehicleState, step_data QoS): " << median(rtts)
              << " us\n\n"
              << "| scenario | wall time per step [us] | real-time factor [sim s / wall s] | "
                 "per-step cost / round trip | peak memory plant / vobc / ats / oc [MiB] | "
                 "plant physics per step, longitudinal / multibody [us] |\n"
              << "|---|---:|---:|---:|---|---|\n";
    for (const auto &name : options.scenarios) {
      std::vector<double> us, rtf, longitudinal, multibody;
      std::map<std::string, std::vector<double>> memory;
      for (const auto &f : per_scenario[name]) {
        us.push_back(f.us_per_step);
        rtf.push_back(f.real_time_factor);
        longitudinal.push_back(f.plant_longitudinal_us);
        multibody.push_back(f.plant_multibody_us);
        for (const auto &[kind, kB] : f.peak_kB) {
          memory[kind].push_back(kB / 1024.0);
        }
      }
      std::cout << "| " << name << " | " << median(us) << " | " << median(rtf) << " | "
                << std::setprecision(2) << median(ratios[name]) << std::setprecision(1) << " | ";
      const char *kinds[] = {"plant", "vobc", "ats", "oc"};
      for (int k = 0; k < 4; ++k) {
        std::cout << (k ? " / " : "") << (memory.count(kinds[k]) ? median(memory[kinds[k]]) : 0.0);
      }
      std::cout << " | " << median(longitudinal) << " / " << median(multibody) << " |\n";
    }
    if (baseline_setup) {
      std::cout << "\nagainst the baseline (build " << baseline_setup->build_dir.string()
                << ", --placement " << baseline_setup->placement << ")"
                << " (baseline cost / this cost, medians of the per-repetition ratios):\n"
                << "| figure | speed-up |\n|---|---:|\n"
                << std::setprecision(2) << "| DDS round trip | " << median(rtt_speedups) << " |\n";
      for (const auto &name : options.scenarios) {
        std::cout << "| " << name << ", wall time per step | " << median(speedups[name]) << " |\n";
      }
    }
    if (!observers.empty()) {
      std::cout << "\nobservers' cost (wall time per step with / without, medians of the "
                   "per-repetition ratios):\n| scenario | observer | ratio |\n|---|---|---:|\n"
                << std::setprecision(3);
      for (const auto &name : options.scenarios) {
        for (const auto &[observer, option] : observers) {
          std::cout << "| " << name << " | " << observer << " | "
                    << median(observer_costs[{observer, name}]) << " |\n";
        }
      }
    }
  } catch (const std::exception &error) {
    std::cerr << "ifom_bench: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
