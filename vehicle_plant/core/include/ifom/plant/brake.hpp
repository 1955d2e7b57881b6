// Brake characteristic and actuation: force limits, brake idle time, emergency latch,
// and the split of the service brake between the electric (regenerative) and the
// friction brake.
#pragma once

#include "ifom/common/config.hpp"

namespace ifom::plant {

// The brake forces are those of the shared model (ifom/common/braking.hpp): the rate on
// the effective mass delta M (Eq. 19), capped by the equipment and the tyre adhesion.

// Below this speed the electric brake is not used and the friction brake takes the
// whole service brake: the motor's back-EMF is too low to regenerate usefully, and
// the electric brake cannot hold a stop, so the vehicle stops on friction (as on
// metro vehicles, whose electric brake fades out at a few km/h) [m/s].
inline constexpr double kRegenerativeBrakeMinSpeed_mps = 1.0;

struct BrakeSplit {
  double electric_N{}; // regenerative part [N]
  double friction_N{}; // friction part [N]
};

// Service brake blending: electric first, up to the motor force limit and to the
// regenerative power limit P_regen / v, and only at or above
// kRegenerativeBrakeMinSpeed_mps; the friction brake gives the rest.
BrakeSplit blend_service_brake(const config::VehicleParams &params, double service_force_N,
                               double speed_mps);

struct BrakeRequest {
  double service_force_N{}; // service brake demand, clamped to [0, limit] [N]
  bool emergency{false};    // emergency brake requested
};

// What the brakes apply from one instant on, until the next onset.
struct BrakeForces {
  double service_N{};            // service brake force (0 while the emergency brake acts) [N]
  double emergency_N{};          // emergency brake force, friction only [N]
  bool traction_cut{false};      // from the emergency request until its release
  bool emergency_applied{false}; // the emergency brake force acts
};

// Brake actuation with idle time. A service application (demand rising from zero)
// acts only service_brake_idle_time_s after the request; once acting, changes of the
// demand act at once; a zero demand releases it, and the next application waits again.
// An emergency request cuts traction at once and brakes after
// emergency_brake_idle_time_s (t_free); it stays latched until the vehicle is at a
// standstill and the request is withdrawn. The emergency brake acts with
// max(F_eb, service demand) on friction alone (the guaranteed brake does not rely on
// the electric brake).
class BrakeActuation {
public:
  BrakeActuation(const config::VehicleParams &params, double mass_kg,
                 const config::Environment &environment);
  // The force limits at a new mass (passengers boarded or alighted) [kg]; the state of
  // the actuation (requests, onsets, latch) is kept.
  void set_mass_kg(const config::VehicleParams &params, double mass_kg,
                   const config::Environment &environment);

  // The request at the start of a period, at time_s, with the speed then.
  void update(const BrakeRequest &request, double time_s, double speed_mps);

  // Forces that act from time_s until the next onset.
  BrakeForces forces_at(double time_s) const;

  // The first brake onset strictly after time_s (beyond kTimeTolerance_s), or
  // +infinity when none is pending [s].
  double next_onset_after(double time_s) const;

  bool emergency_latched() const { return emergency_latched_; }

  // Instants closer than this are the same instant (time accumulated in doubles) [s].
  static constexpr double kTimeTolerance_s = 1e-9;

private:
  double service_idle_time_s_;
  double emergency_idle_time_s_;
  double service_limit_N_;
  double emergency_force_N_;

  double service_demand_N_{0.0};
  bool service_requested_{false};
  double service_onset_s_{0.0};
  bool emergency_latched_{false};
  double emergency_onset_s_{0.0};
};

} // namespace ifom::plant
