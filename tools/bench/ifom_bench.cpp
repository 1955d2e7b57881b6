// ifom_bench: the simulator's speed, measured in one run on this machine.
//
// 1. the raw Fast DDS round trip between two processes (ifom_pingpong, the lock-step
//    QoS and the VehicleState type);
// 2. the wall time per simulated step of the one-vehicle scenario, the three-vehicle
//    SVOM scenario and the three- and eight-vehicle formations (IFOM), run as real
//    processes by the launcher (each plant times its step loop from its first command
//    on, so discovery is excluded);
// 3. the peak resident memory of each kind of process (each node logs its own).
// Every figure is repeated --repeat times and the median is printed, with the per-step
// cost as a multiple of the round trip measured in the same repetition.
#include "ifom/dds/domain_lock.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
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
  std::vector<std::string> scenarios{"one_vehicle", "three_vehicle_svom", "three_vehicle_ifom",
                                     "eight_vehicle_ifom"};
};

void usage(std::ostream &out) {
  out << "usage: ifom_bench [--repeat N] [--samples N] [--build-dir DIR] [--scenario NAME]...\n"
         "Measures the DDS round trip, the wall time per simulated step of scenarios run as\n"
         "real processes, and the peak memory per kind of process; prints medians of N\n"
         "repetitions (default 3). Scenarios are names under scenarios/ (default:\n"
         "one_vehicle three_vehicle_svom three_vehicle_ifom eight_vehicle_ifom).\n";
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

double round_trip_us(const Options &options) {
  auto domain = ifom::dds::DomainLock::acquire();
  const std::string out = capture((options.build_dir / "tools/pingpong/ifom_pingpong").string() +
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
  std::map<std::string, double> peak_kB; // by kind: plant, vobc, ats, oc
};

ScenarioFigures run_scenario(const Options &options, const std::string &name, int repetition) {
  const fs::path run = options.build_dir / "bench" / (name + "-" + std::to_string(repetition));
  fs::remove_all(run);
  capture("bash " + (options.source_dir / "launch_scripts/run_scenario.sh").string() + " " +
          (options.source_dir / "scenarios" / (name + ".yaml")).string() + " --no-report --out " +
          run.string() + " --build-dir " + options.build_dir.string() + " 2>&1");
  ScenarioFigures figures;
  const std::regex step_loop("step loop: [0-9]+ steps in [0-9.eE+-]+ s wall time \\(([0-9.eE+-]+) "
                             "us per step, real-time factor ([0-9.eE+-]+)\\)");
  const std::regex memory("peak resident memory ([0-9]+) kB");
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
    for (int r = 1; r <= options.repeat; ++r) {
      const double rtt = round_trip_us(options);
      rtts.push_back(rtt);
      std::cerr << "repetition " << r << ": round trip " << rtt << " us";
      for (const auto &name : options.scenarios) {
        const auto figures = run_scenario(options, name, r);
        per_scenario[name].push_back(figures);
        ratios[name].push_back(figures.us_per_step / rtt);
        std::cerr << ", " << name << " " << figures.us_per_step << " us/step";
      }
      std::cerr << "\n";
    }
    std::cout << std::fixed << std::setprecision(1);
    std::cout << "ifom_bench: medians of " << options.repeat << " repetitions\n"
              << "DDS round trip (2 processes, VehicleState, step_data QoS): " << median(rtts)
              << " us\n\n"
              << "| scenario | wall time per step [us] | real-time factor [sim s / wall s] | "
                 "per-step cost / round trip | peak memory plant / vobc / ats / oc [MiB] |\n"
              << "|---|---:|---:|---:|---|\n";
    for (const auto &name : options.scenarios) {
      std::vector<double> us, rtf;
      std::map<std::string, std::vector<double>> memory;
      for (const auto &f : per_scenario[name]) {
        us.push_back(f.us_per_step);
        rtf.push_back(f.real_time_factor);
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
      std::cout << " |\n";
    }
  } catch (const std::exception &error) {
    std::cerr << "ifom_bench: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
