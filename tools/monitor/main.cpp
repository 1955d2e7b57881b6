// ifom_monitor: the live operator view of a run (tools/monitor/README.md).
//
//   ifom_monitor RUN_DIR [--once] [--timeout S] [--interval S] [--events N]
//   ifom_monitor --domain N --scenario FILE [...]
//
// Follows the run on its DDS domain as an extra participant that no node waits for and
// shows, refreshed every --interval seconds of wall time, the fleet table, Kp and Kc
// per direction and the latest events; the screen is cleared between snapshots when
// stdout is a terminal. Ends on SIGINT/SIGTERM and when the run ends. --once waits
// (--timeout) until every vehicle's state and order (with supervision also the ATS's
// first capacity judgment) have come, prints one snapshot and ends.
// Exit status: 0 done (the run finished, a snapshot printed, or stopped by a signal);
// 2 bad input (run folder, scenario); 3 --once without a complete snapshot in --timeout,
// or the run ended with a fault or without finishing; 4 DDS error; 64 bad command line.
#include "ifom/common/cli.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/dds/lockstep.hpp"
#include "node/monitor_bus.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitNotSeen = 3;
constexpr int kExitDds = 4;
constexpr double kMaxWait_s = 3600.0; // longer than any start-up: a typing error [s]
constexpr double kMinInterval_s = 0.05;
// How often the waits look at the stop request and the bus (wall time) [s].
constexpr auto kPoll = std::chrono::milliseconds(50);
constexpr const char *kClearScreen = "\033[H\033[2J";

std::optional<std::string> first_line(const fs::path &file) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) {
    return std::nullopt;
  }
  return line;
}

// The scenario of a run folder: the launcher names the file it ran in scenario_path.txt
// (its copy scenario.yaml names the line and vehicle files relative to the original).
fs::path run_scenario(const fs::path &run) {
  if (const auto named = first_line(run / "scenario_path.txt")) {
    return *named;
  }
  return run / "scenario.yaml";
}

// Waits `duration` of wall time; false when a stop was requested meanwhile.
bool pause(std::chrono::duration<double> duration) {
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(duration);
  while (Clock::now() < until) {
    if (ifom::dds::stop_requested()) {
      return false;
    }
    std::this_thread::sleep_for(kPoll);
  }
  return !ifom::dds::stop_requested();
}

} // namespace

