#include "ifom/vobc/braking_curve.hpp"

#include <algorithm>
#include <cmath>

namespace ifom::vobc {

double BrakingCurve::distance_m(double speed_mps, double target_speed_mps) const {
  const double a = deceleration_mps2;
  return (speed_mps * speed_mps - target_speed_mps * target_speed_mps) / (2.0 * a) +
         lag_s * speed_mps + exit_lag_s * target_speed_mps;
}

double BrakingCurve::speed_mps(double distance_m, double target_speed_mps) const {
  // Positive root of v^2 / (2 a) + lag v - (v_t^2 / (2 a) - exit_lag v_t + d) = 0.
  const double a = deceleration_mps2;
  const double a_lag = a * lag_s;
  const double discriminant = a_lag * a_lag + 2.0 * a * distance_m +
                              target_speed_mps * target_speed_mps -
                              2.0 * a * exit_lag_s * target_speed_mps;
  if (discriminant <= a_lag * a_lag) {
    return 0.0;
  }
  return std::max(0.0, std::sqrt(discriminant) - a_lag);
}

double BrakingCurve::slope_mps2(double curve_speed_mps, double vehicle_speed_mps) const {
  const double distance_per_speed_s = curve_speed_mps / deceleration_mps2 + lag_s; // D'(v)
  return -vehicle_speed_mps / distance_per_speed_s;
}

} // namespace ifom::vobc
