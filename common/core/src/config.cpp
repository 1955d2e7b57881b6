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

} // namespace ifom::config
