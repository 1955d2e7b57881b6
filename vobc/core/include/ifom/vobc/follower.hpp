// Formation following (IFOM, a member behind the leader): the artificial potential field
// controller of the seed paper (Eq. 23-26) and the on-board spacing protection of Eq. 9.
//
// Inputs and where they come from (docs/equations.md, "Formation follower"):
// - V2V from the vehicle ahead (one period old in the lock-step, see the node): its front
//   position, speed, measured and demanded acceleration, length, emergency idle time t_free,
//   emergency deceleration a_e, the grade under it, whether it is emergency braking.
//   Its position is carried forward over the age of the message with its speed and
//   acceleration.
//   A sample older than the lock-step's one period (the V2V channel's delay or a lost
//   sample, v2v_channel.hpp) is carried forward the same way, and its extra age counts
//   as own idle time in Eq. 9 (D_vmin grows by v_j x the extra age): the follower would
//   learn of the front's emergency brake that much later. The reference gap widens by
//   the same, with the extra age held at its peak (decaying slowly): d_ij + v_j x held
//   age, and D_vmin* with it.
// - the plant's radar: the gap to the rear of the vehicle ahead, measured now, noisy.
// The controller uses the V2V gap (smooth, exact in this simulation up to the one-period
// prediction); the protection uses the smaller of the V2V gap and the radar gap, so a
// disagreement of the radar's noise can only make it more cautious. Without fresh V2V
// the controller has no speed or acceleration of the front and the follower brakes.
//
// Spacing (Eq. 24, read as a gap, docs/evaluation.md): d_ij = d_stop + v_j t_s. The
// follower law (follower_law.hpp, the controller's follower_law) turns d_ij and D_vmin*
// into the reference gap and the spacing status into a demand. D_vmin* is Eq. 9 with
// both vehicles at the front's speed, their idle times and emergency decelerations, and
// the grades under each of them now and at every spacing_preview_s / 8 up to
// spacing_preview_s ahead (both carried forward at the front's speed, along the line):
// the largest. The project's law keeps max(d_ij, D_vmin* + safe_gap_margin_m): where
// d_ij alone would be closer than safe (the front on a steeper uphill than the rear, or
// on a milder downhill) the follower keeps the safe distance instead, and it opens the
// gap before it gets there: on a 2.5 % downhill at 21 m/s with a_e = 1.4 m/s^2, one per
// mille of grade between the vehicles moves D_vmin by 1.6 m. The paper's law keeps d_ij.
//
// Joining and splitting (docs/equations.md, "Joining and splitting"): after a topology
// change (reset()) the reference gap may be moved: d_r = d_ref + o(t), where the offset
// o starts at the gap the vehicle has (o = D_v - d_ref, its rate v_i - v_j, its second
// derivative a_i - a_j: no step in the demand; clamped to the manoeuvre's speed
// difference and acceleration) and moves to a target offset
// (advance_manoeuvre: 0 to join, single-vehicle spacing - d_ref to leave) at most
// manoeuvre_speed_difference_mps, with |d2o/dt2| <= manoeuvre_acceleration_mps2 changing
// at most manoeuvre_jerk_mps3. Closing, the rate also obeys Eq. 9: the closing speed w
// keeps o >= w (t_free,j + v_i / a_j) + w^2 / (2 a_j) + w^2 / (2 b) + w b / (2 J), the
// growth of D_vmin at speed difference w plus the relative braking to w = 0 (b, J the
// manoeuvre limits, a_j = a_e,j + a_ground,j), so D_v - D_vmin >= safe_gap_margin_m
// while the reference is tracked; and the joiner never aims above its permitted speed.
// The APF then tracks the moving reference: the speed term compares with its rate and
// its second derivative is fed forward (u = k1 tanh(D_v - d_r) + k2 tanh(v_i - v_j - do/dt)
// + g_ff a_dem,i - d2o/dt2); with o = 0 (a static formation) this is the law above.
// A join starts when the gap is more than kManoeuvreStart_m (follower.cpp) off the
// reference and ends when o is back within kManoeuvreEnd_m of 0.
//
// Protection actions, evaluated every period on the protected gap:
//   emergency brake   gap < D_vmin (Eq. 10 violated), or the vehicle ahead is emergency
//                     braking (V2V), or V2V is stale and the radar gap is below the own
//                     emergency stopping distance + L_safe (the front taken as standing)
//   service brake     gap < D_vmin + safe_gap_margin_m / 2 (released at D_vmin +
//                     safe_gap_margin_m), or V2V stale (older than v2v_timeout_s)
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/vobc/follower_law.hpp"
#include "ifom/vobc/types.hpp"

#include <limits>
#include <optional>

