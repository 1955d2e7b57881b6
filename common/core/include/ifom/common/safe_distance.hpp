// The spacing formulas of a formation (the seed paper's Eq. 8-9 and Eq. 24), shared by
// the VOBC's follower protection and the report, which applies them to recorded data.
// Readings of the paper: docs/evaluation.md.
#pragma once

namespace ifom::formation {

// a_ground = g * grade, grade rise/run positive uphill in the running direction: on an
// uphill grade gravity adds to the brake's deceleration, on a downhill grade it takes
// away from it (small-angle: sin(atan(grade)) ~ grade) [m/s^2].
double ground_acceleration_mps2(double grade, double gravity_mps2);

// The emergency stopping distance of one vehicle: v t_free + v^2 / (2 (a_e + a_ground)).
// Throws std::domain_error if a_e + a_ground <= 0 (the vehicle cannot stop there).
double emergency_stopping_distance_m(double speed_mps, double idle_time_s,
                                     double emergency_deceleration_mps2,
                                     double ground_acceleration_mps2);

struct BrakingState {
  double speed_mps{};                   // v_brake: the speed at the instant [m/s]
  double idle_time_s{};                 // t_free [s]
  double emergency_deceleration_mps2{}; // a_e, > 0 [m/s^2]
  double grade{};                       // under the vehicle, rise/run, + uphill [-]
};
// Eq. 9: D_vmin = L_jstop - L_istop + L_safe, each stopping distance with that
// vehicle's own speed, idle time, emergency deceleration and grade.
double minimum_safe_distance_m(const BrakingState &front, const BrakingState &rear,
                               double safety_margin_m, double gravity_mps2);

// D_vij = x_i - L_i - x_j: from the front vehicle's rear to the rear vehicle's front.
double gap_m(double front_position_m, double front_length_m, double rear_position_m);

// Eq. 24: d_ij = d_stop + v_j t_s, the desired gap (same measure as D_v) [m].
double desired_gap_m(double standstill_distance_m, double time_gap_s, double rear_speed_mps);

} // namespace ifom::formation
