#include "ifom/vobc/driving.hpp"

#include "ifom/vobc/protection.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <utility>

namespace ifom::vobc {

namespace {

// Profile floor after the speed curve's maximum while the stopping point is ahead: low
// enough that the station braking curve takes over within 2 m, high enough to reach the
// stopping point in reasonable time when the curve ends short of it [m/s].
constexpr double kCreepSpeed_mps = 1.0;

// Half width of the coast band, as an acceleration of the effective mass [m/s^2].
constexpr double kCoastBand_mps2 = 0.03;

} // namespace

// ------------------------------------------------------------------ SpeedCurveProfile

SpeedCurveProfile::SpeedCurveProfile(config::SpeedCurve curve) : curve_(std::move(curve)) {
  const auto &time_s = curve_.time_s;
  const auto &speed_mps = curve_.speed_mps;
  if (time_s.size() != speed_mps.size()) {
    throw std::invalid_argument("speed curve " + curve_.source_file +
                                ": time_s and speed_mps differ in length");
  }
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (speed_mps[i] < 0.0) {
      throw std::invalid_argument("speed curve " + curve_.source_file + ": negative speed");
    }
    if (i > 0 && !(time_s[i] > time_s[i - 1])) {
      throw std::invalid_argument("speed curve " + curve_.source_file +
                                  ": times must strictly increase");
    }
  }
  if (!speed_mps.empty()) {
    const auto peak = std::max_element(speed_mps.begin(), speed_mps.end());
    peak_time_s_ = time_s[static_cast<std::size_t>(std::distance(speed_mps.begin(), peak))];
  }
}

SpeedSample SpeedCurveProfile::at(double time_s) const {
  const auto &times = curve_.time_s;
  const auto &speeds = curve_.speed_mps;
  if (times.empty() || time_s > times.back()) {
    return {};
  }
  if (time_s <= times.front()) {
    return {speeds.front(), 0.0};
  }
  const auto upper = std::upper_bound(times.begin(), times.end(), time_s);
  const auto i = static_cast<std::size_t>(std::distance(times.begin(), upper)) - 1;
  if (i + 1 == times.size()) { // exactly at the last sample
    return {speeds.back(), 0.0};
  }
  const double slope_mps2 = (speeds[i + 1] - speeds[i]) / (times[i + 1] - times[i]);
  return {speeds[i] + slope_mps2 * (time_s - times[i]), slope_mps2};
}

// ------------------------------------------------------------------ DemandShaper

DemandShaper::DemandShaper(double max_acceleration_mps2, double max_deceleration_mps2,
                           double max_jerk_mps3)
    : max_acceleration_mps2_(max_acceleration_mps2), max_deceleration_mps2_(max_deceleration_mps2),
      max_jerk_mps3_(max_jerk_mps3) {}

double DemandShaper::shape(double raw_mps2, double dt_s) {
  const double bounded_mps2 = std::clamp(raw_mps2, -max_deceleration_mps2_, max_acceleration_mps2_);
  const double max_step_mps2 = max_jerk_mps3_ * dt_s;
  demand_mps2_ += std::clamp(bounded_mps2 - demand_mps2_, -max_step_mps2, max_step_mps2);
  return demand_mps2_;
}

// ------------------------------------------------------------------ ForceAllocator

ForceAllocator::ForceAllocator(const config::VehicleParams &vehicle, double load_kg,
                               const LineGeometry &geometry, double gravity_mps2)
    : vehicle_(vehicle), geometry_(geometry), gravity_mps2_(gravity_mps2),
      mass_kg_(vehicle.empty_mass_kg + load_kg) {}

double ForceAllocator::grade_force_N(const MeasuredState &state) const {
  const double centre_m = state.position_m - 0.5 * vehicle_.length_m;
  return mass_kg_ * gravity_mps2_ * geometry_.conditions_at(centre_m).grade;
}

double ForceAllocator::required_force_N(double demand_mps2, const MeasuredState &state) const {
  const double preload_N = vehicle_.guide_wheel_count * vehicle_.guide_wheel_preload_N +
                           vehicle_.stabilizing_wheel_count * vehicle_.stabilizing_wheel_preload_N;
  const double rolling_N = (mass_kg_ * gravity_mps2_ + preload_N) * vehicle_.rolling_coefficient;
  return vehicle_.rotating_mass_factor * mass_kg_ * demand_mps2 + grade_force_N(state) + rolling_N;
}

double ForceAllocator::service_brake_limit_N() const {
  return vehicle_.rotating_mass_factor * mass_kg_ * vehicle_.service_brake_deceleration_mps2;
}

double ForceAllocator::traction_limit_N(double speed_mps) const {
  if (speed_mps <= 0.0) {
    return vehicle_.max_traction_force_N;
  }
  return std::min(vehicle_.max_traction_force_N, vehicle_.max_traction_power_W / speed_mps);
}

