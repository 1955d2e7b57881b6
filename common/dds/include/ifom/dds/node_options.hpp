// Command-line options shared by every node executable (ats, oc, vobc, vehicle_plant).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ifom::dds {

struct NodeOptions {
  std::filesystem::path scenario_file;
  std::string vehicle_id;           // vobc and vehicle_plant only
  int domain_id{0};                 // from --domain or IFOM_DOMAIN_ID
  std::filesystem::path qos_file;   // XML QoS profiles
  std::filesystem::path output_dir; // where a node writes its recordings ("" = none)
  double rate{0.0};            // paced mode: sim seconds per wall second, 0 = as fast as possible
  double step_timeout_s{10.0}; // wall time an input of a running step may take [s]
  double startup_timeout_s{60.0}; // wall time for discovery and the first inputs [s]
};

// Whether a node is on the step's critical path (plant, VOBC) or only follows it
// (ATS, OC). Observers wait twice as long, so that when a vehicle's process stops
// answering, its partner (which waits for it first) reports the fault and names it.
enum class NodeRole { vehicle, observer };

// Wall time a node waits for the inputs of `step`: the startup timeout for step 0
// (discovery), the step timeout afterwards (doubled for observers) [s].
double input_timeout_s(const NodeOptions &options, std::uint32_t step, NodeRole role);

// Parses argv. `needs_vehicle`: --vehicle is mandatory. On --help prints usage and
// exits 0; on a bad option prints the problem and usage to stderr and exits 64.
NodeOptions parse_node_options(int argc, char **argv, const std::string &program,
                               const std::string &purpose, bool needs_vehicle);

// Domain id from the command line value if given, else IFOM_DOMAIN_ID, else 0.
// Throws std::invalid_argument for a value outside 0..232.
int resolve_domain_id(const std::optional<std::string> &cli_value);

} // namespace ifom::dds
