#include "ifom/vobc/follower.hpp"

#include "ifom/common/safe_distance.hpp"
#include "ifom/vobc/braking_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ifom::vobc {

namespace {

void require(bool condition, const std::string &what) {
  if (!condition) {
    throw std::invalid_argument("VOBC formation parameters: " + what);
  }
}

// The front's state carried forward from its V2V time to now with its speed and
// acceleration (no reversing: a decelerating front stops).
struct Predicted {
  double position_m;
  double speed_mps;
};
Predicted predict(const FrontVehicle &front, double now_s) {
  const double age_s = std::max(0.0, now_s - front.sim_time_s);
  const double a = front.acceleration_mps2;
  if (a < 0.0 && front.speed_mps + a * age_s <= 0.0) {
    const double stop_s = front.speed_mps / -a;
    return {front.position_m + 0.5 * front.speed_mps * stop_s, 0.0};
  }
  return {front.position_m + front.speed_mps * age_s + 0.5 * a * age_s * age_s,
          std::max(0.0, front.speed_mps + a * age_s)};
}

// A join begins when the gap is farther than this from the reference after a topology
// change: closer, the APF closes it as in a static formation [m].
constexpr double kManoeuvreStart_m = 1.0;
// A join ends when the offset is within this of zero (the reference then steps by at
// most this: k1 x 0.05 m = 0.025 m/s^2 of demand, taken up by the jerk limit) [m].
constexpr double kManoeuvreEnd_m = 0.05;
// A V2V age beyond the lock-step's below this is the rounding of the step times, not a
// delay (a delay is whole periods of at least 1 ms) [s].
constexpr double kAgeTolerance_s = 1e-9;
// The held extra V2V age decays by this many seconds of age per second: a delay that
// shrinks narrows the reference gap at v x 0.01 m/s, far below the APF's closing (the
// reference does not move the follower noticeably) [s/s].
constexpr double kHeldAgeDecay = 0.01;

} // namespace

std::optional<VehicleAhead> vehicle_ahead(const MeasuredState &own, double now_s,
                                          const std::optional<FrontVehicle> &front,
                                          const RadarReading &radar, double v2v_timeout_s) {
  if (front && now_s - front->sim_time_s <= v2v_timeout_s) {
    const Predicted ahead = predict(*front, now_s);
    const double gap_m = formation::gap_m(ahead.position_m, front->length_m, own.position_m);
    return VehicleAhead{gap_m, radar.target ? std::min(gap_m, radar.gap_m) : gap_m,
                        ahead.speed_mps};
  }
  if (radar.target) {
    return VehicleAhead{radar.gap_m, radar.gap_m, 0.0};
  }
  return std::nullopt;
}

Follower::Follower(const config::ControllerParams &controller, const config::VehicleParams &vehicle,
                   const LineGeometry &geometry, double gravity_mps2)
    : controller_(controller), vehicle_(vehicle), geometry_(geometry),
      law_(make_follower_law(controller, vehicle)), gravity_mps2_(gravity_mps2) {
  require(controller.apf_k1_mps2 > 0.0 && controller.apf_k2_mps2 > 0.0,
          "apf_k1_mps2 and apf_k2_mps2 must be > 0");
  require(controller.apf_feedforward_gain >= 0.0, "apf_feedforward_gain must be >= 0");
  require(controller.safe_gap_margin_m > 0.0, "safe_gap_margin_m must be > 0");
  require(controller.standstill_distance_m >= 0.0 && controller.time_gap_s >= 0.0,
          "standstill_distance_m and time_gap_s must be >= 0");
  require(controller.v2v_timeout_s > 0.0, "v2v_timeout_s must be > 0");
  require(gravity_mps2 > 0.0, "gravity must be > 0");
  require(controller.spacing_preview_s >= 0.0, "spacing_preview_s must be >= 0");
  require(controller.manoeuvre_speed_difference_mps > 0.0 &&
              controller.manoeuvre_acceleration_mps2 > 0.0 && controller.manoeuvre_jerk_mps3 > 0.0,
          "manoeuvre_speed_difference_mps, manoeuvre_acceleration_mps2 and manoeuvre_jerk_mps3 "
          "must be > 0");
}

