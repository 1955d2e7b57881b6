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
#include "ifom/common/scenario_loader.hpp"
#include "ifom/dds/domain_lock.hpp"
#include "ifom/plant/plant.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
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
  std::vector<std::string> scenarios{"one_vehicle", "three_vehicle_svom", "three_vehicle_ifom",
                                     "eight_vehicle_ifom", "two_track_day"};
};

void usage(std::ostream &out) {
  out << "usage: ifom_bench [--repeat N] [--samples N] [--build-dir DIR] [--scenario NAME]...\n"
         "                  [--core-only] [--baseline-build DIR]\n"
         "Measures the DDS round trip, the wall time per simulated step of scenarios run as\n"
         "real processes, and the peak memory per kind of process; prints medians of N\n"
         "repetitions (default 3). Scenarios are names under scenarios/ (default:\n"
         "one_vehicle three_vehicle_svom three_vehicle_ifom eight_vehicle_ifom two_track_day;\n"
         "two_track_day runs without its forecast replay, so without regrouping).\n"
         "--baseline-build DIR: also measures the round trip and the scenarios with the\n"
         "programs of DIR (another build) in each repetition and prints the ratios.\n"
         "Also times the plant's physics in-process (longitudinal only, and with the\n"
         "multibody model) on the reference trip; --core-only runs only that.\n";
}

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

double round_trip_us(const Options &options, const fs::path &build_dir) {
  auto domain = ifom::dds::DomainLock::acquire();
  const std::string out = capture((build_dir / "tools/pingpong/ifom_pingpong").string() +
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
  double real_time_factor{};
  double plant_longitudinal_us{}; // per step, the slowest plant's
  double plant_multibody_us{};
  std::map<std::string, double> peak_kB; // by kind: plant, vobc, ats, oc
};

// The run folder is build/bench/<name>-<repetition><suffix>.
ScenarioFigures run_scenario(const Options &options, const fs::path &build_dir,
                             const std::string &name, int repetition, const std::string &suffix) {
  const fs::path run =
      options.build_dir / "bench" / (name + "-" + std::to_string(repetition) + suffix);
  fs::remove_all(run);
  capture("bash " + (options.source_dir / "launch_scripts/run_scenario.sh").string() + " " +
          (options.source_dir / "scenarios" / (name + ".yaml")).string() + " --no-report --out " +
          run.string() + " --build-dir " + build_dir.string() + " 2>&1");
  ScenarioFigures figures;
  const std::regex step_loop("step loop: [0-9]+ steps in [0-9.eE+-]+ s wall time \\(([0-9.eE+-]+) "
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
        figures.us_per_step = std::max(figures.us_per_step, std::stod(match[1]));
        figures.real_time_factor = figures.real_time_factor == 0.0
                                       ? std::stod(match[2])
                                       : std::min(figures.real_time_factor, std::stod(match[2]));
      } else if (std::regex_search(line, match, physics)) {
        figures.plant_longitudinal_us =
            std::max(figures.plant_longitudinal_us, std::stod(match[1]));
        figures.plant_multibody_us = std::max(figures.plant_multibody_us, std::stod(match[2]));
      } else if (std::regex_search(line, match, memory)) {
        figures.peak_kB[kind] = std::max(figures.peak_kB[kind], std::stod(match[1]));
      }
    }
  }
  if (figures.us_per_step == 0.0) {
    throw std::runtime_error("no step-loop figure in the plant logs of " + run.string());
  }
  return figures;
}

// The reference leader's speed curve, v(t) piecewise linear [s, m/s].
struct SpeedCurve {
  std::vector<double> time_s;
  std::vector<double> speed_mps;
  double at(double t_s) const {
    if (t_s >= time_s.back()) {
      return speed_mps.back();
    }
    const auto it = std::upper_bound(time_s.begin(), time_s.end(), t_s);
    const auto i = static_cast<std::size_t>(it - time_s.begin());
    const double f = (t_s - time_s[i - 1]) / (time_s[i] - time_s[i - 1]);
    return speed_mps[i - 1] + f * (speed_mps[i] - speed_mps[i - 1]);
  }
};

