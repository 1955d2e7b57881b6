// Thin RAII adapter that integrates a MultibodyModel with CVODE (SUNDIALS 6): the
// reference the plant's MultibodyStepper is checked against (MultibodyIntegration's
// cvode_reference, test_multibody.cpp); the plant itself uses the stepper.
//
// The running tyres and the side wheels make the system stiff next to the car body's
// 1 Hz modes, so the method is BDF with Newton iterations on a dense direct linear
// solver (SUNDIALS' difference-quotient Jacobian: the tyres' contacts make the model
// piecewise linear). The integrator keeps its history from one period to the next
// (the inputs are continuous across periods, MultibodyExcitation): each call sets the
// stop time at the period's end and continues; a call that does not continue from
// where the last one ended re-initialises (CVodeReInit). Every SUNDIALS return code is
// checked; a failure throws std::runtime_error with the function name and the code.
#pragma once

#include "ifom/plant/multibody_excitation.hpp"
#include "ifom/plant/multibody_model.hpp"

#include <memory>

namespace ifom::plant {

// rtol on every state; atol: displacements 1e-8 m (rad), velocities 1e-6 m/s (rad/s).
struct MultibodyTolerances {
  double relative{1e-6};
  double displacement{1e-8};
  double velocity{1e-6};
};

struct MultibodyIntegratorStatistics {
  long reinitialisations{};
  long steps{};
  long rhs_evaluations{}; // including the Jacobian's difference quotients
  long jacobian_evaluations{};
  long error_test_failures{};
  long nonlinear_failures{};
};

class MultibodyIntegrator {
public:
  explicit MultibodyIntegrator(MultibodyTolerances tolerances = {});
  ~MultibodyIntegrator();
  MultibodyIntegrator(const MultibodyIntegrator &) = delete;
  MultibodyIntegrator &operator=(const MultibodyIntegrator &) = delete;

  // Integrates from (time_s, y) to end_time_s with the excitation's inputs; y becomes
  // the state at end_time_s. The model and the excitation must outlive the call only.
  void advance(const MultibodyModel &model, const MultibodyExcitation &excitation, double time_s,
               MultibodyState &y, double end_time_s);

  const MultibodyIntegratorStatistics &statistics() const { return statistics_; }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  MultibodyTolerances tolerances_;
  MultibodyIntegratorStatistics statistics_;
};

} // namespace ifom::plant