double Follower::previewed_minimum_safe_gap_m(const MeasuredState &own, double own_grade,
                                              double front_position_m, double front_speed_mps,
                                              const FrontVehicle &front,
                                              double extra_idle_s) const {
  const auto safe_gap_m = [&](double front_grade, double rear_grade) {
    const formation::BrakingState front_braking{front_speed_mps, front.idle_time_s,
                                                front.emergency_deceleration_mps2, front_grade};
    const formation::BrakingState rear_braking{
        front_speed_mps, vehicle_.emergency_brake_idle_time_s + extra_idle_s,
        vehicle_.emergency_brake_deceleration_mps2, rear_grade};
    return formation::minimum_safe_distance_m(front_braking, rear_braking,
                                              controller_.safety_margin_m, gravity_mps2_);
  };
  double worst_m = safe_gap_m(front.grade, own_grade);
  constexpr int kPreviewPoints = 8;
  for (int k = 1; k <= kPreviewPoints && controller_.spacing_preview_s > 0.0; ++k) {
    const double ahead_m =
        front_speed_mps * controller_.spacing_preview_s * k / static_cast<double>(kPreviewPoints);
    const double front_m = front_position_m + ahead_m;
    const double rear_m = own.position_m + ahead_m;
    const double front_grade = geometry_.conditions_under(front_m - front.length_m, front_m).grade;
    const double rear_grade = geometry_.conditions_under(rear_m - vehicle_.length_m, rear_m).grade;
    const double a_front = front.emergency_deceleration_mps2 +
                           formation::ground_acceleration_mps2(front_grade, gravity_mps2_);
    const double a_rear = vehicle_.emergency_brake_deceleration_mps2 +
                          formation::ground_acceleration_mps2(rear_grade, gravity_mps2_);
    if (a_front > 0.0 && a_rear > 0.0) {
      worst_m = std::max(worst_m, safe_gap_m(front_grade, rear_grade));
    }
  }
  return worst_m;
}

