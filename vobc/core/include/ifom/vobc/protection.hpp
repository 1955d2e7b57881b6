// Speed supervision (ATP-like protection) of one vehicle running forward on the main
// track.
//
// Permitted speed: the most restrictive line speed limit over the vehicle's length,
// [front - length, front], and the vehicle's design speed. A limit that rises is thus
// permitted only when the rear has cleared the lower one.
//
// Targets ahead of the front: every speed limit that begins lower than the limit before
// it (LineGeometry::limit_changes), and the supervised location of the movement
// authority. The end of authority is the destination's stopping point; the supervised
// location, the point the vehicle must not pass even when the emergency brake is
// applied at the intervention curve, lies L_safe (ControllerParams::safety_margin_m)
// beyond it. An EB curve that ends exactly at the stopping point would be violated by
// every station stop: with the idle time t_free the curve falls linearly to zero
// (v ~ d / t_free), a braking parabola with a finite deceleration (v ~ sqrt(d)) crosses
// it near the point.
//
// Two levels of intervention, both above the driving function's targets:
// - service brake intervention (SBI): speed above the permitted speed over the length:
//   full service brake, released when the speed is back to permitted - limit_margin.
// - emergency brake (EB), latched until standstill:
//     v > permitted + overspeed_eb_margin, or
//     v > the EB intervention curve to a lower limit ahead (target: that limit +
//         overspeed_eb_margin at its start; never below that target speed), or to the
//         supervised location (target 0).
//   The EB intervention curve is BrakingCurve{a_e, t_free, 0}: the distance
//   v t_free + (v^2 - v_t^2) / (2 a_e) run after the request. a_e is the guaranteed
//   emergency deceleration reduced by the steepest downhill grade between the rear and
//   the target (a_e + g S_min, S_min <= 0; an uphill grade is not credited), the a_ground
//   of Eq. 9.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/vobc/braking_curve.hpp"
#include "ifom/vobc/types.hpp"

#include <optional>
#include <vector>

namespace ifom::vobc {

struct ProtectionStatus {
  double permitted_speed_front_mps{}; // permitted speed at the front [m/s]
  double permitted_speed_mps{};       // permitted speed over the vehicle's length [m/s]
  double eb_intervention_speed_mps{}; // the lowest EB trigger speed at this point [m/s]
  bool service_brake_intervention{false};
  bool emergency_brake{false}; // latched until standstill
};

class Protection {
public:
  Protection(const config::ControllerParams &controller, const config::VehicleParams &vehicle,
             const LineGeometry &geometry, double gravity_mps2);

  // One control period. end_of_authority_m: the stopping point the vehicle must stop at,
  // none when it has no movement authority to supervise (standing, no command, or a
  // formation follower, whose authority is the vehicle ahead). rear_m: the rear of what
  // the permitted speed must hold over; none: the vehicle's own rear. A formation leader
  // passes the rear of its formation's last member, so a limit holds until the whole
  // formation has cleared it.
  ProtectionStatus supervise(const MeasuredState &state, std::optional<double> end_of_authority_m,
                             std::optional<double> rear_m = std::nullopt);
  // Latches the emergency brake (a follower's spacing protection, a driver's emergency
  // stop); released at standstill like any emergency brake.
  void request_emergency_brake() { emergency_brake_latched_ = true; }

  // Permitted speed over [rear_m, front_m]: line limits and the design speed [m/s].
  double permitted_speed_over(double rear_m, double front_m) const;
  // EB intervention curve with the steepest downhill grade on [from_m, to_m].
  BrakingCurve emergency_curve(double from_m, double to_m) const;
  // The point beyond the end of authority that is never passed [m].
  double supervised_location_m(double end_of_authority_m) const;

  bool emergency_brake_latched() const { return emergency_brake_latched_; }

private:
  config::ControllerParams controller_;
  config::VehicleParams vehicle_;
  const LineGeometry &geometry_; // outlives the protection
  double gravity_mps2_;
  bool emergency_brake_latched_{false};
  bool service_brake_intervention_{false};
};

// A speed limit ahead that is lower than the limit just before its start.
struct LowerLimit {
  double start_m{};   // where the front must be at or below limit_mps [m]
  double limit_mps{}; // the limit, capped at the design speed [m/s]
};
// Every lower limit that begins in (from_m, to_m], in order.
std::vector<LowerLimit> lower_limits_ahead(const LineGeometry &geometry, double from_m, double to_m,
                                           double max_speed_mps);

// Steepest downhill slope on [from_m, to_m] of the line, vertical curves included, as
// a slope <= 0 [-].
double steepest_downhill_slope(const LineGeometry &geometry, double from_m, double to_m);

} // namespace ifom::vobc
