#include "ifom/plant/multibody_stepper.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <stdexcept>

namespace ifom::plant {

namespace {

constexpr Eigen::Index kDofs = static_cast<Eigen::Index>(kDofCount);
constexpr Eigen::Index kStates = static_cast<Eigen::Index>(kMultibodyStateSize);
// The period's length is a whole number of substeps up to this fraction of one [-].
constexpr double kSubstepRounding = 1e-9;

} // namespace

MultibodyStepper::MultibodyStepper(const MultibodyModel &model, MultibodyStepperSettings settings)
    : model_(model), settings_(settings) {
  if (!(settings_.max_substep_s > 0.0) || !std::isfinite(settings_.max_substep_s)) {
    throw std::invalid_argument("multibody stepper: max_substep_s must be finite and > 0 s");
  }
}

const MultibodyStepper::Discretisation &MultibodyStepper::discretisation(ContactMode mode,
                                                                         double substep_s) {
  if (!cache_.empty() && cache_.front().substep_s != substep_s) {
    cache_.clear();
  }
  for (const Discretisation &d : cache_) {
    if (d.mode == mode) {
      return d;
    }
  }
  // exp of [A h, B h, 0; 0, 0, I; 0, 0, 0] is [Phi, P0, P1; 0, I, I; 0, 0, I].
  const DofMatrix inverse_mass = model_.mass_matrix().inverse();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(kStates + 2 * kDofs, kStates + 2 * kDofs);
  augmented.block(0, kDofs, kDofs, kDofs) = DofMatrix::Identity() * substep_s;
  augmented.block(kDofs, 0, kDofs, kDofs) =
      -inverse_mass * model_.stiffness_matrix(mode) * substep_s;
  augmented.block(kDofs, kDofs, kDofs, kDofs) =
      -inverse_mass * model_.damping_matrix(mode) * substep_s;
  augmented.block(kDofs, kStates, kDofs, kDofs) = inverse_mass * substep_s;
  augmented.block(kStates, kStates + kDofs, kDofs, kDofs) = DofMatrix::Identity();
  const Eigen::MatrixXd exponential = augmented.exp();
  Discretisation d;
  d.mode = mode;
  d.substep_s = substep_s;
  d.transition = exponential.block(0, 0, kStates, kStates);
  d.hold_end = exponential.block(0, kStates + kDofs, kStates, kDofs);
  d.hold_start = exponential.block(0, kStates, kStates, kDofs) - d.hold_end;
  ++statistics_.discretisations;
  cache_.push_back(d);
  return cache_.back();
}

void MultibodyStepper::advance(const MultibodyExcitation &excitation, double time_s,
                               MultibodyState &y, double end_time_s) {
  const double span_s = end_time_s - time_s;
  if (!(span_s > 0.0)) {
    throw std::invalid_argument("multibody stepper: the end time must lie after the start");
  }
  const auto substeps =
      static_cast<long>(std::ceil(span_s / settings_.max_substep_s - kSubstepRounding));
  const double substep_s = span_s / static_cast<double>(substeps);
  Eigen::Map<StateVector> x(y.data());
  MultibodyInputs start = excitation.at(time_s);
  ContactMode start_mode = model_.contact_mode(y, start);
  DofVector start_load = model_.mode_load(start_mode, start);
  for (long i = 1; i <= substeps; ++i) {
    const double t_s = i == substeps ? end_time_s : time_s + static_cast<double>(i) * substep_s;
    const ContactMode mode = start_mode;
    if (started_ && mode != last_mode_) {
      ++statistics_.mode_changes;
    }
    started_ = true;
    last_mode_ = mode;
    const MultibodyInputs end = excitation.at(t_s);
    const DofVector end_load = model_.mode_load(mode, end);
    const Discretisation &d = discretisation(mode, substep_s);
    const StateVector next = d.transition * x + d.hold_start * start_load + d.hold_end * end_load;
    x = next;
    start = end;
    start_mode = model_.contact_mode(y, start);
    // Within one mode the loads at the end are those at the next substep's start.
    start_load = start_mode == mode ? end_load : model_.mode_load(start_mode, start);
  }
  statistics_.substeps += substeps;
}

} // namespace ifom::plant
