// The common body of every node's main(): options, scenario, error-to-exit-status.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/dds/node_options.hpp"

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

} // namespace ifom::dds
