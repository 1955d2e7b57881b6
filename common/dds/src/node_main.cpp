#include "ifom/dds/node_main.hpp"

#include "ifom/common/log.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/participant.hpp"

#include <iostream>

#include <sys/resource.h>

namespace ifom::dds {

int run_node_main(int argc, char **argv, const std::string &role, const std::string &purpose,
                  NodeKind kind,
                  const std::function<int(const NodeOptions &, const config::Scenario &,
                                          const std::string &participant_name)> &body) {
  const NodeOptions options = parse_node_options(argc, argv, role, purpose, kind);
  const bool needs_vehicle = serves_vehicle(kind);
  const std::string name = needs_vehicle ? role + "." + options.vehicle_id : role;
  log::set_participant(name);
  set_tap_directory(options.tap_dir, options.resume);
  set_wait_beacon(options.wait_beacon.string());
  install_stop_handlers();
  int status = exit_internal_error;
  try {
    const config::Scenario scenario = config::load_scenario(options.scenario_file);
    if (needs_vehicle) {
      scenario.vehicle(options.vehicle_id); // throws for an unknown id
    }
    log::info("domain " + std::to_string(options.domain_id) + ", scenario " + scenario.name + ", " +
              std::to_string(scenario.final_step()) + " steps of " +
              std::to_string(scenario.period_s) + " s");
    status = body(options, scenario, name);
  } catch (const config::ConfigError &error) {
    log::error(std::string("configuration: ") + error.what());
    status = exit_config_error;
  } catch (const std::out_of_range &error) {
    log::error(std::string("configuration: ") + error.what());
    status = exit_config_error;
  } catch (const DdsError &error) {
    log::error(std::string("DDS: ") + error.what());
    status = exit_dds_error;
  } catch (const std::exception &error) {
    log::error(std::string("internal error: ") + error.what());
    status = exit_internal_error;
  }
  flush_middleware_log();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  log::info("peak resident memory ", usage.ru_maxrss, " kB");
  log::info("exit status " + std::to_string(status));
  return status;
}

} // namespace ifom::dds
