#include "ifom/vobc/driving.hpp"

#include "ifom/common/resistance.hpp"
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

// The demand's bounds lie this far inside the comfort limits (Eq. 26). The force is held
// over a control period while the running resistance changes with the speed and the
// position (at 22 m/s over a 3000 m vertical curve by about 7e-4 m/s^2 per 10 ms
// period; a tunnel entry steps by about 5e-4 m/s^2): the acceleration then stays within
// the limits at every instant, not only on average [m/s^2].
constexpr double kComfortMargin_mps2 = 0.005;

// The brake is kept ready this long, plus its idle time, before the station braking
// curve binds (at the current speed) [s].
constexpr double kBrakeReadyLead_s = 0.5;

// The brake kept ready holds this fraction of one jerk step of force: little enough
// that the vehicle hardly feels it while it is idle, or in a period where its onset is
// counted one period off [-].
constexpr double kBrakeReadyFraction = 0.1;

// Tolerance on the brake's idle time when counting periods [s].
constexpr double kTimeTolerance_s = 1e-9;

// Least deceleration the final stop asks for: the stop ends in finite time against an
// unmodelled forward force below this, and the acceleration step at standstill is at
// most this (about 0.09 m/s^3 after the report's 0.1 s filter) [m/s^2].
constexpr double kFinalStopMinDeceleration_mps2 = 0.01;

} // namespace

// ------------------------------------------------------------------ FinalStop

void FinalStop::begin(double speed_mps, double demand_mps2, double max_jerk_mps3) {
  const double deceleration_mps2 = std::max(-demand_mps2, 0.0);
  jerk_mps3_ = std::min(deceleration_mps2 * deceleration_mps2 / (2.0 * speed_mps), max_jerk_mps3);
}

double FinalStop::demand_mps2(double speed_mps) const {
  const double law_mps2 = std::sqrt(2.0 * jerk_mps3_.value() * std::max(speed_mps, 0.0));
  return -std::max(law_mps2, kFinalStopMinDeceleration_mps2);
}

double FinalStop::distance_m(double speed_mps, double deceleration_mps2) {
  return 2.0 * speed_mps * speed_mps / (3.0 * deceleration_mps2);
}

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
  if (curve_.time_s.empty() || time_s > curve_.time_s.back()) {
    return {};
  }
  const config::SpeedCurvePoint point = config::speed_curve_at(curve_, time_s);
  return {point.speed_mps, point.slope_mps2};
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

double DemandShaper::bound(double raw_mps2) {
  demand_mps2_ = std::clamp(raw_mps2, -max_deceleration_mps2_, max_acceleration_mps2_);
  return demand_mps2_;
}

// ------------------------------------------------------------------ ForceAllocator

ForceAllocator::ForceAllocator(const config::VehicleParams &vehicle, double load_kg,
                               const LineGeometry &geometry, const config::Environment &environment,
                               double max_jerk_mps3)
    : vehicle_(vehicle), geometry_(geometry), environment_(environment),
      mass_kg_(vehicle::loaded_mass_kg(vehicle, load_kg)),
      effective_mass_kg_(vehicle::effective_mass_kg(vehicle, mass_kg_)),
      max_jerk_mps3_(max_jerk_mps3) {}

void ForceAllocator::set_mass_kg(double mass_kg) {
  mass_kg_ = mass_kg;
  effective_mass_kg_ = vehicle::effective_mass_kg(vehicle_, mass_kg);
}

TrackConditions ForceAllocator::track_under(const MeasuredState &state) const {
  return geometry_.conditions_under(state.position_m - vehicle_.length_m, state.position_m);
}

double ForceAllocator::grade_force_N(const MeasuredState &state) const {
  return vehicle::grade_resistance_N(mass_kg_, environment_.gravity_mps2, track_under(state).grade);
}

double ForceAllocator::resistance_N(const MeasuredState &state) const {
  return vehicle::running_resistance(vehicle_, mass_kg_, environment_, state.speed_mps,
                                     track_under(state))
      .total_N;
}

