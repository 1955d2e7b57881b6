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
//   station braking curve, finished by FinalStop.
// - creep: after the speed curve's maximum, while the stopping point is ahead, the
//   profile speed does not fall below kCreepSpeed_mps (driving.cpp), so a speed curve
//   that ends short of the stopping point still hands over to the station braking curve.
//
// Control law: a_dem = feed-forward (the target's time derivative) + speed_gain_per_s
// (v_target - v), clamped to [-max_deceleration_mps2, max_acceleration_mps2] (Eq. 26)
// less kComfortMargin_mps2 (driving.cpp, the change of the resistance within a period),
// then rate limited to max_jerk_mps3 (Eq. 12). Forces: F = delta M a_dem + the running
// resistance estimate (Eq. 13-20, the shared vehicle model of ifom/common/resistance.hpp
// with the vehicle's nominal parameters); traction = F clamped to min(F_max, P_max / v),
// service brake = -F clamped to delta M a_sb, with a coast band, the brake built up at
// the jerk limit and kept ready near a station stop (ForceAllocator).
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/vobc/braking_curve.hpp"
#include "ifom/vobc/types.hpp"

#include <optional>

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
  // Clamps raw_mps2 to the comfort limits only (no rate limit): the new demand [m/s^2].
  double bound(double raw_mps2);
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

// The end of a station stop. Tracking the station braking curve, the deceleration falls
// with the speed (a v / (v + a lag), braking_curve.hpp) and the curve's tail never
// reaches zero speed. At the hold speed near the stopping point the stop is finished
// with a constant jerk that brings the deceleration and the speed to zero together:
// from speed v0 and demand a0 < 0, J = a0^2 / (2 v0) and a = -sqrt(2 J v), which stops
// in 2 v0 / |a0| over distance_m(v0, |a0|) = 2 v0^2 / (3 |a0|), with no acceleration
// step at standstill. J is capped at the jerk limit; the deceleration asked never falls
// below kFinalStopMinDeceleration_mps2 (driving.cpp), so the stop ends in finite time
// against a small force the on-board resistance estimate misses, at the price of an
// acceleration step of that size at standstill.
class FinalStop {
public:
  // Starts the final stop at speed_mps > 0 with the current demand demand_mps2.
  void begin(double speed_mps, double demand_mps2, double max_jerk_mps3);
  void end() { jerk_mps3_.reset(); }
  bool active() const { return jerk_mps3_.has_value(); }
  // -max(sqrt(2 J v), minimum deceleration) [m/s^2]; requires active().
  double demand_mps2(double speed_mps) const;
  // Distance of the constant-jerk stop from speed_mps at deceleration_mps2 > 0 [m].
  static double distance_m(double speed_mps, double deceleration_mps2);

private:
  std::optional<double> jerk_mps3_; // J [m/s^3]
};

// Converts an acceleration demand into traction or service brake force.
//
// Coast band: a positive required force is traction (traction acts at once, and the
// force is continuous through zero). A negative one keeps an applied brake, but a brake
// released is re-applied only when the force falls below -kCoastBand_mps2 delta M
// (driving.cpp): the brake, which needs its idle time when applied from release, is not
// applied at every small sign change of the required force in cruise; in between the
// vehicle coasts.
//
// Brake build-up: applied from release, the service brake acts only after its idle time
// (the plant applies whatever is demanded at that instant), while the vehicle coasts.
// The allocator asks for one jerk step of force (max_jerk_mps3 delta M dt) while the
// brake is idle; once it acts, the brake lowers the estimated acceleration,
// (traction - acting brake - resistance) / (delta M), by at most max_jerk_mps3 per
// second from its last value until it meets the demand, so the deceleration builds up
// from the coasting value at the jerk limit instead of stepping to the demand. Releases
// are immediate.
//
// Brake kept ready (allocate's keep_brake_ready, the last phase of a station stop): the
// brake stays applied at a tenth of that step of force even in traction (traction is
// raised by as much once the brake acts) or coasting, so that its idle time has passed
// when the stop needs it, and a negative force is braked at once (no coast band).
//
// The resistance estimate is the plant's own model with the same nominal parameters, so
// in this simulation it is exact; a real VOBC's estimate differs (mass, rolling and air
// coefficients, wind) and the speed loop of the driving function takes up the error.
class ForceAllocator {
public:
  ForceAllocator(const config::VehicleParams &vehicle, double load_kg, const LineGeometry &geometry,
                 const config::Environment &environment, double max_jerk_mps3);

