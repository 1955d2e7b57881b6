#include "ifom/plant/multibody_plant.hpp"

#include <Eigen/Dense>

namespace ifom::plant {

namespace {

constexpr double kInitialSpan_s = 1.0; // nominal period for the standing excitation [s]

} // namespace

std::uint64_t running_surface_seed(std::uint32_t scenario_seed) {
  return static_cast<std::uint64_t>(scenario_seed);
}

MultibodyPlant::MultibodyPlant(const config::VehicleParams &params, double mass_kg,
                               const config::Line &line, const config::Environment &env,
                               std::uint64_t surface_seed, double initial_position_m,
                               MultibodyIntegration integration)
    : params_(params), gravity_mps2_(env.gravity_mps2), stepper_settings_(integration.stepper),
      model_(params, mass_kg, env.gravity_mps2), geometry_(std::make_unique<LineGeometry>(line)),
      surface_(std::make_unique<RunningSurface>(line.running_surface, surface_seed)),
      excitation_(std::make_unique<MultibodyExcitation>(model_, *geometry_, *surface_)) {
  if (integration.method == MultibodyIntegration::Method::exact_discretisation) {
    stepper_ = std::make_unique<MultibodyStepper>(model_, integration.stepper);
  } else {
    integrator_ = std::make_unique<MultibodyIntegrator>(integration.tolerances);
  }
  // Static equilibrium where it stands: K q = Q(q = 0) with every wheel in contact.
  excitation_->set_period(0.0, kInitialSpan_s, initial_position_m, 0.0, initial_position_m, 0.0);
  inputs_ = excitation_->at(0.0);
  const MultibodyOutputs at_zero = model_.evaluate(MultibodyState{}, inputs_);
  Eigen::Matrix<double, kDofCount, 1> force;
  const DofMatrix mass = model_.mass_matrix();
  for (std::size_t i = 0; i < kDofCount; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    force(k) = mass(k, k) * at_zero.acceleration[i];
  }
  const Eigen::Matrix<double, kDofCount, 1> q = model_.stiffness_matrix().lu().solve(force);
  for (std::size_t i = 0; i < kDofCount; ++i) {
    y_[i] = q(static_cast<Eigen::Index>(i));
  }
  outputs_ = model_.evaluate(y_, inputs_);
}

void MultibodyPlant::set_mass_kg(double mass_kg) {
  model_ = MultibodyModel(params_, mass_kg, gravity_mps2_); // the excitation refers to model_
  if (stepper_) {
    stepper_ = std::make_unique<MultibodyStepper>(model_, stepper_settings_); // new matrices
  }
  outputs_ = model_.evaluate(y_, inputs_);
}

void MultibodyPlant::step(double x0_m, double v0_mps, double x1_m, double v1_mps, double dt_s) {
  const double end_s = time_s_ + dt_s;
  excitation_->set_period(time_s_, end_s, x0_m, v0_mps, x1_m, v1_mps);
  if (stepper_) {
    stepper_->advance(*excitation_, time_s_, y_, end_s);
    stepper_statistics_ = stepper_->statistics();
  } else {
    integrator_->advance(model_, *excitation_, time_s_, y_, end_s);
    reference_statistics_ = integrator_->statistics();
  }
  time_s_ = end_s;
  inputs_ = excitation_->at(end_s);
  outputs_ = model_.evaluate(y_, inputs_);
}

} // namespace ifom::plant