double ForceAllocator::required_force_N(double demand_mps2, const MeasuredState &state) const {
  return effective_mass_kg_ * demand_mps2 + resistance_N(state);
}

double ForceAllocator::service_brake_limit_N() const {
  return effective_mass_kg_ * vehicle_.service_brake_deceleration_mps2;
}

double ForceAllocator::traction_limit_N(double speed_mps) const {
  if (speed_mps <= 0.0) {
    return vehicle_.max_traction_force_N;
  }
  return std::min(vehicle_.max_traction_force_N, vehicle_.max_traction_power_W / speed_mps);
}

void ForceAllocator::choose_application(double force_N, double band_N) {
  if (force_N > 0.0) {
    application_ = Application::traction;
  } else if (force_N <= -band_N || (application_ == Application::brake && force_N < 0.0)) {
    application_ = Application::brake;
  } else {
    application_ = Application::coast;
  }
}

double ForceAllocator::brake_time_if_requested_s(double dt_s) const {
  return last_brake_force_N_ > 0.0 ? brake_requested_s_ + dt_s : 0.0;
}

bool ForceAllocator::brake_acting(double brake_time_s) const {
  return brake_time_s >= vehicle_.service_brake_idle_time_s - kTimeTolerance_s;
}

void ForceAllocator::remember(const ForceCommand &command, double brake_time_s,
                              double resistance_N) {
  last_brake_force_N_ = command.brake_force_N;
  brake_requested_s_ = command.brake_force_N > 0.0 ? brake_time_s : 0.0;
  const bool acting = command.brake_force_N > 0.0 && brake_acting(brake_time_s);
  const double acting_brake_N = acting ? command.brake_force_N : 0.0;
  last_acceleration_mps2_ =
      (command.traction_force_N - acting_brake_N - resistance_N) / effective_mass_kg_;
}

ForceCommand ForceAllocator::allocate(double demand_mps2, const MeasuredState &state, double dt_s,
                                      bool keep_brake_ready) {
  const double resistance_N = this->resistance_N(state);
  const double force_N = effective_mass_kg_ * demand_mps2 + resistance_N;
  const double step_N = effective_mass_kg_ * max_jerk_mps3_ * dt_s;
  const double brake_time_s = brake_time_if_requested_s(dt_s);
  const bool acting = brake_acting(brake_time_s);
  choose_application(force_N, keep_brake_ready ? 0.0 : kCoastBand_mps2 * effective_mass_kg_);
  ForceCommand command;
  if (application_ == Application::brake) {
    // Idle: one jerk step, so that the brake starts from almost nothing when it acts.
    // Acting: the brake that lowers the acceleration by one jerk step from the last one.
    const double lowered_mps2 = last_acceleration_mps2_ - max_jerk_mps3_ * dt_s;
    const double build_up_N = acting ? -effective_mass_kg_ * lowered_mps2 - resistance_N : step_N;
    command.brake_force_N =
        std::min({-force_N, service_brake_limit_N(), std::max(build_up_N, step_N)});
  } else {
    // Kept ready: the traction makes up for the ready brake once it acts.
    const double ready_N = keep_brake_ready ? kBrakeReadyFraction * step_N : 0.0;
    command.brake_force_N = ready_N;
    if (application_ == Application::traction) {
      const double make_up_N = acting ? ready_N : 0.0;
      command.traction_force_N = std::min(force_N + make_up_N, traction_limit_N(state.speed_mps));
    }
  }
  remember(command, brake_time_s, resistance_N);
  return command;
}

