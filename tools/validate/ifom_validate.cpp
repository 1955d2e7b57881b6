// ifom_validate <scenario.yaml>: loads a scenario with every file it names, checks
// every rule of docs/configuration.md, runs the start-up checks of the ATS, the OC and every
// vehicle's VOBC (ats::, oc::, vobc::check_startup: what would stop a process at start-up)
// and prints a summary. With
// --output-dir DIR it also checks that the run's recordings (at most
// Scenario::recording_estimate_bytes()) fit into the space free on DIR's file system, unless
// --allow-large-recordings. Exit codes: 0 valid, 2 invalid configuration, 64 wrong usage
// (EX_USAGE), 70 internal error (EX_SOFTWARE).
#include "ifom/ats/ats_core.hpp"
#include "ifom/common/cli.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/oc/startup.hpp"
#include "ifom/vobc/vobc.hpp"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace {

constexpr int exit_valid = 0;
constexpr int exit_invalid = 2;
constexpr int exit_internal = 70; // EX_SOFTWARE
constexpr double kmh_per_mps = 3.6;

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
  std::cout << "\n";
  if (s.service_plan) {
    const auto &plan = *s.service_plan;
    std::cout << "service plan " << plan.source_file << ": " << plan.bands.size() << " bands "
              << plan.bands.front().start_s << "-" << plan.bands.back().end_s
              << " s of day, fleet at the start up " << plan.up.fleet_at_start << ", down "
              << plan.down.fleet_at_start << ", " << plan.params.capacity_pax()
              << " passengers per vehicle\n";
  }
  std::cout << "vehicles:\n";
  for (const auto &v : s.vehicles) {
    std::cout << "  " << v.id << ": " << v.params.type_id << ", mass "
              << v.params.empty_mass_kg + v.load_kg << " kg (load " << v.load_kg << " kg), ";
    if (v.parked) {
      std::cout << "parked (inactive until the ATS dispatches it)";
    } else {
      std::cout << (v.start_station.empty() ? "track" : v.start_station) << " -> "
                << v.destination_station << ", departs " << v.departure_time_s << " s, "
                << profile_name(v.profile);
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

constexpr double kBytesPerGB = 1e9;

// The space free for an unprivileged writer on the file system of `dir`, or of its
// nearest existing parent; none if that cannot be found out [bytes].
std::optional<double> free_bytes(const std::filesystem::path &dir) {
  std::filesystem::path existing = std::filesystem::absolute(dir);
  std::error_code error;
  while (!std::filesystem::exists(existing, error) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  const auto space = std::filesystem::space(existing, error);
  if (error) {
    return std::nullopt;
  }
  return static_cast<double>(space.available);
}

// Empty if the recordings fit; otherwise what is wrong.
std::string recordings_problem(const ifom::config::Scenario &s, const std::filesystem::path &dir) {
  const auto available = free_bytes(dir);
  const double needed = s.recording_estimate_bytes();
  if (!available || needed <= *available) {
    return {};
  }
  std::ostringstream out;
  out << std::setprecision(3) << s.source_file << ": duration_s: the recordings of "
      << s.vehicles.size() << " vehicle(s) over " << s.final_step() << " steps may take up to "
      << needed / kBytesPerGB << " GB, more than the " << *available / kBytesPerGB
      << " GB free for " << dir.string()
      << "; shorten duration_s, free space, or give --allow-large-recordings";
  return out.str();
}

} // namespace

int main(int argc, char **argv) {
  ifom::cli::CommandLine command_line(
      "ifom_validate",
      "Loads the scenario and the line, controller, vehicle and speed-curve files it names, "
      "validates them and prints a summary.\n"
      "exit status: 0 valid, 2 invalid (message 'error: <file>: <field>: <message>'), 64 wrong "
      "usage, 70 internal error.");
  CLI::App &app = command_line.app();
  std::string scenario_file;
  std::optional<std::filesystem::path> output_dir;
  bool allow_large_recordings = false;
  app.add_option("scenario", scenario_file, "the scenario YAML")
      ->required()
      ->type_name("SCENARIO.yaml");
  bool print_ids = false;
  bool print_name = false;
  app.add_flag("--vehicle-ids", print_ids, "print only the vehicle ids, one per line (for scripts)")
      ->excludes(app.add_flag("--name", print_name, "print only the scenario name (for scripts)"));
  CLI::Option *dir =
      app.add_option("--output-dir", output_dir,
                     "also refuse a run whose recordings (1 KiB per vehicle and step at the most) "
                     "would not fit into the space free where DIR is (or would be) created")
          ->type_name("DIR");
  app.add_flag("--allow-large-recordings", allow_large_recordings, "with --output-dir: only warn")
      ->needs(dir);
  if (const auto status = command_line.parse(argc, argv)) {
    return *status;
  }
  enum class Output { summary, vehicle_ids, name } output = Output::summary;
  if (print_ids) {
    output = Output::vehicle_ids;
  } else if (print_name) {
    output = Output::name;
  }
  try {
    const auto scenario = ifom::config::load_scenario(scenario_file);
    ifom::ats::check_startup(scenario);
    ifom::oc::check_startup(scenario);
    for (const auto &vehicle : scenario.vehicles) {
      ifom::vobc::check_startup(scenario, vehicle);
    }
    if (output_dir) {
      if (const std::string problem = recordings_problem(scenario, *output_dir); !problem.empty()) {
        if (!allow_large_recordings) {
          std::cerr << "error: " << problem << "\n";
          return exit_invalid;
        }
        std::cerr << "warning: " << problem << " (given)\n";
      }
    }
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
