// Command-line options shared by every node executable (ats, oc, vobc, vehicle_plant).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ifom::dds {

struct NodeOptions {
  std::filesystem::path scenario_file;
  std::string vehicle_id;           // vobc and vehicle_plant only
  int domain_id{0};                 // from --domain or IFOM_DOMAIN_ID
  std::filesystem::path qos_file;   // XML QoS profiles
  std::filesystem::path output_dir; // where a node writes its recordings ("" = none)
  // where the node's participants write their tap files for ifom_record ("" = none;
  // set_tap_directory in participant.hpp)
  std::filesystem::path tap_dir;
  // a file that exists while the process waits longer than kBeaconAfter for an input
  // (lockstep.hpp, set_wait_beacon; "" = none; the launcher gives <run>/waits/<process>)
  std::filesystem::path wait_beacon;
  double rate{0.0};            // paced mode: sim seconds per wall second, 0 = as fast as possible
  double step_timeout_s{10.0}; // wall time an input of a running step may take [s]
  double startup_timeout_s{60.0}; // wall time for discovery and the first inputs [s]
  // plant only: hold a step while ifom_record is further behind than this (0: never)
  // [steps] (recorder_gate.hpp)
  std::uint32_t recorder_lag_steps{0};
  // ATS and OC: the journal of every cycle's inputs (oc/README.md, "Restart"; "" = none),
  // and whether to resume the run from it (a restart) rather than start anew
  std::filesystem::path journal_file;
  bool resume{false};
  // when the options were made (at the process's start): the startup window runs from here
  std::chrono::steady_clock::time_point started{std::chrono::steady_clock::now()};
};

// Whether a node is on the step's critical path (plant, VOBC) or only follows it
// (ATS, OC). Observers wait twice as long, so that when a vehicle's process stops
// answering, its partner (which waits for it first) reports the fault and names it.
enum class NodeRole { vehicle, observer };

// Wall time a node waits for the inputs of `step` [s]: the startup timeout for step 0
// (discovery); afterwards the step timeout (doubled for observers), plus what is left of
// the startup window counted from options.started. The inputs of step 1 come from
// processes that may still be discovering their own inputs of step 0 (every process has
// the same startup window, and discovery of 100 participants takes minutes in Fast DDS
// 2.9, docs/performance.md), so a node that is through step 0 early must not call them
// silent after one step timeout.
double input_timeout_s(const NodeOptions &options, std::uint32_t step, NodeRole role);

// Which node a process is: the vehicle's nodes need --vehicle; the plant, which
// starts every step, also takes --recorder-lag; the wayside nodes, which can be
// restarted, take --journal and --resume.
enum class NodeKind { wayside, vobc, plant };

// Whether a node serves one vehicle (takes --vehicle; its participant is <role>.<id>).
constexpr bool serves_vehicle(NodeKind kind) {
  return kind == NodeKind::vobc || kind == NodeKind::plant;
}

// Parses argv (ifom/common/cli.hpp). On --help or --version prints it and exits 0; on a
// bad option prints the problem and usage to stderr and exits 64.
NodeOptions parse_node_options(int argc, char **argv, const std::string &program,
                               const std::string &purpose, NodeKind kind);

} // namespace ifom::dds
