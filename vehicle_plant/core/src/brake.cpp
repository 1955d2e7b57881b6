#include "ifom/plant/brake.hpp"

#include "ifom/common/braking.hpp"

#include <algorithm>
#include <limits>

namespace ifom::plant {

BrakeSplit blend_service_brake(const config::VehicleParams &params, double service_force_N,
                               double speed_mps) {
  BrakeSplit split;
  if (speed_mps >= kRegenerativeBrakeMinSpeed_mps) {
    const double electric_limit_N =
        std::min(params.max_traction_force_N, params.max_regenerative_power_W / speed_mps);
    split.electric_N = std::min(service_force_N, electric_limit_N);
  }
  split.friction_N = service_force_N - split.electric_N;
  return split;
}

BrakeActuation::BrakeActuation(const config::VehicleParams &params, double mass_kg,
                               const config::Environment &environment)
    : service_idle_time_s_(params.service_brake_idle_time_s),
      emergency_idle_time_s_(params.emergency_brake_idle_time_s),
      service_limit_N_(vehicle::service_brake_force_limit_N(params, mass_kg, environment)),
      emergency_force_N_(vehicle::emergency_brake_force_N(params, mass_kg, environment)) {}

void BrakeActuation::set_mass_kg(const config::VehicleParams &params, double mass_kg,
                                 const config::Environment &environment) {
  service_limit_N_ = vehicle::service_brake_force_limit_N(params, mass_kg, environment);
  emergency_force_N_ = vehicle::emergency_brake_force_N(params, mass_kg, environment);
}

void BrakeActuation::update(const BrakeRequest &request, double time_s, double speed_mps) {
  service_demand_N_ = std::clamp(request.service_force_N, 0.0, service_limit_N_);
  if (service_demand_N_ > 0.0) {
    if (!service_requested_) {
      service_requested_ = true;
      service_onset_s_ = time_s + service_idle_time_s_;
    }
  } else {
    service_requested_ = false;
  }

  if (request.emergency && !emergency_latched_) {
    emergency_latched_ = true;
    emergency_onset_s_ = time_s + emergency_idle_time_s_;
  } else if (emergency_latched_ && !request.emergency && speed_mps <= 0.0) {
    emergency_latched_ = false;
  }
}

BrakeForces BrakeActuation::forces_at(double time_s) const {
  BrakeForces forces;
  const double service_N =
      service_requested_ && service_onset_s_ <= time_s + kTimeTolerance_s ? service_demand_N_ : 0.0;
  forces.traction_cut = emergency_latched_;
  forces.emergency_applied = emergency_latched_ && emergency_onset_s_ <= time_s + kTimeTolerance_s;
  if (forces.emergency_applied) {
    forces.emergency_N = std::max(emergency_force_N_, service_N);
  } else {
    forces.service_N = service_N;
  }
  return forces;
}

double BrakeActuation::next_onset_after(double time_s) const {
  double next_s = std::numeric_limits<double>::infinity();
  if (service_requested_ && service_onset_s_ > time_s + kTimeTolerance_s) {
    next_s = std::min(next_s, service_onset_s_);
  }
  if (emergency_latched_ && emergency_onset_s_ > time_s + kTimeTolerance_s) {
    next_s = std::min(next_s, emergency_onset_s_);
  }
  return next_s;
}

} // namespace ifom::plant