SpacingStatus Follower::supervise(const MeasuredState &own, double own_grade, double now_s,
                                  const std::optional<FrontVehicle> &front,
                                  const RadarReading &radar, double lockstep_age_s) {
  SpacingStatus status;
  const double own_speed_mps = own.speed_mps;
  const double own_a_mps2 = vehicle_.emergency_brake_deceleration_mps2 +
                            formation::ground_acceleration_mps2(own_grade, gravity_mps2_);
  status.desired_gap_m = formation::desired_gap_m(controller_.standstill_distance_m,
                                                  controller_.time_gap_s, own_speed_mps);
  status.v2v_fresh = front && now_s - front->sim_time_s <= controller_.v2v_timeout_s;
  const double margin_m = controller_.safe_gap_margin_m;

  bool emergency = false;
  if (status.v2v_fresh) {
    const Predicted ahead = predict(*front, now_s);
    const double beyond_s = now_s - front->sim_time_s - lockstep_age_s;
    const double extra_idle_s = beyond_s > kAgeTolerance_s ? beyond_s : 0.0;
    if (std::isfinite(lockstep_age_s)) { // called once per lock-step period
      held_extra_age_s_ =
          std::max(extra_idle_s, held_extra_age_s_ - kHeldAgeDecay * lockstep_age_s);
    }
    status.front_speed_mps = ahead.speed_mps;
    status.front_demanded_acceleration_mps2 = front->demanded_acceleration_mps2;
    status.gap_m = formation::gap_m(ahead.position_m, front->length_m, own.position_m);
    status.protected_gap_m = radar.target ? std::min(status.gap_m, radar.gap_m) : status.gap_m;
    const double front_a_mps2 = front->emergency_deceleration_mps2 +
                                formation::ground_acceleration_mps2(front->grade, gravity_mps2_);
    if (own_a_mps2 > 0.0 && front_a_mps2 > 0.0) {
      const formation::BrakingState front_braking{ahead.speed_mps, front->idle_time_s,
                                                  front->emergency_deceleration_mps2, front->grade};
      const formation::BrakingState own_braking{
          own_speed_mps, vehicle_.emergency_brake_idle_time_s + extra_idle_s,
          vehicle_.emergency_brake_deceleration_mps2, own_grade};
      status.minimum_safe_gap_m = formation::minimum_safe_distance_m(
          front_braking, own_braking, controller_.safety_margin_m, gravity_mps2_);
      status.matched_minimum_safe_gap_m = previewed_minimum_safe_gap_m(
          own, own_grade, ahead.position_m, ahead.speed_mps, *front, held_extra_age_s_);
    } else {
      emergency = true; // a brake that cannot beat the grade: Eq. 9 has no value
    }
    emergency = emergency || front->emergency_braking;
  } else {
    // No usable V2V: the front is taken as standing where the radar sees its rear; no
    // radar target means none within the radar's range.
    status.gap_m = radar.target ? radar.gap_m : std::numeric_limits<double>::infinity();
    status.protected_gap_m = status.gap_m;
    status.minimum_safe_gap_m =
        own_a_mps2 > 0.0 ? formation::emergency_stopping_distance_m(
                               own_speed_mps, vehicle_.emergency_brake_idle_time_s,
                               vehicle_.emergency_brake_deceleration_mps2,
                               formation::ground_acceleration_mps2(own_grade, gravity_mps2_)) +
                               controller_.safety_margin_m
                         : 0.0;
    emergency = own_a_mps2 <= 0.0 ||
                (own_speed_mps > 0.0 && radar.target && radar.gap_m < status.minimum_safe_gap_m);
    status.matched_minimum_safe_gap_m = status.minimum_safe_gap_m;
  }
  // d_ij widened by the held extra V2V age (0 in the lock-step): a delay needs a longer
  // time gap (docs/equations.md, "An older V2V").
  status.formation_reference_gap_m = law_->reference_gap_m(
      status.desired_gap_m + own_speed_mps * held_extra_age_s_, status.matched_minimum_safe_gap_m);
  own_braking_mps2_ = own_a_mps2;
  if (start_pending_ && status.v2v_fresh) {
    start_pending_ = false;
    const double offset_m = status.gap_m - status.formation_reference_gap_m;
    if (manoeuvre_requested_ || std::abs(offset_m) > kManoeuvreStart_m) {
      // From where the vehicle is, so the demand continues without a step; but never
      // moving faster than the manoeuvre's limits (standing behind a moving vehicle, the
      // APF then accelerates at its comfort limits to catch the reference up).
      const double w_max = controller_.manoeuvre_speed_difference_mps;
      const double b = controller_.manoeuvre_acceleration_mps2;
      manoeuvre_ = ManoeuvreProfile{
          offset_m, std::clamp(status.front_speed_mps - own_speed_mps, -w_max, w_max),
          std::clamp(front->acceleration_mps2 - own.acceleration_mps2, -b, b)};
    }
    manoeuvre_requested_ = false;
  }
  status.reference_gap_m = status.formation_reference_gap_m;
  if (manoeuvre_) {
    status.reference_gap_m += manoeuvre_->offset_m;
    status.reference_rate_mps = manoeuvre_->rate_mps;
    status.reference_acceleration_mps2 = manoeuvre_->acceleration_mps2;
  }
  status.spacing_error_m = status.gap_m - status.reference_gap_m;

  emergency = emergency || status.protected_gap_m < status.minimum_safe_gap_m;
  if (!status.v2v_fresh || status.protected_gap_m < status.minimum_safe_gap_m + 0.5 * margin_m) {
    service_brake_latched_ = true;
  } else if (status.protected_gap_m >= status.minimum_safe_gap_m + margin_m) {
    service_brake_latched_ = false;
  }
  status.action = emergency                ? SpacingAction::emergency_brake
                  : service_brake_latched_ ? SpacingAction::service_brake
                                           : SpacingAction::follow;
  return status;
}

} // namespace ifom::vobc

