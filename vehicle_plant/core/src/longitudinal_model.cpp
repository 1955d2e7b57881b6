#include "ifom/plant/longitudinal_model.hpp"

#include "ifom/plant/brake.hpp"
#include "ifom/plant/traction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ifom::plant {

namespace {

// Breakpoints in the centre's chainage (see next_track_breakpoint_m).
std::vector<double> track_breakpoints_m(const LineGeometry &geometry, double length_m) {
  const config::Line &line = geometry.line();
  const double half_length_m = 0.5 * length_m;
  std::vector<double> points;
  for (const auto &curve : geometry.vertical_curves()) {
    for (const double end_m : {curve.start_m, curve.end_m}) {
      points.push_back(end_m - half_length_m); // the front there
      points.push_back(end_m + half_length_m); // the rear there
    }
  }
  for (const auto &tunnel : line.tunnels) {
    points.push_back(tunnel.start_m);
    points.push_back(tunnel.end_m);
  }
  for (const auto &curve : line.curves) {
    points.push_back(curve.start_m);
    points.push_back(curve.start_m + curve.transition_m);
    points.push_back(curve.end_m - curve.transition_m);
    points.push_back(curve.end_m);
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

} // namespace

LongitudinalModel::LongitudinalModel(const config::VehicleParams &params, double mass_kg,
                                     const config::Line &line, const config::Environment &env)
    : params_(params), mass_kg_(mass_kg),
      effective_mass_kg_(vehicle::effective_mass_kg(params, mass_kg)), env_(env), geometry_(line),
      breakpoints_m_(track_breakpoints_m(geometry_, params.length_m)) {}

ModelOutputs LongitudinalModel::evaluate_moving(const StateVector &y, const ModelInputs &inputs,
                                                const TrackConditions &track) const {
  const double v = y[kSpeed];
  ModelOutputs out;
  out.traction_N = applied_traction_force_N(params_, inputs.traction_demand_N, v);
  const BrakeSplit service = blend_service_brake(params_, inputs.service_brake_N, v);
  out.electric_brake_N = service.electric_N;
  out.friction_brake_N = service.friction_N + inputs.emergency_brake_N;
  out.resistance = vehicle::running_resistance(params_, mass_kg_, env_, v, track);
  out.acceleration_mps2 =
      (out.traction_N - out.electric_brake_N - out.friction_brake_N - out.resistance.total_N) /
      effective_mass_kg_;
  out.power = power_flows(params_, out.traction_N, out.electric_brake_N, v);
  return out;
}

void LongitudinalModel::set_mass_kg(double mass_kg) {
  mass_kg_ = mass_kg;
  effective_mass_kg_ = vehicle::effective_mass_kg(params_, mass_kg);
}

ModelOutputs LongitudinalModel::evaluate(const StateVector &y, const ModelInputs &inputs,
                                         const TrackConditions &track, MotionMode mode) const {
  if (mode == MotionMode::moving) {
    return evaluate_moving(y, inputs, track);
  }
  StateVector at_rest = y;
  at_rest[kSpeed] = 0.0;
  ModelOutputs out = evaluate_moving(at_rest, inputs, track);
  out.acceleration_mps2 = 0.0;
  vehicle::ResistanceBreakdown &r = out.resistance;
  r.rolling_N = 0.0;
  r.curve_running_N = 0.0;
  r.curve_horizontal_N = 0.0;
  r.tunnel_N = 0.0;
  r.total_N = r.air_N + r.grade_N;
  return out;
}

StateVector LongitudinalModel::derivative(const StateVector &y, const ModelInputs &inputs,
                                          const TrackConditions &track, MotionMode mode) const {
  const ModelOutputs out = evaluate(y, inputs, track, mode);
  const double v = mode == MotionMode::moving ? y[kSpeed] : 0.0;
  StateVector dy{};
  dy[kPosition] = v;
  dy[kSpeed] = out.acceleration_mps2;
  dy[kTractionEnergy] = out.power.traction_mechanical_W;
  dy[kBatteryEnergy] = out.power.battery_W;
  dy[kRegeneratedEnergy] = out.power.regenerated_W;
  dy[kFrictionBrakeEnergy] = out.friction_brake_N * v;
  return dy;
}

MotionMode LongitudinalModel::motion_mode(const StateVector &y, const ModelInputs &inputs) const {
  if (y[kSpeed] > 0.0) {
    return MotionMode::moving;
  }
  StateVector at_rest = y;
  at_rest[kSpeed] = 0.0;
  const ModelOutputs breakaway = evaluate_moving(at_rest, inputs, track_under_vehicle(y));
  return breakaway.acceleration_mps2 > 0.0 ? MotionMode::moving : MotionMode::standstill;
}

TrackConditions LongitudinalModel::track_under_vehicle(const StateVector &y) const {
  return geometry_.conditions_under(y[kPosition] - params_.length_m, y[kPosition]);
}

double LongitudinalModel::next_track_breakpoint_m(double centre_m) const {
  if (!is_circuit(geometry_.line())) {
    const auto next = std::upper_bound(breakpoints_m_.begin(), breakpoints_m_.end(), centre_m);
    return next == breakpoints_m_.end() ? std::numeric_limits<double>::infinity() : *next;
  }
  // On a circuit the breakpoints repeat every lap of the running chainage.
  const double length_m = geometry_.line().length_m;
  const double lap_start_m = length_m * std::floor(centre_m / length_m);
  const auto next =
      std::upper_bound(breakpoints_m_.begin(), breakpoints_m_.end(), centre_m - lap_start_m);
  if (next != breakpoints_m_.end()) {
    return *next + lap_start_m;
  }
  return breakpoints_m_.empty() ? std::numeric_limits<double>::infinity()
                                : breakpoints_m_.front() + lap_start_m + length_m;
}

} // namespace ifom::plant
