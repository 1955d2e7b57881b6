// vehicle_plant: the physics and sensors of one vehicle, one process, one DDS participant.
#include "node/plant_node.hpp"

#include "ifom/dds/node_main.hpp"

int main(int argc, char **argv) {
  return ifom::dds::run_node_main(
      argc, argv, "plant",
      "Vehicle plant: integrates one vehicle's longitudinal dynamics (SUNDIALS CVODE) one "
      "control period per VOBC command, publishes its state and sensor data every step.",
      ifom::dds::NodeKind::plant,
      [](const ifom::dds::NodeOptions &options, const ifom::config::Scenario &scenario,
         const std::string &name) {
        return ifom::dds::run_guarded(ifom::plant::PlantNode(options, scenario, name));
      });
}
