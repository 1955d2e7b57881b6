// The longitudinal plant of one vehicle: the model, its brakes and its integrator,
// advanced one control period at a time with a constant demand.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/common/resistance.hpp"
#include "ifom/plant/brake.hpp"
#include "ifom/plant/cvode_integrator.hpp"
#include "ifom/plant/longitudinal_model.hpp"
#include "ifom/plant/multibody_plant.hpp"

#include <memory>

namespace ifom::plant {

// The VOBC's traction/brake demand for one period (IDL TractionBrakeCommand).
struct Demand {
  double traction_force_N{}; // traction demand at the wheel, clamped >= 0 [N]
  double brake_force_N{};    // service brake demand, clamped to [0, limit] [N]
  bool emergency_brake{false};
};

// The plant's state after a step. Mirrors the IDL VehicleState field by field (the
// node adds vehicle_id, step and track_id); the fields marked "extra" are not in it.
// Forces, resistances, acceleration and track conditions are values at the end of
// the step, so that while moving
//   effective mass * acceleration = traction - brake - resistance.total_N.
struct PlantState {
  double time_s{};                         // [s]
  double position_m{};                     // front chainage, on a circuit in [0, length_m) [m]
  std::uint32_t lap{};                     // times the front passed a circuit's chainage 0 [-]
  double speed_mps{};                      // >= 0 [m/s]
  double acceleration_mps2{};              // dv/dt at the end of the step [m/s^2]
  double mass_kg{};                        // empty mass + load [kg]
  double length_m{};                       // [m]
  double traction_force_N{};               // applied at the wheel [N]
  double brake_force_N{};                  // electric + friction, service or emergency [N]
  bool emergency_brake_active{false};      // the emergency brake force acts
  vehicle::ResistanceBreakdown resistance; // 0 for the friction terms at standstill
  TrackConditions track;         // under the vehicle, see LongitudinalModel::track_under_vehicle
  double battery_soc{};          // [-]
  double battery_energy_J{};     // net drawn since the start [J]
  double regenerated_energy_J{}; // returned by the electric brake [J]
  double traction_energy_J{};    // mechanical at the wheel [J]
  // extra
  bool standstill{true};               // MotionMode::standstill at the end of the step
  bool emergency_brake_latched{false}; // requested and not yet released
  double electric_brake_force_N{};     // part of brake_force_N [N]
  double friction_brake_force_N{};     // part of brake_force_N [N]
  double friction_brake_energy_J{};    // dissipated by the friction brake [J]
  double battery_current_A{};          // at nominal voltage, > 0 discharging [A]
  // The multibody model at the end of the step (VehiclePlant; zero from a
  // LongitudinalPlant alone): wheel loads, overturning coefficient, body accelerations.
  MultibodyOutputs multibody;
};

class LongitudinalPlant {
public:
  // Starts at rest at time 0 with its front at initial_position_m. Throws
  // config::ConfigError on parameters the model cannot run with (param_spec.hpp).
  LongitudinalPlant(const config::VehicleParams &params, double load_kg, const config::Line &line,
                    const config::Environment &env, double initial_position_m,
                    IntegratorTolerances tolerances = {});

  // Advances by dt_s with the demand held constant, splitting the period at brake
  // onsets, at standstill and at track breakpoints.
  void step(const Demand &demand, double dt_s);
  // A new mass (empty + passengers) from the next step on: the model's resistances and
  // effective mass and the brakes' force limits. Throws std::invalid_argument for a load
  // outside [0, max_payload_kg] [kg].
  void set_mass_kg(double mass_kg);

  const PlantState &state() const { return state_; }
  // The front's running chainage: on a circuit it runs on across the wrap (position_m
  // + lap x length_m) [m].
  double running_position_m() const { return y_[kPosition]; }
  const IntegratorStatistics &integrator_statistics() const;

private:
  void integrate_interval(const ModelInputs &inputs, double start_s, double end_s);
  ModelInputs inputs_at(const Demand &demand, double time_s) const;
  void update_outputs(const ModelInputs &inputs);

  LongitudinalModel model_;
  BrakeActuation brakes_;
  std::unique_ptr<CvodeIntegrator> integrator_;
  StateVector y_{};
  double time_s_{0.0};
  PlantState state_;
};

// What a vehicle plant runs: the longitudinal plant and, coupled to it every period,
// the multibody model (the front's chainage and speed at both ends of the period drive
// it; it does not act back on the longitudinal motion).
class VehiclePlant {
public:
  // Wall time spent in each part since the start [s].
  struct Cost {
    double longitudinal_s{};
    double multibody_s{};
    long steps{};
  };

  // integration: the scenario's settings (the defaults are the plant's own).
  VehiclePlant(const config::VehicleParams &params, double load_kg, const config::Line &line,
               const config::Environment &env, double initial_position_m,
               std::uint64_t surface_seed, const config::IntegrationSettings &integration = {});

  void step(const Demand &demand, double dt_s);
  // A new mass (empty + passengers) from the next step on, in both models (the
  // longitudinal plant's, MultibodyPlant::set_mass_kg) [kg].
  void set_mass_kg(double mass_kg);

  // The longitudinal state with the multibody outputs filled in.
  const PlantState &state() const { return state_; }
  const IntegratorStatistics &integrator_statistics() const {
    return longitudinal_.integrator_statistics();
  }
  const MultibodyPlant &multibody() const { return multibody_; }
  const Cost &cost() const { return cost_; }

private:
  LongitudinalPlant longitudinal_;
  MultibodyPlant multibody_;
  PlantState state_;
  Cost cost_;
};

} // namespace ifom::plant
