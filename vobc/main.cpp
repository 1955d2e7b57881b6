// vobc: the on-board controller of one vehicle, one process, one DDS participant.
#include "node/vobc_node.hpp"

#include "ifom/dds/node_main.hpp"

int main(int argc, char **argv) {
  return ifom::dds::run_node_main(
      argc, argv, "vobc",
      "Vehicle on-board controller: computes the traction/brake demand of one vehicle every "
      "control period (speed curve or ATO driving, speed and stopping-point protection).",
      ifom::dds::NodeKind::vobc,
      [](const ifom::dds::NodeOptions &options, const ifom::config::Scenario &scenario,
         const std::string &name) {
        return ifom::dds::run_guarded(ifom::vobc::VobcNode(options, scenario, name));
      });
}
