#include "ifom/oc/startup.hpp"

#include "ifom/common/scenario_loader.hpp"

#include <string>

namespace ifom::oc {

void check_startup(const config::Scenario &scenario) {
  if (scenario.vehicles.size() > kMaxRadarNeighbours + 1) {
    throw config::ConfigError(
        scenario.source_file.empty() ? "scenario" : scenario.source_file, "vehicles",
        "the OC's radar neighbour sets hold at most " + std::to_string(kMaxRadarNeighbours) +
            " vehicles besides the vehicle itself; the scenario has " +
            std::to_string(scenario.vehicles.size()));
  }
}

} // namespace ifom::oc