SpeedCurve read_speed_curve(const fs::path &file) {
  std::ifstream in(file);
  SpeedCurve curve;
  std::string line;
  std::getline(in, line); // header time_s,speed_mps
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma == std::string::npos) {
      continue;
    }
    curve.time_s.push_back(std::stod(line.substr(0, comma)));
    curve.speed_mps.push_back(std::stod(line.substr(comma + 1)));
  }
  if (curve.time_s.size() < 2) {
    throw std::runtime_error(file.string() + ": no speed curve");
  }
  return curve;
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
  const SpeedCurve curve = read_speed_curve(options.source_dir / "data/curves/leader_A_to_B.csv");
  const ifom::config::Environment env;
  const double load_kg = vehicle.max_payload_kg;
  const double start_m = 200.0; // station A
  const double period_s = 0.01;
  const double effective_mass_kg = vehicle.rotating_mass_factor * (vehicle.empty_mass_kg + load_kg);
  const double speed_gain_per_s = 1.0;
  const auto steps = static_cast<int>(curve.time_s.back() / period_s);
  const auto demand_at = [&](int k, double v_mps) {
    const double t = k * period_s;
    const double a = (curve.at(t + period_s) - curve.at(t)) / period_s +
                     speed_gain_per_s * (curve.at(t) - v_mps);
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
  bool scenarios_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--help" || arg == "-h") {
      usage(std::cout);
      return 0;
    } else if (arg == "--repeat" && has_value) {
      options.repeat = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--samples" && has_value) {
      options.samples = std::max(100, std::atoi(argv[++i]));
    } else if (arg == "--build-dir" && has_value) {
      options.build_dir = argv[++i];
    } else if (arg == "--scenario" && has_value) {
      if (!scenarios_given) {
        options.scenarios.clear();
        scenarios_given = true;
      }
      options.scenarios.emplace_back(argv[++i]);
    } else if (arg == "--core-only") {
      options.core_only = true;
    } else if (arg == "--baseline-build" && has_value) {
      options.baseline_build_dir = argv[++i];
    } else {
      std::cerr << "ifom_bench: bad argument '" << arg << "'\n";
      usage(std::cerr);
      return 64;
    }
  }
  try {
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
    // Ratios to the baseline build, taken within each repetition: round trip, scenarios.
    std::vector<double> rtt_speedups;
    std::map<std::string, std::vector<double>> speedups;
    for (int r = 1; r <= options.repeat; ++r) {
      const double rtt = round_trip_us(options, options.build_dir);
      rtts.push_back(rtt);
      std::cerr << "repetition " << r << ": round trip " << rtt << " us";
      std::optional<double> baseline_rtt;
      if (options.baseline_build_dir) {
        baseline_rtt = round_trip_us(options, *options.baseline_build_dir);
        rtt_speedups.push_back(*baseline_rtt / rtt);
        std::cerr << " (baseline " << *baseline_rtt << " us)";
      }
      for (const auto &name : options.scenarios) {
        const auto figures = run_scenario(options, options.build_dir, name, r, "");
        per_scenario[name].push_back(figures);
        ratios[name].push_back(figures.us_per_step / rtt);
        std::cerr << ", " << name << " " << figures.us_per_step << " us/step";
        if (options.baseline_build_dir) {
          const auto baseline =
              run_scenario(options, *options.baseline_build_dir, name, r, "-baseline");
          speedups[name].push_back(baseline.us_per_step / figures.us_per_step);
          std::cerr << " (baseline " << baseline.us_per_step << ")";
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
    if (options.baseline_build_dir) {
      std::cout << "\nagainst the baseline build " << options.baseline_build_dir->string()
                << " (baseline cost / this build's cost, medians of the per-repetition ratios):\n"
                << "| figure | speed-up |\n|---|---:|\n"
                << std::setprecision(2) << "| DDS round trip | " << median(rtt_speedups) << " |\n";
      for (const auto &name : options.scenarios) {
        std::cout << "| " << name << ", wall time per step | " << median(speedups[name]) << " |\n";
      }
    }
  } catch (const std::exception &error) {
    std::cerr << "ifom_bench: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