namespace ifom::vobc {

// The vehicle ahead as its V2V broadcast describes it (mirrors ifom::msg::V2VMessage).
struct FrontVehicle {
  double sim_time_s{};                  // time of the state it describes [s]
  double position_m{};                  // front chainage [m]
  double speed_mps{};                   // [m/s]
  double acceleration_mps2{};           // measured [m/s^2]
  double demanded_acceleration_mps2{};  // its VOBC's demand for the next period [m/s^2]
  double length_m{};                    // [m]
  double idle_time_s{};                 // emergency brake idle time t_free [s]
  double emergency_deceleration_mps2{}; // guaranteed a_e, > 0 [m/s^2]
  double grade{};                       // under it, rise/run, + uphill [-]
  bool emergency_braking{false};
};

// The plant's radar (mirrors the radar fields of ifom::msg::SensorData).
struct RadarReading {
  bool target{false};         // a vehicle ahead within range
  double gap_m{};             // rear of the vehicle ahead - own front [m]
  double closing_speed_mps{}; // own speed - speed ahead [m/s]
};

// The vehicle ahead's rear as seen from the own front: the V2V gap (carried forward to
// now) when fresh, else the radar's; the protected gap is the smaller of both.
struct VehicleAhead {
  double control_gap_m{};   // [m]
  double protected_gap_m{}; // [m]
  double speed_mps{};       // V2V speed, 0 (taken as standing) with the radar only [m/s]
};
std::optional<VehicleAhead> vehicle_ahead(const MeasuredState &own, double now_s,
                                          const std::optional<FrontVehicle> &front,
                                          const RadarReading &radar, double v2v_timeout_s);

// The offset of the reference gap during a join or split.
struct ManoeuvreProfile {
  double offset_m{};          // o [m]
  double rate_mps{};          // do/dt [m/s]
  double acceleration_mps2{}; // d2o/dt2 [m/s^2]
};

class Follower {
public:
  // Throws std::invalid_argument if a formation parameter is out of range.
  Follower(const config::ControllerParams &controller, const config::VehicleParams &vehicle,
           const LineGeometry &geometry, double gravity_mps2);

  // One period: the spacing and the protection's action. own_grade: the mean grade under
  // the own vehicle [-]. front: the latest V2V sample of the vehicle ahead, if any.
  // lockstep_age_s: the age a V2V sample has in the lock-step (one period); the age of
  // front beyond it (a delayed or lost sample of the V2V channel, v2v_channel.hpp) is
  // added to the own idle time in Eq. 9 (the follower learns of the front's braking that
  // much later); infinity credits none [s].
  SpacingStatus supervise(const MeasuredState &own, double own_grade, double now_s,
                          const std::optional<FrontVehicle> &front, const RadarReading &radar,
                          double lockstep_age_s = std::numeric_limits<double>::infinity());

  // The law's demand for the status (fresh V2V only), before the Vobc's bounds [m/s^2].
  double demand_mps2(const SpacingStatus &status, const FollowerMotion &own) const {
    return law_->demand_mps2(status, own);
  }
  // The follower law the controller file names (follower_law.hpp).
  const FollowerLaw &law() const { return *law_; }

  // A new vehicle ahead or role (topology change): the service brake latch and the
  // manoeuvre are cleared; the next fresh V2V decides whether a join begins.
  void reset();
  // Forces a manoeuvre to begin at the next fresh V2V even with the gap at the reference
  // (a split: the target moves away from it).
  void begin_manoeuvre() { manoeuvre_requested_ = true; }
  // Moves the offset one period towards target_gap_m - the formation reference (the
  // formation reference itself to join), within the limits of the header comment.
  // permitted_speed_mps: the own permitted speed (a joiner does not aim above it).
  void advance_manoeuvre(const SpacingStatus &status, double target_gap_m,
                         double permitted_speed_mps, double dt_s);
  const std::optional<ManoeuvreProfile> &manoeuvre() const { return manoeuvre_; }

private:
  // D_vmin* of the spacing comment: matched speeds, grades now and over the preview.
  // extra_idle_s: the V2V's age beyond the lock-step's, added to the own idle time [s].
  double previewed_minimum_safe_gap_m(const MeasuredState &own, double own_grade,
                                      double front_position_m, double front_speed_mps,
                                      const FrontVehicle &front, double extra_idle_s) const;

  config::ControllerParams controller_;
  config::VehicleParams vehicle_;
  const LineGeometry &geometry_; // outlives the follower
  std::shared_ptr<const FollowerLaw> law_;
  double gravity_mps2_;
  bool service_brake_latched_{false};
  bool start_pending_{false};       // the first fresh V2V after reset() may begin a join
  bool manoeuvre_requested_{false}; // begin even at the reference (split)
  std::optional<ManoeuvreProfile> manoeuvre_;
  double own_braking_mps2_{}; // a_e + a_ground under the own vehicle, last supervise [m/s^2]
  // The V2V's extra age, held at its peak and decaying at kHeldAgeDecay: what widens the
  // reference gap (a steady delay widens it steadily, a lost sample does not make it
  // jump back and forth) [s].
  double held_extra_age_s_{};
};

} // namespace ifom::vobc
