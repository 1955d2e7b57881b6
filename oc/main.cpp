// oc: object controller, one process, one DDS participant.
#include "node/oc_node.hpp"

#include "ifom/dds/node_main.hpp"

int main(int argc, char **argv) {
  return ifom::dds::run_node_main(
      argc, argv, "oc",
      "Object controller: owns the switches and reports switch positions and section "
      "occupancy from the vehicles' positions.",
      false,
      [](const ifom::dds::NodeOptions &options, const ifom::config::Scenario &scenario,
         const std::string &name) { return ifom::oc::OcNode(options, scenario, name).run(); });
}
