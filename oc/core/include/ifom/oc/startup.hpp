// What the OC refuses to start with (a configuration error, exit status 2 in the node),
// checked by the node and by ifom_validate. Pure core (no DDS).
#pragma once

#include "ifom/common/config.hpp"

#include <cstddef>

namespace ifom::oc {

// The most vehicles one radar neighbour set names (RadarNeighbours.neighbour_ids,
// idl/ifom.idl) [-]: a scenario has at most one more vehicle.
inline constexpr std::size_t kMaxRadarNeighbours = 128;

// Throws config::ConfigError naming the scenario file and field for what the OC cannot
// run: more vehicles than a radar neighbour set holds (plus the vehicle itself).
void check_startup(const config::Scenario &scenario);

} // namespace ifom::oc
