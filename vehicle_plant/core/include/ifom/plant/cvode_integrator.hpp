// Thin RAII adapter that integrates a LongitudinalModel with CVODE (SUNDIALS 6).
//
// The moving vehicle's dynamics are smooth and non-stiff between discontinuities, so
// the method is Adams-Moulton with the fixed-point nonlinear solver (no Jacobian).
// Every call integrates one interval of constant inputs from a fresh start
// (CVodeReInit), because the interval bounds are where the inputs jump (period
// boundaries, brake onsets). Two root functions end an interval early:
//   g0 = v                          (falling through 0: the vehicle stops)
//   g1 = centre - next breakpoint   (rising through 0: tunnel or curve boundary under
//                                    the centre, front or rear at a vertical curve's
//                                    end; LongitudinalModel::next_track_breakpoint_m)
// Position and energies are integrated as increments from the interval's start.
// Every SUNDIALS return code is checked; a failure throws std::runtime_error with the
// function name and the code.
#pragma once

#include "ifom/plant/longitudinal_model.hpp"

#include <memory>

namespace ifom::plant {

// rtol on every state; atol = 1e-9 times a characteristic scale of each state
// (position 1 m, speed 1 m/s, energies 1 MJ). Position and energies are integrated
// as increments over each interval, so both apply to what an interval adds.
struct IntegratorTolerances {
  double relative{1e-8};
  StateVector absolute{1e-9, 1e-9, 1e-3, 1e-3, 1e-3, 1e-3}; // [m, m/s, J, J, J, J]
};

// Integrator work, accumulated over all intervals.
struct IntegratorStatistics {
  long intervals{};        // calls to advance (CVodeReInit)
  long steps{};            // internal steps
  long rhs_evaluations{};  // right-hand side calls
  long root_evaluations{}; // root function calls
  long error_test_failures{};
  long nonlinear_failures{}; // fixed-point convergence failures
};

class CvodeIntegrator {
public:
  enum class StopReason { end_time, standstill, track_breakpoint };
  struct Result {
    double time_s{};
    StopReason reason{StopReason::end_time};
  };

  explicit CvodeIntegrator(IntegratorTolerances tolerances = {});
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator &) = delete;
  CvodeIntegrator &operator=(const CvodeIntegrator &) = delete;

  // Integrates the moving vehicle from (time_s, y) towards end_time_s with constant
  // inputs. Returns at end_time_s, or earlier at a root (y is then the state at the
  // root). The model must outlive the call only.
  Result advance(const LongitudinalModel &model, const ModelInputs &inputs, double time_s,
                 StateVector &y, double end_time_s);

  const IntegratorStatistics &statistics() const { return statistics_; }
  const IntegratorTolerances &tolerances() const { return tolerances_; }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  IntegratorTolerances tolerances_;
  IntegratorStatistics statistics_;
};

} // namespace ifom::plant
