// The common body of every node's main(): options, scenario, error-to-exit-status.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/dds/node_options.hpp"
#include "ifom/dds/step_loop.hpp"

#include <functional>
#include <string>

namespace ifom::dds {

// Parses the options, loads and validates the scenario, names the process for the log
// ("<role>" or "<role>.<vehicle>"), installs the stop handlers and runs `body`.
// Returns the process exit status: body's result, exit_config_error for a bad
// scenario, exit_dds_error when DDS entities cannot be created, exit_internal_error
// for anything else thrown.
int run_node_main(int argc, char **argv, const std::string &role, const std::string &purpose,
                  NodeKind kind,
                  const std::function<int(const NodeOptions &, const config::Scenario &,
                                          const std::string &participant_name)> &body);

// Runs a node (`node.run()`) and then arms the teardown guard (guard_teardown) with its
// status, whatever ended the run (finished, a fault, a stop request): the deletion of the
// node's DDS entities, when the caller's temporary `node` is destroyed, can deadlock
// inside Fast DDS 2.9.1 on any of these paths. Use: return run_guarded(Node(...));
template <class Node> int run_guarded(Node &&node) {
  const int status = node.run();
  guard_teardown(status);
  return status;
}

} // namespace ifom::dds
