// oc: object controller, one process, one DDS participant.
#include "node/oc_node.hpp"

#include "ifom/dds/node_main.hpp"

int main(int argc, char **argv) {
  return ifom::dds::run_node_main(
      argc, argv, "oc",
      "Object controller: sets, locks and releases the routes the ATS requests, throws "
      "the switches, gives every vehicle its movement authority and reports switch, route "
      "and section states.",
      ifom::dds::NodeKind::wayside,
      [](const ifom::dds::NodeOptions &options, const ifom::config::Scenario &scenario,
         const std::string &name) {
        return ifom::dds::run_guarded(ifom::oc::OcNode(options, scenario, name));
      });
}
