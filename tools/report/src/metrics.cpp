#include "ifom/report/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ifom::report {

namespace {

// A flag column holds 0 or 1; anything above this counts as on [-].
constexpr double kFlagOnThreshold = 0.5;
// Slack on the window's half-width so that rows exactly h_i away are included
// despite rounding of the recorded times [s].
constexpr double kWindowSlack_s = 1e-9;

void require_non_empty(const std::vector<double> &values) {
  if (values.empty()) {
    throw std::invalid_argument("empty series");
  }
}

} // namespace

Extreme max_of(const std::vector<double> &values) {
  require_non_empty(values);
  const auto it = std::max_element(values.begin(), values.end());
  return {*it, static_cast<std::size_t>(it - values.begin())};
}

Extreme min_of(const std::vector<double> &values) {
  require_non_empty(values);
  const auto it = std::min_element(values.begin(), values.end());
  return {*it, static_cast<std::size_t>(it - values.begin())};
}

Travel find_travel(const std::vector<double> &speed_mps, double threshold_mps) {
  Travel out;
  const auto moving = [threshold_mps](double v) { return v > threshold_mps; };
  const auto first_moving = std::find_if(speed_mps.begin(), speed_mps.end(), moving);
  if (first_moving == speed_mps.end()) {
    return out;
  }
  out.departure_index = static_cast<std::size_t>(first_moving - speed_mps.begin());
  // The last row at or above the threshold; the stop for good begins just after it.
  const auto last_not_stopped =
      std::find_if(speed_mps.rbegin(), speed_mps.rend(),
                   [threshold_mps](double v) { return v >= threshold_mps; });
  const auto arrival = static_cast<std::size_t>(speed_mps.rend() - last_not_stopped);
  if (arrival < speed_mps.size()) {
    out.arrival_index = arrival;
  }
  return out;
}

double stopping_error_m(double front_position_m, double stopping_point_m) {
  return front_position_m - stopping_point_m;
}

std::vector<double> permitted_speed_mps(const std::vector<double> &front_position_m,
                                        double vehicle_length_m, const LineGeometry &line) {
  std::vector<double> out;
  out.reserve(front_position_m.size());
  for (const double front_m : front_position_m) {
    out.push_back(line.speed_limit_over(front_m - vehicle_length_m, front_m));
  }
  return out;
}

SpeedMargin smallest_speed_margin(const std::vector<double> &speed_mps,
                                  const std::vector<double> &permitted_mps) {
  require_non_empty(speed_mps);
  if (speed_mps.size() != permitted_mps.size()) {
    throw std::invalid_argument("speed and permitted speed differ in length");
  }
  SpeedMargin out{permitted_mps[0] - speed_mps[0], 0};
  for (std::size_t i = 1; i < speed_mps.size(); ++i) {
    const double margin_mps = permitted_mps[i] - speed_mps[i];
    if (margin_mps < out.margin_mps) {
      out = {margin_mps, i};
    }
  }
  return out;
}

std::vector<double> centred_moving_average(const std::vector<double> &time_s,
                                           const std::vector<double> &values, double window_s) {
  if (time_s.size() != values.size()) {
    throw std::invalid_argument("time and values differ in length");
  }
  std::vector<double> out(values.size());
  const std::size_t n = values.size();
  std::size_t lo = 0; // first row inside the window of row i
  for (std::size_t i = 0; i < n; ++i) {
    const double half_s =
        std::min({window_s / 2.0, time_s[i] - time_s.front(), time_s.back() - time_s[i]}) +
        kWindowSlack_s;
    while (time_s[i] - time_s[lo] > half_s) {
      ++lo;
    }
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t j = lo; j < n && time_s[j] - time_s[i] <= half_s; ++j) {
      sum += values[j];
      ++count;
    }
    out[i] = sum / static_cast<double>(count);
  }
  return out;
}

JerkSeries jerk_series(const std::vector<double> &time_s,
                       const std::vector<double> &acceleration_mps2, double window_s) {
  const auto smoothed_mps2 = centred_moving_average(time_s, acceleration_mps2, window_s);
  JerkSeries out;
  for (std::size_t i = 0; i + 1 < time_s.size(); ++i) {
    const double dt_s = time_s[i + 1] - time_s[i];
    out.time_s.push_back(0.5 * (time_s[i] + time_s[i + 1]));
    out.interval_s.push_back(dt_s);
    out.jerk_mps3.push_back((smoothed_mps2[i + 1] - smoothed_mps2[i]) / dt_s);
  }
  return out;
}

JerkSummary summarize_jerk(const JerkSeries &jerk) {
  JerkSummary out;
  if (!jerk.time_s.empty()) {
    out.time_of_max_s = jerk.time_s.front();
  }
  for (std::size_t i = 0; i < jerk.jerk_mps3.size(); ++i) {
    const double abs_mps3 = std::abs(jerk.jerk_mps3[i]);
    if (abs_mps3 > out.max_abs_mps3) {
      out.max_abs_mps3 = abs_mps3;
      out.time_of_max_s = jerk.time_s[i];
    }
    out.integral_abs_mps2 += abs_mps3 * jerk.interval_s[i];
  }
  return out;
}

EmergencyBrakes count_emergency_brakes(const std::vector<double> &time_s,
                                       const std::vector<double> &flag) {
  if (time_s.size() != flag.size()) {
    throw std::invalid_argument("time and flag differ in length");
  }
  EmergencyBrakes out;
  bool was_on = false;
  for (std::size_t i = 0; i < flag.size(); ++i) {
    const bool on = flag[i] > kFlagOnThreshold;
    if (on && !was_on) {
      ++out.count;
      if (!out.first_time_s) {
        out.first_time_s = time_s[i];
      }
    }
    was_on = on;
  }
  return out;
}

