#include "ifom/vobc/follower_law.hpp"

#include "ifom/common/param_spec.hpp"

#include <algorithm>
#include <cmath>

namespace ifom::vobc {

double apf_acceleration_mps2(double k1_mps2, double k2_mps2, double spacing_error_m,
                             double speed_difference_mps) {
  return k1_mps2 * std::tanh(spacing_error_m) + k2_mps2 * std::tanh(speed_difference_mps);
}

IfomApfLaw::IfomApfLaw(const config::ControllerParams &controller, const config::VehicleParams &own)
    : controller_(controller), idle_time_s_(own.emergency_brake_idle_time_s),
      emergency_braking_mps2_(own.emergency_brake_deceleration_mps2) {}

double IfomApfLaw::reference_gap_m(double desired_gap_m, double matched_minimum_safe_gap_m) const {
  // The reference keeps the margin above Eq. 9 at matched speeds (the grades and the
  // vehicles' brakes); the speed difference is the APF's k2 term's to remove. With the
  // instantaneous D_vmin (which moves by v / a_e metres per m/s of speed difference) in
  // the reference, the gain from speed to spacing becomes so high that every follower
  // brakes harder than the one ahead and the formation is string-unstable.
  return std::max(desired_gap_m, matched_minimum_safe_gap_m + controller_.safe_gap_margin_m);
}

double IfomApfLaw::demand_mps2(const SpacingStatus &status, const FollowerMotion &own) const {
  const double own_speed_mps = own.speed_mps;
  // A manoeuvre's moving reference: its rate in the speed term, its second derivative
  // fed forward (both 0 in a static formation).
  const double apf_mps2 =
      apf_acceleration_mps2(controller_.apf_k1_mps2, controller_.apf_k2_mps2,
                            status.spacing_error_m,
                            status.front_speed_mps - own_speed_mps - status.reference_rate_mps) +
      controller_.apf_feedforward_gain * status.front_demanded_acceleration_mps2 -
      status.reference_acceleration_mps2;
  const double limit_cap_mps2 =
      controller_.speed_gain_per_s *
      (own.permitted_speed_mps - controller_.limit_margin_mps - own_speed_mps);
  // Eq. 9 grows by (t_free + v / a_e) metres per m/s the follower is faster than the
  // front: it may close in only as fast as the room above D_vmin + half the margin allows.
  const double metres_per_mps = idle_time_s_ + own_speed_mps / emergency_braking_mps2_;
  const double room_m = status.protected_gap_m - status.matched_minimum_safe_gap_m -
                        0.5 * controller_.safe_gap_margin_m;
  const double closing_allowed_mps = std::max(0.0, room_m) / metres_per_mps;
  const double closing_cap_mps2 =
      controller_.apf_feedforward_gain * status.front_demanded_acceleration_mps2 +
      controller_.speed_gain_per_s * (status.front_speed_mps + closing_allowed_mps - own_speed_mps);
  return std::min({apf_mps2, limit_cap_mps2, closing_cap_mps2});
}

PaperApfLaw::PaperApfLaw(const config::ControllerParams &controller)
    : k1_mps2_(controller.apf_k1_mps2), k2_mps2_(controller.apf_k2_mps2) {}

double PaperApfLaw::reference_gap_m(double desired_gap_m, double) const {
  return desired_gap_m; // Eq. 24 alone
}

double PaperApfLaw::demand_mps2(const SpacingStatus &status, const FollowerMotion &own) const {
  return apf_acceleration_mps2(k1_mps2_, k2_mps2_, status.spacing_error_m,
                               status.front_speed_mps - own.speed_mps - status.reference_rate_mps) -
         status.reference_acceleration_mps2;
}

namespace {
const config::ControllerParams &checked_cacc(const config::ControllerParams &controller) {
  config::ControllerParams cacc = controller;
  cacc.follower_law = config::FollowerLaw::ploeg_cacc;
  config::check_follower_law(cacc);
  return controller;
}
} // namespace

PloegCaccLaw::PloegCaccLaw(const config::ControllerParams &controller)
    : time_gap_s_(checked_cacc(controller).time_gap_s), kp_per_s2_(*controller.cacc_kp_per_s2),
      kd_per_s_(*controller.cacc_kd_per_s) {}

double PloegCaccLaw::reference_gap_m(double desired_gap_m, double) const {
  return desired_gap_m; // r + h v_j: Eq. 24's form with the own speed
}

double PloegCaccLaw::demand_mps2(const SpacingStatus &status, const FollowerMotion &own) const {
  // e = D_v - (r + h v_j + o), de/dt = v_i - v_j - h a_j - do/dt; a moving reference's
  // d2o/dt2 is taken off the input so that e'' + k_d e' + k_p e = 0 holds with it too.
  const double error_rate_mps = status.front_speed_mps - own.speed_mps -
                                time_gap_s_ * own.acceleration_mps2 - status.reference_rate_mps;
  const double input_mps2 = kp_per_s2_ * status.spacing_error_m + kd_per_s_ * error_rate_mps +
                            status.front_demanded_acceleration_mps2 -
                            status.reference_acceleration_mps2;
  // h du/dt = -u + input over one period, from the demand last given (Euler).
  return own.previous_demand_mps2 +
         own.dt_s / time_gap_s_ * (input_mps2 - own.previous_demand_mps2);
}

std::shared_ptr<const FollowerLaw> make_follower_law(const config::ControllerParams &controller,
                                                     const config::VehicleParams &own) {
  switch (controller.follower_law) {
  case config::FollowerLaw::paper_apf:
    return std::make_shared<PaperApfLaw>(controller);
  case config::FollowerLaw::ploeg_cacc:
    return std::make_shared<PloegCaccLaw>(controller);
  case config::FollowerLaw::ifom_apf:
    break;
  }
  return std::make_shared<IfomApfLaw>(controller, own);
}

} // namespace ifom::vobc
