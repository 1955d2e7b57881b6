// Longitudinal state-space model of one vehicle (Eq. 13-22): named state indices and
// a pure derivative. The vehicle runs forwards only: speed never goes negative.
//
//   x' = v
//   v' = (F_traction - F_brake - sum F) / (delta M)       moving
//   v' = 0                                                 standstill (see MotionMode)
//   E_traction' = F_traction v,   E_battery' = P_battery,
//   E_regenerated' = P_returned,  E_friction' = F_friction v.
//
// Track conditions (LineGeometry::conditions_under): curvature, superelevation and
// tunnel under the vehicle's centre (front - length / 2); the grade is the mean over
// the body [front - length, front], the grade force on its distributed mass.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/common/resistance.hpp"
#include "ifom/plant/power.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace ifom::plant {

enum StateIndex : std::size_t {
  kPosition = 0,        // front chainage [m]
  kSpeed,               // [m/s], >= 0
  kTractionEnergy,      // mechanical energy delivered at the wheel [J]
  kBatteryEnergy,       // net energy drawn from the battery [J]
  kRegeneratedEnergy,   // energy returned to the battery by the electric brake [J]
  kFrictionBrakeEnergy, // energy dissipated by the friction brake [J]
  kStateSize
};

using StateVector = std::array<double, kStateSize>;

// Inputs held constant over an integration interval.
struct ModelInputs {
  double traction_demand_N{}; // traction demand at the wheel (0 when cut) [N]
  double service_brake_N{};   // service brake force acting, blended electric/friction [N]
  double emergency_brake_N{}; // emergency brake force acting, friction only [N]
};

// Forward running only. A vehicle at v = 0 stays at standstill while the forces that
// could move it (traction, a downhill grade, a tail wind) do not exceed what holds it
// (brake and the static friction, bounded by the running-resistance values of Eq. 13,
// 16, 17 and 20); a net force backwards (uphill, head wind) is taken by the brakes or
// the parking hold: there is no roll-back. At standstill dv/dt = 0 and the friction
// terms are reactions, not resistances: they are reported as 0.
enum class MotionMode { moving, standstill };

// Everything the model computes at one state.
struct ModelOutputs {
  double traction_N{};       // applied traction force [N]
  double electric_brake_N{}; // [N]
  double friction_brake_N{}; // service friction part + emergency [N]
  vehicle::ResistanceBreakdown resistance;
  PowerFlows power;
  double acceleration_mps2{}; // dv/dt [m/s^2]
};

class LongitudinalModel {
public:
  LongitudinalModel(const config::VehicleParams &params, double mass_kg, const config::Line &line,
                    const config::Environment &env);

  // Pure: forces, powers and dv/dt at state y on the given track conditions.
  ModelOutputs evaluate(const StateVector &y, const ModelInputs &inputs,
                        const TrackConditions &track, MotionMode mode) const;

  // f(y, inputs, track): the right-hand side (the system is time-invariant).
  StateVector derivative(const StateVector &y, const ModelInputs &inputs,
                         const TrackConditions &track, MotionMode mode) const;

  // Standstill when v <= 0 and the forces at v = 0 would not accelerate it forwards.
  MotionMode motion_mode(const StateVector &y, const ModelInputs &inputs) const;

  double centre_m(const StateVector &y) const { return y[kPosition] - 0.5 * params_.length_m; }
  // The track conditions the vehicle at state y runs on (see the file comment).
  TrackConditions track_under_vehicle(const StateVector &y) const;

  // First centre chainage beyond centre_m where the track conditions, as functions of
  // the centre's chainage, are not smooth: tunnel ends, curve and transition ends under
  // the centre, and, for the body-mean grade, the front or the rear at an end of a
  // vertical curve (the grade is continuous, its derivative jumps there); +infinity
  // when none; on a circuit they repeat every lap of the running chainage [m].
  double next_track_breakpoint_m(double centre_m) const;

  const config::VehicleParams &params() const { return params_; }
  double mass_kg() const { return mass_kg_; }
  // A new mass (passengers boarded or alighted), from the next evaluation on [kg].
  void set_mass_kg(double mass_kg);
  const config::Environment &environment() const { return env_; }
  const LineGeometry &geometry() const { return geometry_; }

private:
  ModelOutputs evaluate_moving(const StateVector &y, const ModelInputs &inputs,
                               const TrackConditions &track) const;

  config::VehicleParams params_;
  double mass_kg_;
  double effective_mass_kg_;
  config::Environment env_;
  LineGeometry geometry_;
  std::vector<double> breakpoints_m_; // sorted, unique
};

} // namespace ifom::plant