int main(int argc, char **argv) {
  std::string run_dir;
  std::string scenario_file;
  int domain = 0;
  bool once = false;
  double timeout_s = 30.0;
  double interval_s = 0.5;
  std::size_t event_lines = 8;
  ifom::cli::CommandLine command_line(
      "ifom_monitor",
      "The live operator view of a run: the fleet (mode, formation and place, track, position "
      "or station, speed, load), Kp and Kc per direction and the latest events, refreshed in "
      "wall time; an extra DDS participant that no node waits for.\n"
      "Exit status: 0 done; 2 bad input; 3 no complete snapshot (--once), or the run ended "
      "with a fault or unfinished; 4 DDS error; 64 usage.");
  CLI::App &app = command_line.app();
  CLI::Option *domain_option =
      command_line.add_run_dir(run_dir, domain, ", its scenario_path.txt the scenario");
  app.add_option("--scenario", scenario_file,
                 "the scenario the run was made from (default: the one RUN_DIR names)")
      ->type_name("FILE");
  app.add_flag("--once", once,
               "wait until every vehicle's state and order (and, with supervision, the ATS's first "
               "capacity judgment) have come, print one snapshot and end");
  command_line
      .add_unchecked_number("--timeout", timeout_s,
                            "--once: how long to wait for a complete snapshot, in (0, 3600] [s] "
                            "(default 30)")
      ->type_name("S");
  command_line
      .add_unchecked_number("--interval", interval_s,
                            "wall time between snapshots, in [0.05, 3600] [s] (default 0.5)")
      ->type_name("S");
  command_line.add_integer("--events", event_lines, "latest events shown (default 8)")
      ->type_name("N");
  if (const auto status = command_line.parse(argc, argv, ifom::cli::kExitUsage, kExitBadInput)) {
    return *status;
  }
  if (run_dir.empty() && (domain_option->count() == 0 || scenario_file.empty())) {
    std::cerr << "ifom_monitor: give a RUN_DIR, or --domain (or $IFOM_DOMAIN_ID) and --scenario\n\n"
              << app.help();
    return ifom::cli::kExitUsage;
  }
  if (!(timeout_s > 0.0 && timeout_s <= kMaxWait_s)) {
    std::cerr << "error: --timeout " << timeout_s << " s: must be in (0, 3600] s\n";
    return kExitBadInput;
  }
  if (!(interval_s >= kMinInterval_s && interval_s <= kMaxWait_s)) {
    std::cerr << "error: --interval " << interval_s << " s: must be in [0.05, 3600] s\n";
    return kExitBadInput;
  }
  const fs::path run = run_dir;
  if (!run_dir.empty()) {
    if (!ifom::cli::take_run_domain(run, *domain_option, domain)) {
      return kExitBadInput;
    }
    if (scenario_file.empty()) {
      scenario_file = run_scenario(run).string();
    }
    if (const auto ended = first_line(run / "status.txt")) {
      std::cerr << "error: the run in " << run.string() << " has ended (" << *ended << ")\n";
      return kExitNotSeen;
    }
  }
  ifom::config::Scenario scenario;
  try {
    scenario = ifom::config::load_scenario(scenario_file);
  } catch (const std::exception &error) {
    std::cerr << "error: " << error.what() << "\n";
    return kExitBadInput;
  }

  ifom::dds::install_stop_handlers();
  try {
    ifom::monitor::MonitorBus bus(scenario, domain, IFOM_QOS_PROFILES, event_lines);
    if (once) {
      const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                               std::chrono::duration<double>(timeout_s));
      while (!bus.missing().empty() && Clock::now() < deadline) {
        if (!pause(kPoll)) {
          return kExitOk; // stopped by a signal
        }
      }
      if (const auto missing = bus.missing(); !missing.empty()) {
        std::cerr << "error: within " << timeout_s << " s on domain " << domain
                  << " (is the run on that domain?) nothing came of:";
        for (const auto &what : missing) {
          std::cerr << ' ' << what;
        }
        std::cerr << "\n";
        return kExitNotSeen;
      }
      std::cout << bus.render() << std::flush;
      return kExitOk;
    }
    const bool terminal = isatty(STDOUT_FILENO) == 1;
    const std::chrono::duration<double> interval(interval_s);
    while (true) {
      const ifom::monitor::RunState state = bus.run_state();
      // The launcher writes status.txt when every process of the run has stopped.
      const auto launcher_status = run_dir.empty() ? std::nullopt : first_line(run / "status.txt");
      const bool ended = state.kind != ifom::monitor::RunState::Kind::running || bus.run_left() ||
                         launcher_status.has_value();
      std::cout << (terminal ? kClearScreen : "") << bus.render() << (terminal ? "" : "\n")
                << std::flush;
      if (ended) {
        if (state.kind == ifom::monitor::RunState::Kind::finished ||
            launcher_status == "completed") {
          std::cout << "ifom_monitor: the run finished\n";
          return kExitOk;
        }
        std::cout << "ifom_monitor: the run ended "
                  << (state.kind == ifom::monitor::RunState::Kind::fault
                          ? "with a fault: " + state.detail
                      : launcher_status ? "(" + *launcher_status + ")"
                                        : std::string("before every participant finished"))
                  << "\n";
        return kExitNotSeen;
      }
      if (!pause(interval)) {
        return kExitOk;
      }
    }
  } catch (const ifom::dds::DdsError &error) {
    std::cerr << "error: " << error.what() << "\n";
    return kExitDds;
  }
}
