#include "ifom/common/config.hpp"

#include <cmath>
#include <stdexcept>

namespace ifom::config {

std::uint32_t Scenario::final_step() const {
  return static_cast<std::uint32_t>(std::llround(duration_s / period_s));
}

const ScenarioVehicle &Scenario::vehicle(const std::string &id) const {
  for (const auto &v : vehicles) {
    if (v.id == id) {
      return v;
    }
  }
  throw std::out_of_range("scenario '" + name + "' has no vehicle with id '" + id + "'");
}

const Formation *Scenario::formation_of(const std::string &vehicle_id) const {
  for (const auto &formation : formations) {
    for (const auto &member : formation.members) {
      if (member == vehicle_id) {
        return &formation;
      }
    }
  }
  return nullptr;
}

} // namespace ifom::config