EnergySummary summarize_energy(const TimeSeries &series) {
  const auto &position_m = series.finite_column(column::position);
  const auto &soc = series.finite_column(column::battery_soc);
  if (series.rows() == 0) {
    throw InputError(series.source(), "no data rows");
  }
  EnergySummary out;
  out.battery_drawn_J = series.finite_column(column::battery_energy).back();
  out.regenerated_J = series.finite_column(column::regenerated_energy).back();
  out.traction_J = series.finite_column(column::traction_energy).back();
  out.soc_start = soc.front();
  out.soc_end = soc.back();
  out.distance_m = position_m.back() - position_m.front();
  if (out.distance_m > 0.0) {
    out.battery_drawn_J_per_m = out.battery_drawn_J / out.distance_m;
  }
  return out;
}

VehicleMetrics compute_vehicle_metrics(const TimeSeries &series,
                                       const config::ScenarioVehicle &vehicle,
                                       const config::ControllerParams &controller,
                                       const LineGeometry &line, double jerk_window_s,
                                       double stop_offset_m) {
  const auto &time_s = series.finite_column(column::time);
  const auto &position_m = series.finite_column(column::position);
  const auto &speed_mps = series.finite_column(column::speed);
  const auto &acceleration_mps2 = series.finite_column(column::acceleration);
  const auto &emergency = series.finite_column(column::emergency_brake);
  if (series.rows() < 2) {
    throw InputError(series.source(),
                     "fewer than two data rows (" + std::to_string(series.rows()) + ")");
  }
  for (std::size_t i = 1; i < time_s.size(); ++i) {
    if (!(time_s[i] > time_s[i - 1])) {
      throw InputError(series.source(), "column '" + std::string(column::time) +
                                            "' does not increase at data row " +
                                            std::to_string(i + 1));
    }
  }
  // A vehicle parked at the start has no destination of its own: the ATS gives it one
  // during the run (ats/README.md, Regrouping); its stopping error is not judged.
  const config::Station *destination = line.station(vehicle.destination_station);
  if (destination == nullptr && !vehicle.parked) {
    throw InputError(line.line().source_file, "vehicle " + vehicle.id + ": destination station '" +
                                                  vehicle.destination_station +
                                                  "' is not on the line");
  }

  VehicleMetrics m;
  m.vehicle_id = vehicle.id;
  m.rows = series.rows();
  m.duration_s = time_s.back() - time_s.front();

  const Travel travel = find_travel(speed_mps);
  if (travel.departure_index) {
    m.departure_time_s = time_s[*travel.departure_index];
  }
  if (travel.arrival_index) {
    m.arrival_time_s = time_s[*travel.arrival_index];
    m.travel_time_s = *m.arrival_time_s - *m.departure_time_s;
  }
  m.final_position_m = position_m.back();
  m.parked_at_start = vehicle.parked;
  m.stop_offset_m = stop_offset_m;
  if (destination != nullptr) {
    m.destination_station = destination->id;
    m.stopping_point_m = destination->stopping_point_m - stop_offset_m;
  }
  if (m.arrival_time_s && destination != nullptr) {
    m.stopping_error_m = stopping_error_m(
        m.final_position_m,
        running_chainage_near_m(line.line(), m.final_position_m, m.stopping_point_m));
  }

  const Extreme fastest = max_of(speed_mps);
  m.max_speed_mps = fastest.value;
  m.max_speed_time_s = time_s[fastest.index];
  m.max_speed_position_m = position_m[fastest.index];
  m.design_speed_mps = vehicle.params.max_speed_mps;

  m.permitted_mps = permitted_speed_mps(position_m, vehicle.params.length_m, line);
  const SpeedMargin margin = smallest_speed_margin(speed_mps, m.permitted_mps);
  m.min_speed_margin_mps = margin.margin_mps;
  m.min_margin_time_s = time_s[margin.index];
  m.min_margin_position_m = position_m[margin.index];
  m.min_margin_speed_mps = speed_mps[margin.index];
  m.min_margin_permitted_mps = m.permitted_mps[margin.index];

  const Extreme accelerating = max_of(acceleration_mps2);
  const Extreme braking = min_of(acceleration_mps2);
  m.max_acceleration_mps2 = accelerating.value;
  m.max_acceleration_time_s = time_s[accelerating.index];
  m.max_deceleration_mps2 = -braking.value;
  m.max_deceleration_time_s = time_s[braking.index];
  m.comfort_acceleration_mps2 = controller.max_acceleration_mps2;
  m.comfort_deceleration_mps2 = controller.max_deceleration_mps2;

  m.jerk_window_s = jerk_window_s;
  m.jerk_curve = jerk_series(time_s, acceleration_mps2, jerk_window_s);
  m.jerk = summarize_jerk(m.jerk_curve);
  m.emergency = count_emergency_brakes(time_s, emergency);
  m.energy = summarize_energy(series);
  if (series.has_column(column::overturning)) {
    m.overturning =
        summarize_overturning(time_s, position_m, series.finite_column(column::overturning));
    m.ride = ride_comfort(time_s, acceleration_mps2,
                          series.finite_column(column::body_lateral_acceleration),
                          series.finite_column(column::body_vertical_acceleration));
  }
  return m;
}

} // namespace ifom::report
