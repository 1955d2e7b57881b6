#include "ifom/ats/service_capacity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ifom::ats {

namespace {
constexpr double seconds_per_hour = 3600.0;
} // namespace

bool passes(double before_m, double after_m, double point_m) {
  return before_m < point_m && point_m <= after_m;
}

double per_vehicle_kc(double kc, int vehicles_in_service, const ServiceCapacityParams &params) {
  if (kc > 0.0 && vehicles_in_service > 0) {
    return kc / vehicles_in_service;
  }
  return params.vehicle_capacity_pax * seconds_per_hour / params.window_s /
         params.reference_capacity_pph;
}

double kc_from_start(double measured_kc, double now_s, int vehicles_at_start,
                     const ServiceCapacityParams &params) {
  if (now_s >= params.window_s) {
    return measured_kc;
  }
  return std::max(measured_kc, vehicles_at_start * per_vehicle_kc(0.0, 0, params));
}

ServiceCapacityMeter::ServiceCapacityMeter(const ServiceCapacityParams &params) : params_(params) {
  for (const auto &[name, value] :
       {std::pair{"window_s", params.window_s},
        std::pair{"vehicle_capacity_pax", params.vehicle_capacity_pax},
        std::pair{"reference_capacity_pph", params.reference_capacity_pph}}) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string(name) + " must be > 0 and finite");
    }
  }
}

void ServiceCapacityMeter::record_pass(Direction direction, double time_s, int vehicles) {
  std::vector<Pass> &passes = passes_[direction];
  if (vehicles < 1 || !std::isfinite(time_s) ||
      (!passes.empty() && time_s < passes.back().time_s)) {
    throw std::invalid_argument("record_pass: a unit of at least one vehicle, at a time not "
                                "before the direction's last pass");
  }
  passes.push_back({time_s, vehicles});
}

ServiceCapacity ServiceCapacityMeter::at(Direction direction, double now_s) const {
  ServiceCapacity out;
  const auto it = passes_.find(direction);
  if (it != passes_.end()) {
    for (const Pass &pass : it->second) {
      if (pass.time_s > now_s - params_.window_s && pass.time_s <= now_s) {
        ++out.units;
        out.vehicles += pass.vehicles;
      }
    }
  }
  out.capacity_pph =
      out.vehicles * params_.vehicle_capacity_pax * seconds_per_hour / params_.window_s;
  out.kc = out.capacity_pph / params_.reference_capacity_pph;
  return out;
}

} // namespace ifom::ats
