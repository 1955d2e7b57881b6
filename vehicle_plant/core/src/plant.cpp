#include "ifom/plant/plant.hpp"

#include "ifom/plant/power.hpp"

#include "ifom/common/param_spec.hpp"
#include "ifom/common/resistance.hpp"
#include "ifom/common/scenario_loader.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ifom::plant {

namespace {

void require(bool condition, const char *what) {
  if (!condition) {
    throw std::invalid_argument(std::string("vehicle plant: ") + what);
  }
}

// The ranges the plant relies on (param_spec.hpp) and the load: a configuration error
// (config::ConfigError, exit status 2 in the node).
const config::VehicleParams &validated(const config::VehicleParams &p, double load_kg) {
  config::check_params(p, config::Core::plant);
  if (!(load_kg >= 0.0)) {
    throw config::ConfigError(p.source_file.empty() ? "vehicle parameters" : p.source_file, "",
                              "vehicle plant: the load must be >= 0 kg, got " +
                                  config::number_text(load_kg));
  }
  return p;
}

// The tolerances multiplied by scale (relative and every absolute one).
IntegratorTolerances scaled(IntegratorTolerances tolerances, double scale) {
  tolerances.relative *= scale;
  for (double &absolute : tolerances.absolute) {
    absolute *= scale;
  }
  return tolerances;
}

} // namespace

LongitudinalPlant::LongitudinalPlant(const config::VehicleParams &params, double load_kg,
                                     const config::Line &line, const config::Environment &env,
                                     double initial_position_m, IntegratorTolerances tolerances)
    : model_(validated(params, load_kg), vehicle::loaded_mass_kg(params, load_kg), line, env),
      brakes_(params, vehicle::loaded_mass_kg(params, load_kg), env),
      integrator_(std::make_unique<CvodeIntegrator>(tolerances)) {
  y_[kPosition] = initial_position_m;
  update_outputs(inputs_at(Demand{}, time_s_));
}

void LongitudinalPlant::set_mass_kg(double mass_kg) {
  const config::VehicleParams &p = model_.params();
  const double load_kg = mass_kg - p.empty_mass_kg;
  require(load_kg >= 0.0 && load_kg <= p.max_payload_kg,
          "a new mass must be the empty mass plus a load in [0, max_payload_kg]");
  model_.set_mass_kg(mass_kg);
  brakes_.set_mass_kg(p, mass_kg, model_.environment());
  state_.mass_kg = mass_kg;
}

const IntegratorStatistics &LongitudinalPlant::integrator_statistics() const {
  return integrator_->statistics();
}

ModelInputs LongitudinalPlant::inputs_at(const Demand &demand, double time_s) const {
  const BrakeForces brakes = brakes_.forces_at(time_s);
  ModelInputs inputs;
  inputs.traction_demand_N = brakes.traction_cut ? 0.0 : std::max(demand.traction_force_N, 0.0);
  inputs.service_brake_N = brakes.service_N;
  inputs.emergency_brake_N = brakes.emergency_N;
  return inputs;
}

void LongitudinalPlant::step(const Demand &demand, double dt_s) {
  require(dt_s > 0.0, "step dt_s must be > 0");
  const double end_s = time_s_ + dt_s;
  brakes_.update(BrakeRequest{demand.brake_force_N, demand.emergency_brake}, time_s_, y_[kSpeed]);

  double t = time_s_;
  ModelInputs inputs = inputs_at(demand, t);
  while (true) {
    const double onset_s = brakes_.next_onset_after(t);
    const double interval_end_s =
        onset_s < end_s - BrakeActuation::kTimeTolerance_s ? onset_s : end_s;
    integrate_interval(inputs, t, interval_end_s);
    t = interval_end_s;
    if (interval_end_s == end_s) {
      break;
    }
    inputs = inputs_at(demand, t);
  }
  time_s_ = end_s;
  update_outputs(inputs);
}

