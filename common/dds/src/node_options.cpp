#include "ifom/dds/node_options.hpp"

#include "ifom/common/cli.hpp"

#include <algorithm>
#include <cstdlib>

namespace ifom::dds {
namespace {

constexpr double kObserverTimeoutFactor = 2.0;

} // namespace

double input_timeout_s(const NodeOptions &options, std::uint32_t step, NodeRole role) {
  if (step == 0) {
    return options.startup_timeout_s;
  }
  const double step_s = role == NodeRole::observer ? kObserverTimeoutFactor * options.step_timeout_s
                                                   : options.step_timeout_s;
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - options.started;
  return step_s + std::max(0.0, options.startup_timeout_s - elapsed.count());
}

NodeOptions parse_node_options(int argc, char **argv, const std::string &program,
                               const std::string &purpose, NodeKind kind) {
  NodeOptions options;
  options.qos_file = IFOM_DEFAULT_QOS_FILE;
  cli::CommandLine command_line(program, purpose);
  CLI::App &app = command_line.app();
  app.add_option("--scenario", options.scenario_file, "scenario YAML (validated at start-up)")
      ->required()
      ->type_name("FILE");
  if (serves_vehicle(kind)) {
    app.add_option("--vehicle", options.vehicle_id, "vehicle this process serves (e.g. V1)")
        ->required()
        ->type_name("ID");
  }
  command_line.add_domain(options.domain_id);
  app.add_option("--qos", options.qos_file,
                 "QoS profiles XML (default: the repository's config/qos_profiles.xml)")
      ->type_name("FILE");
  app.add_option("--out", options.output_dir, "folder for this process's recordings")
      ->type_name("DIR");
  app.add_option("--tap", options.tap_dir,
                 "append every lock-step sample this process writes to DIR/<participant>.tap, "
                 "for ifom_record to merge (the launcher's --record gives <run>/tap)")
      ->type_name("DIR");
  app.add_option("--wait-beacon", options.wait_beacon,
                 "a file that exists while this process has waited more than 1 s for an "
                 "input, after its first step (the launcher's stall rule; default none)")
      ->type_name("FILE");
  command_line
      .add_number("--rate", options.rate,
                  "paced mode: R simulated seconds per wall second (1.0 = real time; default 0 = "
                  "as fast as lock-step allows)",
                  cli::Sign::non_negative)
      ->type_name("R");
  command_line
      .add_number("--step-timeout", options.step_timeout_s,
                  "wall seconds an input of a running step may take before the missing "
                  "participant is reported as a fault (default 10)",
                  cli::Sign::positive)
      ->type_name("S");
  command_line
      .add_number("--startup-timeout", options.startup_timeout_s,
                  "wall seconds for discovery and the first inputs (default 60)",
                  cli::Sign::positive)
      ->type_name("S");
  if (kind == NodeKind::plant) {
    app.add_option("--recorder-lag", options.recorder_lag_steps,
                   "hold a step while ifom_record has not stored the vehicle states of N steps "
                   "before it, so that it loses nothing (the launcher's --record-bus gives 500; "
                   "default 0 = never hold)")
        ->type_name("N");
  }
  if (kind == NodeKind::wayside) {
    app.add_option("--journal", options.journal_file,
                   "append every cycle's inputs to FILE, from which a restarted process "
                   "resumes (the launcher gives <run>/<process>.journal; default none)")
        ->type_name("FILE");
    app.add_flag("--resume", options.resume,
                 "resume the run of --journal's file after a restart: its cycles are "
                 "computed again without output, and the run goes on at the next cycle")
        ->needs("--journal");
  }
  if (const auto status = command_line.parse(argc, argv)) {
    std::exit(*status);
  }
  return options;
}

} // namespace ifom::dds
