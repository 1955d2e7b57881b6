// ats: automatic train supervision, one process, one DDS participant.
#include "node/ats_node.hpp"

#include "ifom/dds/node_main.hpp"

int main(int argc, char **argv) {
  return ifom::dds::run_node_main(
      argc, argv, "ats",
      "Automatic train supervision: assigns each vehicle its operation command and follows "
      "the fleet (departures, arrivals).",
      ifom::dds::NodeKind::wayside,
      [](const ifom::dds::NodeOptions &options, const ifom::config::Scenario &scenario,
         const std::string &name) {
        return ifom::dds::run_guarded(ifom::ats::AtsNode(options, scenario, name));
      });
}