namespace ifom::vobc {

void Follower::reset() {
  service_brake_latched_ = false;
  start_pending_ = true;
  manoeuvre_requested_ = false;
  manoeuvre_.reset();
}

void Follower::advance_manoeuvre(const SpacingStatus &status, double target_gap_m,
                                 double permitted_speed_mps, double dt_s) {
  if (!manoeuvre_ || !status.v2v_fresh) {
    return; // without V2V the spacing protection brakes; the offset waits
  }
  ManoeuvreProfile &m = *manoeuvre_;
  const double b = controller_.manoeuvre_acceleration_mps2;
  const double jerk = controller_.manoeuvre_jerk_mps3;
  const double ramp_s = b / (2.0 * jerk);
  const double to_go_m = target_gap_m - status.formation_reference_gap_m - m.offset_m;
  const double front_mps = status.front_speed_mps;
  // The speed difference the offset may have at its distance from the target, and the
  // curve it follows (its slope is fed forward, as the driving function does).
  BrakingCurve curve{b, ramp_s, 0.0};
  double sign = 1.0; // opening
  double limit_mps = controller_.manoeuvre_speed_difference_mps;
  if (to_go_m < 0.0) {
    sign = -1.0;
    // Eq. 9 at speed difference w grows by w (t_free + v_i / a_j) + w^2 / (2 a_j); the
    // relative braking adds w^2 / (2 b) + w b / (2 J): one curve of deceleration
    // 1 / (1 / a_j + 1 / b) and lag t_free + v_i / a_j + b / (2 J), on the offset.
    const double a_j = own_braking_mps2_;
    if (a_j > 0.0) {
      curve = BrakingCurve{1.0 / (1.0 / a_j + 1.0 / b),
                           vehicle_.emergency_brake_idle_time_s + front_mps / a_j + ramp_s, 0.0};
    }
    // Never above the own permitted speed less the ATO margin.
    limit_mps = std::min(
        limit_mps, std::max(0.0, permitted_speed_mps - controller_.limit_margin_mps - front_mps));
  } else {
    limit_mps = std::min(limit_mps, front_mps); // the leaver cannot run backwards
  }
  const double distance_m = sign < 0.0 ? std::min(-to_go_m, std::max(0.0, m.offset_m)) : to_go_m;
  const double curve_mps = curve.speed_mps(distance_m, 0.0);
  const double wanted_mps = std::min(limit_mps, curve_mps); // >= 0
  double slope_mps2 = 0.0; // d(wanted speed difference)/dt along the curve
  if (curve_mps <= limit_mps && curve_mps > 0.0) {
    slope_mps2 = curve.slope_mps2(curve_mps, std::abs(m.rate_mps));
  }
  const double wanted_rate_mps = sign * wanted_mps;
  const double raw_mps2 =
      sign * slope_mps2 + controller_.speed_gain_per_s * (wanted_rate_mps - m.rate_mps);
  const double bounded_mps2 = std::clamp(raw_mps2, -b, b);
  m.acceleration_mps2 += std::clamp(bounded_mps2 - m.acceleration_mps2, -jerk * dt_s, jerk * dt_s);
  m.offset_m += m.rate_mps * dt_s + 0.5 * m.acceleration_mps2 * dt_s * dt_s;
  m.rate_mps += m.acceleration_mps2 * dt_s;
  const bool joined = target_gap_m <= status.formation_reference_gap_m &&
                      std::abs(m.offset_m) < kManoeuvreEnd_m &&
                      std::abs(m.rate_mps) < kManoeuvreEnd_m;
  if (joined) {
    manoeuvre_.reset();
  }
}

} // namespace ifom::vobc
