// The control law of a formation follower, chosen by the controller file's
// follower_law (docs/equations.md, "Formation follower"):
//
//   ifom_apf   the project's law: Eq. 23 plus the front's demanded acceleration fed
//              forward (apf_feedforward_gain), the reference gap
//              max(d_ij, D_vmin* + safe_gap_margin_m), the demand capped by the own
//              permitted speed and by the closing speed Eq. 9's room allows; the Vobc
//              then rate-limits it to max_jerk_mps3 and builds the brake up at that jerk.
//   paper_apf  the seed paper's law alone (Eq. 23-24): u = k1 tanh(D_v - d_ij) +
//              k2 tanh(v_i - v_j), d_ij = d_stop + v_j t_s, bounded by Eq. 26 only (no
//              jerk limit; the force for the demand at once, within the traction and
//              brake characteristic).
//   ploeg_cacc the constant-time-gap CACC of Ploeg, Scheepers, van Nunen, van de Wouw and
//              Nijmeijer ("Design and experimental evaluation of cooperative adaptive
//              cruise control", IEEE ITSC 2011): spacing policy d_r = r + h v_j
//              (r = standstill_distance_m, h = time_gap_s), e = D_v - d_r, and the
//              controller h du/dt = -u + k_p e + k_d de/dt + u_i with u_i the front's
//              demanded acceleration (V2V), integrated over the period from the demand
//              the Vobc gave last; rate-limited to max_jerk_mps3 like ifom_apf.
//
// The laws track a join's or split's moving reference the same way (its rate in the
// speed term, its second derivative fed forward; both 0 in a static formation), and the
// spacing protection (Follower::supervise: Eq. 10, service and emergency brake) is the
// same for all: a law that leaves less room than Eq. 9 meets the protection.
#pragma once

#include "ifom/common/config.hpp"

#include <memory>

namespace ifom::vobc {

// Eq. 23: u = k1 tanh(spacing error) + k2 tanh(v_i - v_j) [m/s^2].
double apf_acceleration_mps2(double k1_mps2, double k2_mps2, double spacing_error_m,
                             double speed_difference_mps);

enum class SpacingAction { follow, service_brake, emergency_brake };

struct SpacingStatus {
  bool v2v_fresh{false};
  double gap_m{};                            // D_v used for control: V2V if fresh, else radar [m]
  double protected_gap_m{};                  // the smaller of the V2V and radar gaps [m]
  double minimum_safe_gap_m{};               // Eq. 9 D_vmin (no V2V: own stop + L_safe) [m]
  double matched_minimum_safe_gap_m{};       // D_vmin*: matched speeds, grades previewed [m]
  double desired_gap_m{};                    // Eq. 24 d_ij [m]
  double reference_gap_m{};                  // the law's reference plus the offset [m]
  double spacing_error_m{};                  // gap_m - reference_gap_m [m]
  double front_speed_mps{};                  // [m/s]
  double front_demanded_acceleration_mps2{}; // fed forward [m/s^2]
  double formation_reference_gap_m{};        // the law's static reference, no offset [m]
  double reference_rate_mps{};               // do/dt of the manoeuvre's offset [m/s]
  double reference_acceleration_mps2{};      // d2o/dt2 [m/s^2]
  SpacingAction action{SpacingAction::follow};
};

// What a law reads of its own vehicle in a period.
struct FollowerMotion {
  double speed_mps{};            // v_j [m/s]
  double acceleration_mps2{};    // measured a_j [m/s^2]
  double permitted_speed_mps{};  // over the own length [m/s]
  double previous_demand_mps2{}; // the Vobc's demand of the last period, after its bounds [m/s^2]
  double dt_s{};                 // the control period [s]
};

class FollowerLaw {
public:
  virtual ~FollowerLaw() = default;
  // The formation's reference gap (without a manoeuvre's offset) from Eq. 24's d_ij and
  // Eq. 9's D_vmin* at matched speeds with the grades previewed [m].
  virtual double reference_gap_m(double desired_gap_m, double matched_minimum_safe_gap_m) const = 0;
  // The demand for the status (fresh V2V), before the Vobc's bounds [m/s^2].
  virtual double demand_mps2(const SpacingStatus &status, const FollowerMotion &own) const = 0;
  // true: the demand is rate-limited to max_jerk_mps3 and the brake built up at it;
  // false: Eq. 26's bounds only and the force at once.
  virtual bool jerk_limited() const = 0;
};

// The project's law (ifom_apf). own: the vehicle's parameters (brakes at its load).
class IfomApfLaw final : public FollowerLaw {
public:
  IfomApfLaw(const config::ControllerParams &controller, const config::VehicleParams &own);
  double reference_gap_m(double desired_gap_m, double matched_minimum_safe_gap_m) const override;
  double demand_mps2(const SpacingStatus &status, const FollowerMotion &own) const override;
  bool jerk_limited() const override { return true; }

private:
  config::ControllerParams controller_;
  double idle_time_s_;            // t_free [s]
  double emergency_braking_mps2_; // a_e at the vehicle's load [m/s^2]
};

// The paper's law (paper_apf).
class PaperApfLaw final : public FollowerLaw {
public:
  explicit PaperApfLaw(const config::ControllerParams &controller);
  double reference_gap_m(double desired_gap_m, double matched_minimum_safe_gap_m) const override;
  double demand_mps2(const SpacingStatus &status, const FollowerMotion &own) const override;
  bool jerk_limited() const override { return false; }

private:
  double k1_mps2_;
  double k2_mps2_;
};

// Ploeg et al.'s CACC (ploeg_cacc). Throws config::ConfigError without its parameters.
class PloegCaccLaw final : public FollowerLaw {
public:
  explicit PloegCaccLaw(const config::ControllerParams &controller);
  double reference_gap_m(double desired_gap_m, double matched_minimum_safe_gap_m) const override;
  double demand_mps2(const SpacingStatus &status, const FollowerMotion &own) const override;
  bool jerk_limited() const override { return true; }

private:
  double time_gap_s_; // h [s]
  double kp_per_s2_;  // k_p [1/s^2]
  double kd_per_s_;   // k_d [1/s]
};

// The law controller.follower_law names.
std::shared_ptr<const FollowerLaw> make_follower_law(const config::ControllerParams &controller,
                                                     const config::VehicleParams &own);

} // namespace ifom::vobc
