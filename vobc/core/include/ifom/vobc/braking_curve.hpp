// Braking curves: the distance a vehicle needs to brake from a speed v to a target speed
// v_t, and its inverse, the highest speed at a distance d from the target point.
//
// One family serves both the protection (emergency brake) and the driving function
// (service brake):
//
//   D(v) = v^2 / (2 a) + lag_s * v - target_speed^2 / (2 a) + exit_lag_s * v_t
//
// - emergency brake intervention (protection): a = guaranteed emergency deceleration
//   (with the downhill grade), lag_s = t_free, exit_lag_s = 0. D(v) is the distance the
//   vehicle runs from the moment the emergency brake is requested: t_free at speed v,
//   then constant deceleration (Eq. 9 of the seed, one vehicle).
// - service braking curve (driving function): a = the curve's deceleration,
//   lag_s = service brake idle time + a / (2 J), exit_lag_s = a / (2 J). This is the
//   distance of a jerk-limited braking (demand ramps 0 -> -a and -a -> 0 at the jerk
//   limit J) from v to v_t, started one brake idle time late:
//   (v^2 - v_t^2) / (2 a) + (v + v_t) a / (2 J) + t_idle v.
//   Tracking speed_mps(d) decelerates at a v / (v + a lag_s) < a, which tends to zero
//   with the speed: the last metres of a stop are an exponential approach with time
//   constant lag_s, so the stop needs no jerk step.
#pragma once

namespace ifom::vobc {

struct BrakingCurve {
  double deceleration_mps2{}; // a > 0 [m/s^2]
  double lag_s{};             // time at the initial speed before full deceleration [s]
  double exit_lag_s{};        // time at the target speed after the deceleration [s]

  // D(v): distance needed from speed_mps down to target_speed_mps [m].
  double distance_m(double speed_mps, double target_speed_mps) const;
  // The v >= 0 with D(v) = distance_m; 0 when even v = 0 does not fit [m/s].
  double speed_mps(double distance_m, double target_speed_mps) const;
  // d/dt of speed_mps(d) at curve speed curve_speed_mps when the distance shrinks at
  // vehicle_speed_mps: -vehicle_speed / D'(curve_speed) [m/s^2] (<= 0). Needs lag_s > 0
  // or curve_speed_mps > 0 (the service curves always have lag_s > 0).
  double slope_mps2(double curve_speed_mps, double vehicle_speed_mps) const;
};

} // namespace ifom::vobc