ForceCommand ForceAllocator::intervene(double demand_mps2, const MeasuredState &state,
                                       double dt_s) {
  const double resistance_N = this->resistance_N(state);
  const double force_N = effective_mass_kg_ * demand_mps2 + resistance_N;
  const double brake_time_s = brake_time_if_requested_s(dt_s);
  choose_application(force_N, kCoastBand_mps2 * effective_mass_kg_);
  ForceCommand command;
  if (application_ == Application::traction) {
    command.traction_force_N = std::min(force_N, traction_limit_N(state.speed_mps));
  } else if (application_ == Application::brake) {
    command.brake_force_N = std::min(-force_N, service_brake_limit_N());
  }
  remember(command, brake_time_s, resistance_N);
  return command;
}

ForceCommand ForceAllocator::hold(const MeasuredState &state, double hold_deceleration_mps2,
                                  double dt_s) {
  const double hold_N =
      std::min(effective_mass_kg_ * hold_deceleration_mps2 + std::abs(grade_force_N(state)),
               service_brake_limit_N());
  const double max_increase_N = effective_mass_kg_ * max_jerk_mps3_ * dt_s;
  const double brake_time_s = brake_time_if_requested_s(dt_s);
  application_ = Application::brake;
  const ForceCommand command{0.0, std::min(hold_N, last_brake_force_N_ + max_increase_N)};
  remember(command, brake_time_s, 0.0); // at standstill: nothing accelerates
  return command;
}

ForceCommand ForceAllocator::release() {
  application_ = Application::coast;
  last_brake_force_N_ = 0.0;
  last_acceleration_mps2_ = 0.0;
  brake_requested_s_ = 0.0;
  return {};
}

// ------------------------------------------------------------------ DrivingFunction

DrivingFunction::DrivingFunction(const config::ControllerParams &controller,
                                 const config::VehicleParams &vehicle, const LineGeometry &geometry,
                                 SpeedCurveProfile speed_curve)
    : controller_(controller), vehicle_(vehicle), geometry_(geometry),
      speed_curve_(std::move(speed_curve)),
      shaper_(controller.max_acceleration_mps2 - kComfortMargin_mps2,
              controller.max_deceleration_mps2 - kComfortMargin_mps2, controller.max_jerk_mps3) {}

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

double DrivingFunction::final_stop_distance_m() const {
  // Tracking the curve at the hold speed v_h decelerates at v_h / D'(v_h).
  const BrakingCurve curve = stopping_curve();
  const double hold_mps = controller_.stop_hold_speed_mps;
  const double deceleration_mps2 = -curve.slope_mps2(hold_mps, hold_mps);
  return FinalStop::distance_m(hold_mps, deceleration_mps2);
}

bool DrivingFunction::keep_brake_ready(const MeasuredState &state, double stopping_point_m) const {
  const double to_aim_m = stop_aim_m(stopping_point_m) - state.position_m;
  const double lead_m = state.speed_mps * (vehicle_.service_brake_idle_time_s + kBrakeReadyLead_s);
  return to_aim_m <= stopping_curve().distance_m(state.speed_mps, 0.0) + lead_m;
}

double DrivingFunction::stop_aim_m(double stopping_point_m) const {
  // The curve runs D(v_h) from the hold speed to its end.
  const double hold_to_end_m = stopping_curve().distance_m(controller_.stop_hold_speed_mps, 0.0);
  return stopping_point_m - final_stop_distance_m() + hold_to_end_m;
}

DrivingTarget DrivingFunction::target(config::DrivingProfile profile, const MeasuredState &state,
                                      double time_since_departure_s, double stopping_point_m,
                                      double permitted_speed_mps,
                                      double stopping_point_speed_mps) const {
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
  const double closing_mps = std::max(0.0, state.speed_mps - stopping_point_speed_mps);
  lower_to(stop_mps, to_stop.slope_mps2(stop_mps, closing_mps), ControlSource::station_stop);
  return best;
}

double DrivingFunction::demand(const DrivingTarget &target, double speed_mps, double dt_s) {
  const double raw_mps2 =
      target.slope_mps2 + controller_.speed_gain_per_s * (target.speed_mps - speed_mps);
  return shaper_.shape(raw_mps2, dt_s);
}

} // namespace ifom::vobc
