// Driving function of a single vehicle or formation leader: target speed, acceleration
// demand and its conversion to traction/brake forces.
//
// Target speed = min(profile speed, ATO ceiling):
// - profile speed: the external speed curve v(t - departure) (SpeedCurveProfile), or for
//   the ATO profile the permitted speed minus limit_margin_mps;
// - ATO ceiling: the permitted speed over the vehicle's length minus limit_margin_mps,
//   the service braking curve (max_deceleration_mps2) to every lower limit ahead, aiming
//   at that limit minus limit_margin_mps, and the station braking curve
//   (stopping_deceleration_mps2) to the stopping point. The curves are the jerk-limited
//   ones of braking_curve.hpp with the service brake idle time in their lag, so the
//   brake applied from release still follows them. The precise stop comes from the
//   station braking curve alone.
// - creep: after the speed curve's maximum, while the stopping point is ahead, the
//   profile speed does not fall below kCreepSpeed_mps (driving.cpp), so a speed curve
//   that ends short of the stopping point still hands over to the station braking curve.
//
// Control law: a_dem = feed-forward (the target's time derivative) + speed_gain_per_s
// (v_target - v), clamped to [-max_deceleration_mps2, max_acceleration_mps2] (Eq. 26),
// then rate limited to max_jerk_mps3 (Eq. 12). Forces: F = delta M a_dem + M g S(centre) +
// F_rolling (Eq. 13); traction = F clamped to min(F_max, P_max / v), service brake = -F
// clamped to delta M a_sb, with a coast band (ForceAllocator).
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/vobc/braking_curve.hpp"
#include "ifom/vobc/types.hpp"

namespace ifom::vobc {

struct SpeedSample {
  double speed_mps{};  // [m/s]
  double slope_mps2{}; // dv/dt of the curve [m/s^2]
};

// The external speed curve v(t), t from the departure: linear between samples, the
// first sample's speed before the first time, 0 after the last time.
class SpeedCurveProfile {
public:
  SpeedCurveProfile() = default; // no curve (ATO): 0 everywhere
  // Throws std::invalid_argument unless the columns have equal sizes, times strictly
  // increase and speeds are >= 0.
  explicit SpeedCurveProfile(config::SpeedCurve curve);

  SpeedSample at(double time_s) const;
  bool empty() const { return curve_.time_s.empty(); }
  // Time of the first maximum of the curve [s]: from then on the curve decelerates.
  double peak_time_s() const { return peak_time_s_; }

private:
  config::SpeedCurve curve_;
  double peak_time_s_{};
};

// Comfort limits (Eq. 26) and jerk limit (Eq. 12) on the acceleration demand.
class DemandShaper {
public:
  DemandShaper(double max_acceleration_mps2, double max_deceleration_mps2, double max_jerk_mps3);

  // Clamps raw_mps2 to the comfort limits, then moves the demand towards it by at most
  // max_jerk dt. Returns the new demand [m/s^2].
  double shape(double raw_mps2, double dt_s);
  // Sets the demand without limits (after a protection intervention or a hold).
  void reset(double demand_mps2) { demand_mps2_ = demand_mps2; }
  double demand_mps2() const { return demand_mps2_; }

private:
  double max_acceleration_mps2_;
  double max_deceleration_mps2_;
  double max_jerk_mps3_;
  double demand_mps2_{};
};

struct ForceCommand {
  double traction_force_N{}; // >= 0 [N]
  double brake_force_N{};    // service brake, >= 0 [N]
};

// Converts an acceleration demand into traction or service brake force.
//
// Coast band: a required force within +-kCoastBand_mps2 delta M (driving.cpp) keeps the
// current traction or brake application while it has the same sign and coasts
// otherwise: the brake, which needs its idle time when applied from release, is
// re-applied only when the force falls below -band, not at every small sign change of
// the required force in cruise.
class ForceAllocator {
public:
  ForceAllocator(const config::VehicleParams &vehicle, double load_kg, const LineGeometry &geometry,
                 double gravity_mps2);

  // F = delta M a + M g S(centre) + F_rolling: the force at the wheel that gives
  // acceleration a on the line at the state's position [N].
  double required_force_N(double demand_mps2, const MeasuredState &state) const;
  // Forces for the demand, within the traction and service brake limits.
  ForceCommand allocate(double demand_mps2, const MeasuredState &state);
  // Holding brake at standstill: delta M hold_deceleration + |M g S| within the service
  // limit, applied at most at the rate of max_jerk_mps3 delta M from the last brake force.
  ForceCommand hold(const MeasuredState &state, double hold_deceleration_mps2, double max_jerk_mps3,
                    double dt_s);
  // Emergency braking: no traction, no service brake (the emergency brake is its own
  // channel); the next application starts from release.
  ForceCommand release();

  double mass_kg() const { return mass_kg_; }
  double service_brake_limit_N() const;            // delta M a_sb [N]
  double traction_limit_N(double speed_mps) const; // min(F_max, P_max / v) [N]

private:
  enum class Application { coast, traction, brake };

  double grade_force_N(const MeasuredState &state) const; // M g S at the centre [N]

  config::VehicleParams vehicle_;
  const LineGeometry &geometry_; // outlives the allocator
  double gravity_mps2_;
  double mass_kg_;
  Application application_{Application::coast};
  double last_brake_force_N_{};
};

struct DrivingTarget {
  double speed_mps{};                        // target speed now [m/s]
  double slope_mps2{};                       // its time derivative, the feed-forward [m/s^2]
  ControlSource source{ControlSource::none}; // speed_curve, ato or station_stop
};

class DrivingFunction {
public:
  DrivingFunction(const config::ControllerParams &controller, const config::VehicleParams &vehicle,
                  const LineGeometry &geometry, SpeedCurveProfile speed_curve);

  // Target speed for the front at state.position_m, time_since_departure_s after the
  // departure, with the stop at stopping_point_m. permitted_speed_mps: over the
  // vehicle's length (Protection).
  DrivingTarget target(config::DrivingProfile profile, const MeasuredState &state,
                       double time_since_departure_s, double stopping_point_m,
                       double permitted_speed_mps) const;

  // Feed-forward plus proportional speed error, through the DemandShaper [m/s^2].
  double demand(const DrivingTarget &target, double speed_mps, double dt_s);
  DemandShaper &shaper() { return shaper_; }
  bool has_speed_curve() const { return !speed_curve_.empty(); }

  // Service braking curve to a lower speed limit (max_deceleration_mps2).
  BrakingCurve limit_curve() const;
  // Station braking curve (stopping_deceleration_mps2).
  BrakingCurve stopping_curve() const;
  // Where the station braking curve ends: stop_hold_speed_mps x its lag beyond the
  // stopping point, so that it passes the hold speed at the stopping point [m].
  double stop_aim_m(double stopping_point_m) const;

private:
  BrakingCurve service_curve(double deceleration_mps2) const;

  config::ControllerParams controller_;
  config::VehicleParams vehicle_;
  const LineGeometry &geometry_; // outlives the driving function
  SpeedCurveProfile speed_curve_;
  DemandShaper shaper_;
};

} // namespace ifom::vobc