  // F = delta M a + running resistance (Eq. 13-20) at the state's speed on the track
  // under the vehicle (LineGeometry::conditions_under): the force at the wheel that
  // gives acceleration a [N].
  double required_force_N(double demand_mps2, const MeasuredState &state) const;
  // The running resistance estimate alone [N].
  double resistance_N(const MeasuredState &state) const;
  // Forces for the demand over the next dt_s, within the traction and service brake
  // limits, the brake built up at the jerk limit (and kept ready if asked).
  ForceCommand allocate(double demand_mps2, const MeasuredState &state, double dt_s,
                        bool keep_brake_ready = false);
  // Service brake intervention (protection): the force for the demand at once, no
  // build-up limit.
  ForceCommand intervene(double demand_mps2, const MeasuredState &state, double dt_s);
  // Holding brake at standstill: delta M hold_deceleration + |M g S| within the service
  // limit, applied at most at the rate of max_jerk_mps3 delta M from the last brake force.
  ForceCommand hold(const MeasuredState &state, double hold_deceleration_mps2, double dt_s);
  // Emergency braking: no traction, no service brake (the emergency brake is its own
  // channel); the next application starts from release.
  ForceCommand release();

  double mass_kg() const { return mass_kg_; }
  // A new mass (passengers boarded or alighted): the effective mass and the resistance
  // estimate from the next allocation on [kg].
  void set_mass_kg(double mass_kg);
  double service_brake_limit_N() const;            // delta M a_sb [N]
  double traction_limit_N(double speed_mps) const; // min(F_max, P_max / v) [N]

private:
  enum class Application { coast, traction, brake };

  // Chooses the application for the required force (coast band of half width band_N).
  void choose_application(double force_N, double band_N);
  // How long the brake will have been requested during the next period if it is
  // requested in it [s].
  double brake_time_if_requested_s(double dt_s) const;
  // Whether a brake requested for brake_time_s has passed its idle time.
  bool brake_acting(double brake_time_s) const;
  // Keeps the command, the brake time and the acceleration the command gives with the
  // resistance estimate.
  void remember(const ForceCommand &command, double brake_time_s, double resistance_N);
  TrackConditions track_under(const MeasuredState &state) const;
  double grade_force_N(const MeasuredState &state) const; // M g S, mean over the body [N]

  config::VehicleParams vehicle_;
  const LineGeometry &geometry_; // outlives the allocator
  config::Environment environment_;
  double mass_kg_;
  double effective_mass_kg_;
  double max_jerk_mps3_;
  Application application_{Application::coast};
  double last_brake_force_N_{};     // of the last command [N]
  double last_acceleration_mps2_{}; // estimated, of the last command [m/s^2]
  double brake_requested_s_{};      // in the last command, since applied from release [s]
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
  // vehicle's length (Protection). stopping_point_speed_mps: how fast the stopping point
  // moves away (behind a vehicle ahead; 0 for a fixed point): the station curve's
  // feed-forward counts only the speed at which the vehicle closes in on it.
  DrivingTarget target(config::DrivingProfile profile, const MeasuredState &state,
                       double time_since_departure_s, double stopping_point_m,
                       double permitted_speed_mps, double stopping_point_speed_mps = 0.0) const;

  // Feed-forward plus proportional speed error, through the DemandShaper [m/s^2].
  double demand(const DrivingTarget &target, double speed_mps, double dt_s);
  DemandShaper &shaper() { return shaper_; }
  bool has_speed_curve() const { return !speed_curve_.empty(); }

  // Service braking curve to a lower speed limit (max_deceleration_mps2).
  BrakingCurve limit_curve() const;
  // Station braking curve (stopping_deceleration_mps2).
  BrakingCurve stopping_curve() const;
  // Where the station braking curve ends: placed so that the curve passes the hold
  // speed FinalStop::distance_m before the stopping point, at the deceleration the
  // tracked curve has there; the final stop then ends at the point [m].
  double stop_aim_m(double stopping_point_m) const;
  // Distance of the final stop from the hold speed on the station braking curve [m].
  double final_stop_distance_m() const;
  // Whether the brake should be kept ready (ForceAllocator): from kBrakeReadyLead_s
  // (driving.cpp) plus the service brake idle time before the station braking curve to
  // stopping_point_m binds at the state's speed, on to the stop.
  bool keep_brake_ready(const MeasuredState &state, double stopping_point_m) const;

private:
  BrakingCurve service_curve(double deceleration_mps2) const;

  config::ControllerParams controller_;
  config::VehicleParams vehicle_;
  const LineGeometry &geometry_; // outlives the driving function
  SpeedCurveProfile speed_curve_;
  DemandShaper shaper_;
};

} // namespace ifom::vobc
