// The multibody model of one vehicle advanced one control period at a time, driven by
// the longitudinal motion (the front's chainage and speed at both ends of the period).
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/plant/multibody_excitation.hpp"
#include "ifom/plant/multibody_integrator.hpp"
#include "ifom/plant/multibody_model.hpp"
#include "ifom/plant/multibody_stepper.hpp"
#include "ifom/plant/running_surface.hpp"

#include <cstdint>
#include <memory>

namespace ifom::plant {

// The running-surface seed of a run: the scenario's seed, the same for every vehicle
// (the surface belongs to the line, not to a vehicle).
std::uint64_t running_surface_seed(std::uint32_t scenario_seed);

// How the plant integrates: the exact discretisation of the piecewise-linear model
// (MultibodyStepper, the plant's), or CVODE BDF on the nonlinear right-hand side
// (MultibodyIntegrator), kept as the reference the stepper is checked against at tight
// tolerances (test_multibody.cpp).
struct MultibodyIntegration {
  enum class Method { exact_discretisation, cvode_reference };
  Method method{Method::exact_discretisation};
  MultibodyStepperSettings stepper{};
  MultibodyTolerances tolerances{}; // cvode_reference only
};

class MultibodyPlant {
public:
  // Starts at time 0 in the static equilibrium of the vehicle standing with its front
  // at initial_position_m (track and running surface there; the surface from the
  // line's running_surface). Throws std::invalid_argument on parameters the model
  // cannot run with.
  MultibodyPlant(const config::VehicleParams &params, double mass_kg, const config::Line &line,
                 const config::Environment &env, std::uint64_t surface_seed,
                 double initial_position_m, MultibodyIntegration integration = {});

  // Advances by dt_s with the front moving from (x0, v0) to (x1, v1).
  void step(double x0_m, double v0_mps, double x1_m, double v1_mps, double dt_s);
  // A new mass (passengers boarded or alighted; the car body takes it): the model's
  // masses, static loads and geometric stiffness from now on; the state (deflections and
  // rates) is kept, so the body settles to its new equilibrium in the following steps.
  // Throws std::invalid_argument as the constructor [kg].
  void set_mass_kg(double mass_kg);

  const MultibodyOutputs &outputs() const { return outputs_; }
  const MultibodyState &state() const { return y_; }
  const MultibodyInputs &inputs() const { return inputs_; }
  // Zero for the method not in use.
  const MultibodyStepperStatistics &stepper_statistics() const { return stepper_statistics_; }
  const MultibodyIntegratorStatistics &reference_statistics() const {
    return reference_statistics_;
  }

private:
  config::VehicleParams params_;
  double gravity_mps2_;
  MultibodyStepperSettings stepper_settings_;
  MultibodyModel model_;
  std::unique_ptr<LineGeometry> geometry_;
  std::unique_ptr<RunningSurface> surface_;
  std::unique_ptr<MultibodyExcitation> excitation_;
  std::unique_ptr<MultibodyStepper> stepper_;       // exact_discretisation
  std::unique_ptr<MultibodyIntegrator> integrator_; // cvode_reference
  MultibodyStepperStatistics stepper_statistics_;
  MultibodyIntegratorStatistics reference_statistics_;
  MultibodyState y_{};
  double time_s_{0.0};
  MultibodyInputs inputs_;
  MultibodyOutputs outputs_;
};

} // namespace ifom::plant