ForceCommand ForceAllocator::allocate(double demand_mps2, const MeasuredState &state) {
  const double force_N = required_force_N(demand_mps2, state);
  const double band_N = kCoastBand_mps2 * vehicle_.rotating_mass_factor * mass_kg_;
  if (force_N >= band_N || (application_ == Application::traction && force_N > 0.0)) {
    application_ = Application::traction;
  } else if (force_N <= -band_N || (application_ == Application::brake && force_N < 0.0)) {
    application_ = Application::brake;
  } else {
    application_ = Application::coast;
  }
  ForceCommand command;
  if (application_ == Application::traction) {
    command.traction_force_N = std::min(force_N, traction_limit_N(state.speed_mps));
  } else if (application_ == Application::brake) {
    command.brake_force_N = std::min(-force_N, service_brake_limit_N());
  }
  last_brake_force_N_ = command.brake_force_N;
  return command;
}

ForceCommand ForceAllocator::hold(const MeasuredState &state, double hold_deceleration_mps2,
                                  double max_jerk_mps3, double dt_s) {
  const double effective_mass_kg = vehicle_.rotating_mass_factor * mass_kg_;
  const double hold_N =
      std::min(effective_mass_kg * hold_deceleration_mps2 + std::abs(grade_force_N(state)),
               service_brake_limit_N());
  const double max_increase_N = effective_mass_kg * max_jerk_mps3 * dt_s;
  application_ = Application::brake;
  last_brake_force_N_ = std::min(hold_N, last_brake_force_N_ + max_increase_N);
  return {0.0, last_brake_force_N_};
}

ForceCommand ForceAllocator::release() {
  application_ = Application::coast;
  last_brake_force_N_ = 0.0;
  return {};
}

// ------------------------------------------------------------------ DrivingFunction

DrivingFunction::DrivingFunction(const config::ControllerParams &controller,
                                 const config::VehicleParams &vehicle, const LineGeometry &geometry,
                                 SpeedCurveProfile speed_curve)
    : controller_(controller), vehicle_(vehicle), geometry_(geometry),
      speed_curve_(std::move(speed_curve)),
      shaper_(controller.max_acceleration_mps2, controller.max_deceleration_mps2,
              controller.max_jerk_mps3) {}

BrakingCurve DrivingFunction::service_curve(double deceleration_mps2) const {
  const double jerk_ramp_s = deceleration_mps2 / (2.0 * controller_.max_jerk_mps3);
  return BrakingCurve{deceleration_mps2, vehicle_.service_brake_idle_time_s + jerk_ramp_s,
                      jerk_ramp_s};
}

BrakingCurve DrivingFunction::limit_curve() const {
  return service_curve(controller_.max_deceleration_mps2);
}

BrakingCurve DrivingFunction::stopping_curve() const {
  return service_curve(controller_.stopping_deceleration_mps2);
}

double DrivingFunction::stop_aim_m(double stopping_point_m) const {
  // The curve's tail approaches zero exponentially (time constant lag_s): aimed this far
  // beyond the point, it passes stop_hold_speed_mps at the stopping point itself.
  return stopping_point_m + controller_.stop_hold_speed_mps * stopping_curve().lag_s;
}

DrivingTarget DrivingFunction::target(config::DrivingProfile profile, const MeasuredState &state,
                                      double time_since_departure_s, double stopping_point_m,
                                      double permitted_speed_mps) const {
  const double front_m = state.position_m;
  const double distance_to_stop_m = stopping_point_m - front_m;
  const double cruise_mps = std::max(0.0, permitted_speed_mps - controller_.limit_margin_mps);

  DrivingTarget best;
  if (profile == config::DrivingProfile::speed_curve) {
    SpeedSample sample = speed_curve_.at(time_since_departure_s);
    if (time_since_departure_s >= speed_curve_.peak_time_s() &&
        sample.speed_mps < kCreepSpeed_mps && distance_to_stop_m > 0.0) {
      sample = {kCreepSpeed_mps, 0.0};
    }
    best = {sample.speed_mps, sample.slope_mps2, ControlSource::speed_curve};
  } else {
    best = {cruise_mps, 0.0, ControlSource::ato};
  }
  const auto lower_to = [&best](double speed_mps, double slope_mps2, ControlSource source) {
    if (speed_mps < best.speed_mps) {
      best = {speed_mps, slope_mps2, source};
    }
  };
  lower_to(cruise_mps, 0.0, best.source);

  const BrakingCurve to_limit = limit_curve();
  for (const auto &limit :
       lower_limits_ahead(geometry_, front_m, stopping_point_m, vehicle_.max_speed_mps)) {
    // Aim at the limit minus the margin; once the curve reaches that speed, hold it.
    const double aim_mps = std::max(0.0, limit.limit_mps - controller_.limit_margin_mps);
    const double curve_mps = to_limit.speed_mps(limit.start_m - front_m, aim_mps);
    if (curve_mps > aim_mps) {
      lower_to(curve_mps, to_limit.slope_mps2(curve_mps, state.speed_mps), best.source);
    } else {
      lower_to(aim_mps, 0.0, best.source);
    }
  }

  const BrakingCurve to_stop = stopping_curve();
  const double stop_mps = to_stop.speed_mps(stop_aim_m(stopping_point_m) - front_m, 0.0);
  lower_to(stop_mps, to_stop.slope_mps2(stop_mps, state.speed_mps), ControlSource::station_stop);
  return best;
}

double DrivingFunction::demand(const DrivingTarget &target, double speed_mps, double dt_s) {
  const double raw_mps2 =
      target.slope_mps2 + controller_.speed_gain_per_s * (target.speed_mps - speed_mps);
  return shaper_.shape(raw_mps2, dt_s);
}

} // namespace ifom::vobc
