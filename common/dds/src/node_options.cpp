#include "ifom/dds/node_options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

namespace ifom::dds {
namespace {

constexpr int kMaxDomainId = 232; // RTPS port mapping limit with default port parameters
constexpr int kExitUsage = 64;
constexpr double kObserverTimeoutFactor = 2.0;

void print_usage(std::ostream &os, const std::string &program, const std::string &purpose,
                 bool needs_vehicle) {
  os << "usage: " << program << " --scenario FILE" << (needs_vehicle ? " --vehicle ID" : "")
     << " [options]\n\n"
     << purpose << "\n\n"
     << "options:\n"
     << "  --scenario FILE         scenario YAML (validated at start-up)\n";
  if (needs_vehicle) {
    os << "  --vehicle ID            vehicle this process serves (e.g. V1)\n";
  }
  os << "  --domain N              DDS domain id 0.." << kMaxDomainId
     << " (default: $IFOM_DOMAIN_ID, else 0)\n"
     << "  --qos FILE              QoS profiles XML (default: the repository's "
        "config/qos_profiles.xml)\n"
     << "  --out DIR               folder for this process's recordings\n"
     << "  --rate R                paced mode: R simulated seconds per wall second "
        "(1.0 = real time; default 0 = as fast as lock-step allows)\n"
     << "  --step-timeout S        wall seconds an input of a running step may take before "
        "the missing participant is reported as a fault (default 10)\n"
     << "  --startup-timeout S     wall seconds for discovery and the first inputs (default "
        "60)\n"
     << "  --help                  this text\n";
}

double parse_positive(const std::string &option, const std::string &text, bool allow_zero) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception &) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value) || value < 0.0 ||
      (!allow_zero && value == 0.0)) {
    throw std::invalid_argument(option + ": expected a " +
                                (allow_zero ? "non-negative" : "positive") + " number, got '" +
                                text + "'");
  }
  return value;
}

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

int resolve_domain_id(const std::optional<std::string> &cli_value) {
  std::string text;
  std::string origin;
  if (cli_value) {
    text = *cli_value;
    origin = "--domain";
  } else if (const char *env = std::getenv("IFOM_DOMAIN_ID"); env != nullptr && *env != '\0') {
    text = env;
    origin = "IFOM_DOMAIN_ID";
  } else {
    return 0;
  }
  std::size_t used = 0;
  int value = -1;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception &) {
    used = 0;
  }
  if (used != text.size() || value < 0 || value > kMaxDomainId) {
    throw std::invalid_argument(origin + ": expected a domain id 0.." +
                                std::to_string(kMaxDomainId) + ", got '" + text + "'");
  }
  return value;
}

NodeOptions parse_node_options(int argc, char **argv, const std::string &program,
                               const std::string &purpose, bool needs_vehicle) {
  NodeOptions options;
  options.qos_file = IFOM_DEFAULT_QOS_FILE;
  std::optional<std::string> domain;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--help" || arg == "-h") {
        print_usage(std::cout, program, purpose, needs_vehicle);
        std::exit(0);
      }
      if (i + 1 >= argc) {
        throw std::invalid_argument(arg == "--scenario" || arg == "--vehicle" ||
                                            arg == "--domain" || arg == "--qos" || arg == "--out" ||
                                            arg == "--rate" || arg == "--step-timeout" ||
                                            arg == "--startup-timeout"
                                        ? arg + ": missing value"
                                        : "unknown option '" + arg + "'");
      }
      const std::string value = argv[++i];
      if (arg == "--scenario") {
        options.scenario_file = value;
      } else if (arg == "--vehicle" && needs_vehicle) {
        options.vehicle_id = value;
      } else if (arg == "--domain") {
        domain = value;
      } else if (arg == "--qos") {
        options.qos_file = value;
      } else if (arg == "--out") {
        options.output_dir = value;
      } else if (arg == "--rate") {
        options.rate = parse_positive(arg, value, true);
      } else if (arg == "--step-timeout") {
        options.step_timeout_s = parse_positive(arg, value, false);
      } else if (arg == "--startup-timeout") {
        options.startup_timeout_s = parse_positive(arg, value, false);
      } else {
        throw std::invalid_argument("unknown option '" + arg + "'");
      }
    }
    if (options.scenario_file.empty()) {
      throw std::invalid_argument("--scenario is required");
    }
    if (needs_vehicle && options.vehicle_id.empty()) {
      throw std::invalid_argument("--vehicle is required");
    }
    options.domain_id = resolve_domain_id(domain);
  } catch (const std::invalid_argument &error) {
    std::cerr << program << ": " << error.what() << "\n\n";
    print_usage(std::cerr, program, purpose, needs_vehicle);
    std::exit(kExitUsage);
  }
  return options;
}

} // namespace ifom::dds
