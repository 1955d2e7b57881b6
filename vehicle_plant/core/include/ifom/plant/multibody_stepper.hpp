// Integrates a MultibodyModel by the exact discretisation of its piecewise-linear
// dynamics (docs/equations.md, "Multibody model", Integration).
//
// Within one contact mode m (which running tyres and side-wheel rows press) the model
// is linear, x' = A_m x + B g_m(t), x = (q, dq/dt), A_m = [0 I; -M^-1 K_m -M^-1 C_m],
// B = [0; M^-1], g_m the generalized loads of the inputs. Each period is cut into equal
// substeps of at most max_substep_s; over a substep of length h the loads are taken
// linear in time between their values at its ends (first-order hold) and the state
// advances exactly for that: x1 = Phi x0 + (P0 - P1) g0 + P1 g1, Phi = e^(A h),
// P0 = int_0^h e^(A (h - s)) ds B, P1 = int_0^h e^(A (h - s)) (s / h) ds B, read off the
// exponential of one augmented matrix. The mode of a substep is the one at its start;
// its matrices are computed the first time that mode occurs and kept (for one substep
// length: another length starts the cache afresh).
#pragma once

#include "ifom/plant/multibody_excitation.hpp"
#include "ifom/plant/multibody_model.hpp"

#include <Eigen/Core>

#include <vector>

namespace ifom::plant {

struct MultibodyStepperSettings {
  // Longest substep [s]; the loads are linear over it. 2 ms: D within 2e-5 and the
  // wheel loads within 0.01 % of CVODE at rtol 1e-8 over the reference trip (1 ms:
  // 5e-6 and 0.002 % at twice the cost; test_multibody.cpp).
  double max_substep_s{0.002};
};

struct MultibodyStepperStatistics {
  long substeps{};
  long mode_changes{};    // substeps whose contact mode differs from the one before
  long discretisations{}; // matrix exponentials computed (one per mode and substep)
};

class MultibodyStepper {
public:
  // The model must outlive the stepper. Throws std::invalid_argument on
  // max_substep_s <= 0.
  explicit MultibodyStepper(const MultibodyModel &model, MultibodyStepperSettings settings = {});

  // Integrates from (time_s, y) to end_time_s with the excitation's inputs; y becomes
  // the state at end_time_s.
  void advance(const MultibodyExcitation &excitation, double time_s, MultibodyState &y,
               double end_time_s);

  const MultibodyStepperStatistics &statistics() const { return statistics_; }

private:
  using StateVector = Eigen::Matrix<double, kMultibodyStateSize, 1>;
  using StateMatrix = Eigen::Matrix<double, kMultibodyStateSize, kMultibodyStateSize>;
  using LoadMatrix = Eigen::Matrix<double, kMultibodyStateSize, kDofCount>;
  struct Discretisation {
    ContactMode mode{};
    double substep_s{};
    StateMatrix transition;  // Phi
    LoadMatrix hold_start{}; // P0 - P1, on the loads at the substep's start
    LoadMatrix hold_end{};   // P1, on the loads at its end
  };
  const Discretisation &discretisation(ContactMode mode, double substep_s);

  const MultibodyModel &model_;
  MultibodyStepperSettings settings_;
  std::vector<Discretisation> cache_;
  MultibodyStepperStatistics statistics_;
  bool started_{false};
  ContactMode last_mode_{kAllInContact};
};

} // namespace ifom::plant