// Constant inputs over [start_s, end_s]. At standstill the right-hand side is
// constant (nothing moves), so the exact solution is y + f (end - start); moving, the
// integrator runs until the end or a root (stop, track breakpoint), then the mode is
// decided again.
void LongitudinalPlant::integrate_interval(const ModelInputs &inputs, double start_s,
                                           double end_s) {
  double t = start_s;
  while (end_s - t > BrakeActuation::kTimeTolerance_s) {
    const MotionMode mode = model_.motion_mode(y_, inputs);
    if (mode == MotionMode::standstill) {
      y_[kSpeed] = 0.0;
      const StateVector dy =
          model_.derivative(y_, inputs, model_.track_under_vehicle(y_), MotionMode::standstill);
      for (std::size_t i = 0; i < kStateSize; ++i) {
        y_[i] += dy[i] * (end_s - t);
      }
      return;
    }
    const CvodeIntegrator::Result result = integrator_->advance(model_, inputs, t, y_, end_s);
    t = result.time_s;
    // At a stop the speed is 0 exactly (the root is located to within CVODE's time
    // tolerance, so y holds a residue of either sign).
    if (result.reason == CvodeIntegrator::StopReason::standstill || y_[kSpeed] < 0.0) {
      y_[kSpeed] = 0.0;
    }
  }
}

void LongitudinalPlant::update_outputs(const ModelInputs &inputs) {
  const MotionMode mode = model_.motion_mode(y_, inputs);
  const TrackConditions track = model_.track_under_vehicle(y_);
  const ModelOutputs out = model_.evaluate(y_, inputs, track, mode);
  const config::VehicleParams &p = model_.params();

  state_.time_s = time_s_;
  // The integrator runs on the running chainage; a circuit's chainage wraps at its length.
  const config::Line &line = model_.geometry().line();
  state_.position_m = circuit_chainage_m(line, y_[kPosition]);
  state_.lap =
      is_circuit(line) ? static_cast<std::uint32_t>(std::floor(y_[kPosition] / line.length_m)) : 0U;
  state_.speed_mps = std::max(y_[kSpeed], 0.0);
  state_.acceleration_mps2 = out.acceleration_mps2;
  state_.mass_kg = model_.mass_kg();
  state_.length_m = p.length_m;
  state_.traction_force_N = out.traction_N;
  state_.brake_force_N = out.electric_brake_N + out.friction_brake_N;
  state_.emergency_brake_active = inputs.emergency_brake_N > 0.0;
  state_.resistance = out.resistance;
  state_.track = track;
  state_.battery_soc = battery_soc(p, y_[kBatteryEnergy]);
  state_.battery_energy_J = y_[kBatteryEnergy];
  state_.regenerated_energy_J = y_[kRegeneratedEnergy];
  state_.traction_energy_J = y_[kTractionEnergy];
  state_.standstill = mode == MotionMode::standstill;
  state_.emergency_brake_latched = brakes_.emergency_latched();
  state_.electric_brake_force_N = out.electric_brake_N;
  state_.friction_brake_force_N = out.friction_brake_N;
  state_.friction_brake_energy_J = y_[kFrictionBrakeEnergy];
  state_.battery_current_A = battery_current_A(p, out.power.battery_W);
}

VehiclePlant::VehiclePlant(const config::VehicleParams &params, double load_kg,
                           const config::Line &line, const config::Environment &env,
                           double initial_position_m, std::uint64_t surface_seed,
                           const config::IntegrationSettings &integration)
    : longitudinal_(params, load_kg, line, env, initial_position_m,
                    scaled(IntegratorTolerances{}, integration.longitudinal_tolerance_scale)),
      multibody_(params, vehicle::loaded_mass_kg(params, load_kg), line, env, surface_seed,
                 initial_position_m,
                 MultibodyIntegration{MultibodyIntegration::Method::exact_discretisation,
                                      MultibodyStepperSettings{integration.multibody_max_substep_s},
                                      MultibodyTolerances{}}) {
  state_ = longitudinal_.state();
  state_.multibody = multibody_.outputs();
}

void VehiclePlant::set_mass_kg(double mass_kg) {
  longitudinal_.set_mass_kg(mass_kg);
  multibody_.set_mass_kg(mass_kg);
  state_.mass_kg = mass_kg;
  state_.multibody = multibody_.outputs();
}

void VehiclePlant::step(const Demand &demand, double dt_s) {
  using Clock = std::chrono::steady_clock;
  const double x0_m = longitudinal_.running_position_m();
  const double v0_mps = longitudinal_.state().speed_mps;
  const auto start = Clock::now();
  longitudinal_.step(demand, dt_s);
  const auto middle = Clock::now();
  const PlantState &after = longitudinal_.state();
  multibody_.step(x0_m, v0_mps, longitudinal_.running_position_m(), after.speed_mps, dt_s);
  const auto end = Clock::now();
  cost_.longitudinal_s += std::chrono::duration<double>(middle - start).count();
  cost_.multibody_s += std::chrono::duration<double>(end - middle).count();
  ++cost_.steps;
  state_ = after;
  state_.multibody = multibody_.outputs();
}

} // namespace ifom::plant
