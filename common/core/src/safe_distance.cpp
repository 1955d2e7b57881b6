#include "ifom/common/safe_distance.hpp"

#include <stdexcept>

namespace ifom::formation {

double ground_acceleration_mps2(double grade, double gravity_mps2) {
  return gravity_mps2 * grade;
}

double emergency_stopping_distance_m(double speed_mps, double idle_time_s,
                                     double emergency_deceleration_mps2,
                                     double ground_acceleration_mps2) {
  const double deceleration_mps2 = emergency_deceleration_mps2 + ground_acceleration_mps2;
  if (!(deceleration_mps2 > 0.0)) {
    throw std::domain_error("a_e + a_ground <= 0: the emergency brake cannot stop the vehicle");
  }
  return speed_mps * idle_time_s + speed_mps * speed_mps / (2.0 * deceleration_mps2);
}

double minimum_safe_distance_m(const BrakingState &front, const BrakingState &rear,
                               double safety_margin_m, double gravity_mps2) {
  const double rear_stop_m = emergency_stopping_distance_m(
      rear.speed_mps, rear.idle_time_s, rear.emergency_deceleration_mps2,
      ground_acceleration_mps2(rear.grade, gravity_mps2));
  const double front_stop_m = emergency_stopping_distance_m(
      front.speed_mps, front.idle_time_s, front.emergency_deceleration_mps2,
      ground_acceleration_mps2(front.grade, gravity_mps2));
  return rear_stop_m - front_stop_m + safety_margin_m;
}

double gap_m(double front_position_m, double front_length_m, double rear_position_m) {
  return front_position_m - front_length_m - rear_position_m;
}

double desired_gap_m(double standstill_distance_m, double time_gap_s, double rear_speed_mps) {
  return standstill_distance_m + rear_speed_mps * time_gap_s;
}

} // namespace ifom::formation
