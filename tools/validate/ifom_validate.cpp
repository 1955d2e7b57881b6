// ifom_validate <scenario.yaml>: loads a scenario with every file it names, checks
// every rule of docs/configuration.md and prints a summary.
// Exit codes: 0 valid, 2 invalid configuration, 64 wrong usage (EX_USAGE),
// 70 internal error (EX_SOFTWARE).
#include "ifom/common/scenario_loader.hpp"

#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <string>

namespace {

constexpr int exit_valid = 0;
constexpr int exit_invalid = 2;
constexpr int exit_usage = 64;
constexpr int exit_internal = 70; // EX_SOFTWARE
constexpr double kmh_per_mps = 3.6;

void print_usage(std::ostream &out) {
  out << "usage: ifom_validate [--vehicle-ids | --name] <scenario.yaml>\n"
         "Loads the scenario and the line, controller, vehicle and speed-curve files it\n"
         "names, validates them and prints a summary.\n"
         "  --vehicle-ids  print only the vehicle ids, one per line (for scripts)\n"
         "  --name         print only the scenario name (for scripts)\n"
         "exit status: 0 valid, 2 invalid (message 'error: <file>: <field>: <message>'),\n"
         "64 wrong usage.\n";
}

const char *profile_name(ifom::config::DrivingProfile p) {
  return p == ifom::config::DrivingProfile::ato ? "ato" : "speed_curve";
}

void print_summary(const ifom::config::Scenario &s) {
  std::cout << std::fixed << std::setprecision(1);
  std::cout << "scenario " << s.name << " (" << s.source_file << "): valid\n"
            << "  " << s.description << "\n"
            << "line " << s.line.id << ": " << s.line.length_m << " m, line speed "
            << s.line.line_speed_limit_mps * kmh_per_mps << " km/h, " << s.line.curves.size()
            << " curves, " << s.line.gradients.size() << " gradients, " << s.line.tunnels.size()
            << " tunnels, " << s.line.speed_limits.size() << " speed limits, "
            << s.line.switches.size() << " switches, " << s.line.sections.size() << " sections\n"
            << "stations:";
  for (const auto &st : s.line.stations) {
    std::cout << ' ' << st.id << '@' << st.stopping_point_m << "m";
  }
  std::cout << "\nvehicles:\n";
  for (const auto &v : s.vehicles) {
    std::cout << "  " << v.id << ": " << v.params.type_id << ", mass "
              << v.params.empty_mass_kg + v.load_kg << " kg (load " << v.load_kg << " kg), ";
    if (v.parked) {
      std::cout << "parked (inactive until the ATS dispatches it)";
    } else {
      std::cout << v.start_station << " -> " << v.destination_station << ", departs "
                << v.departure_time_s << " s, " << profile_name(v.profile);
    }
    std::cout << ", front at " << v.initial_position_m << " m";
    if (v.initial_track_id != s.line.main_track_id) {
      std::cout << " on " << v.initial_track_id;
    }
    if (v.emergency_stop_at_s) {
      std::cout << ", emergency stop at " << *v.emergency_stop_at_s << " s";
    }
    std::cout << "\n";
  }
  for (const auto &f : s.formations) {
    std::cout << "formation " << f.id << " (front to back):";
    for (const auto &member : f.members) {
      std::cout << ' ' << member;
    }
    std::cout << "\n";
  }
  std::cout << std::setprecision(3) << "run: " << s.duration_s << " s at " << s.period_s
            << " s = " << s.final_step() << " steps, seed " << s.seed << "\n";
}

} // namespace

int main(int argc, char **argv) {
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    print_usage(std::cout);
    return exit_valid;
  }
  enum class Output { summary, vehicle_ids, name } output = Output::summary;
  if (argc == 3 && std::string(argv[1]) == "--vehicle-ids") {
    output = Output::vehicle_ids;
  } else if (argc == 3 && std::string(argv[1]) == "--name") {
    output = Output::name;
  } else if (argc != 2 || std::string(argv[1]).rfind("-", 0) == 0) {
    print_usage(std::cerr);
    return exit_usage;
  }
  try {
    const auto scenario = ifom::config::load_scenario(argv[argc - 1]);
    if (output == Output::vehicle_ids) {
      for (const auto &vehicle : scenario.vehicles) {
        std::cout << vehicle.id << "\n";
      }
    } else if (output == Output::name) {
      std::cout << scenario.name << "\n";
    } else {
      print_summary(scenario);
    }
  } catch (const ifom::config::ConfigError &e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_invalid;
  } catch (const std::exception &e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return exit_internal;
  }
  return exit_valid;
}
