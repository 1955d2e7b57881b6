// A point-mass vehicle for the VOBC's closed-loop unit tests.
//
// delta M dv/dt = F_t - F_b - F_e - F_resistance, the running resistance of the shared
// vehicle model (Eq. 13-20, ifom/common/resistance.hpp) on the track under the vehicle
// (grade averaged over its length), the friction terms static at standstill, the service
// brake delayed by its idle time when applied from release, the emergency brake
// delta M a_e after t_free, forward running only. Explicit Euler at 1 ms substeps.
#pragma once

#include "ifom/common/resistance.hpp"
#include "ifom/vobc/vobc.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace ifom::vobc::test {

inline constexpr int kSubsteps = 10;         // 1 ms
inline constexpr double kJerkWindow_s = 0.1; // the report's moving average (tools/report)

class PointMassVehicle {
public:
  PointMassVehicle(const config::VehicleParams &vehicle, double load_kg,
                   const config::Environment &environment, const LineGeometry &geometry,
                   double position_m)
      : vehicle_(vehicle), environment_(environment), geometry_(geometry),
        mass_kg_(vehicle.empty_mass_kg + load_kg), position_m_(position_m) {}

  MeasuredState state() const { return {position_m_, speed_mps_, acceleration_mps2_}; }
  // Mean grade under the vehicle [-].
  double grade() const {
    return geometry_.conditions_under(position_m_ - vehicle_.length_m, position_m_).grade;
  }
  // Largest speed above the limit over the vehicle's length seen so far [m/s].
  double max_overspeed_mps() const { return max_overspeed_mps_; }

  void step(const VobcOutput &command, double dt_s) {
    const double h_s = dt_s / kSubsteps;
    const double effective_mass_kg = vehicle::effective_mass_kg(vehicle_, mass_kg_);
    for (int i = 0; i < kSubsteps; ++i) {
      brake_requested_s_ = command.brake_force_N > 0.0 ? brake_requested_s_ + h_s : 0.0;
      emergency_requested_s_ = command.emergency_brake ? emergency_requested_s_ + h_s : 0.0;
      double braking_N = 0.0;
      if (brake_requested_s_ > vehicle_.service_brake_idle_time_s) {
        braking_N += command.brake_force_N;
      }
      if (emergency_requested_s_ > vehicle_.emergency_brake_idle_time_s) {
        braking_N += effective_mass_kg * vehicle_.emergency_brake_deceleration_mps2;
      }
      const double traction_N = command.emergency_brake ? 0.0 : command.traction_force_N;
      const TrackConditions track =
          geometry_.conditions_under(position_m_ - vehicle_.length_m, position_m_);
      const vehicle::ResistanceBreakdown r =
          vehicle::running_resistance(vehicle_, mass_kg_, environment_, speed_mps_, track);
      double net_N = traction_N - braking_N - r.total_N;
      if (speed_mps_ <= 0.0 && net_N <= 0.0) {
        net_N = 0.0; // static: brakes and friction hold the vehicle, no roll-back
      }
      acceleration_mps2_ = net_N / effective_mass_kg;
      const double new_speed_mps = std::max(0.0, speed_mps_ + acceleration_mps2_ * h_s);
      acceleration_mps2_ = (new_speed_mps - speed_mps_) / h_s;
      position_m_ += 0.5 * (speed_mps_ + new_speed_mps) * h_s;
      speed_mps_ = new_speed_mps;
      const double limit_mps =
          geometry_.speed_limit_over(position_m_ - vehicle_.length_m, position_m_);
      max_overspeed_mps_ = std::max(max_overspeed_mps_, speed_mps_ - limit_mps);
    }
  }

private:
  config::VehicleParams vehicle_;
  config::Environment environment_;
  const LineGeometry &geometry_;
  double mass_kg_;
  double position_m_;
  double speed_mps_{};
  double acceleration_mps2_{};
  double brake_requested_s_{};
  double emergency_requested_s_{};
  double max_overspeed_mps_{-1e9};
};

// The report's jerk: centred moving average of width kJerkWindow_s (shrinking at the
// ends), then differences between samples [m/s^3].
struct Peak {
  double value{};
  std::size_t index{}; // of the interval's first sample
};
inline Peak max_filtered_jerk_mps3(const std::vector<double> &acceleration_mps2, double dt_s) {
  const auto n = static_cast<long>(acceleration_mps2.size());
  const auto half = static_cast<long>(std::lround(0.5 * kJerkWindow_s / dt_s));
  std::vector<double> smoothed(acceleration_mps2.size());
  for (long i = 0; i < n; ++i) {
    const long h = std::min({half, i, n - 1 - i});
    double sum = 0.0;
    for (long j = i - h; j <= i + h; ++j) {
      sum += acceleration_mps2[static_cast<std::size_t>(j)];
    }
    smoothed[static_cast<std::size_t>(i)] = sum / static_cast<double>(2 * h + 1);
  }
  Peak peak;
  for (std::size_t i = 1; i < smoothed.size(); ++i) {
    const double jerk_mps3 = std::abs(smoothed[i] - smoothed[i - 1]) / dt_s;
    if (jerk_mps3 > peak.value) {
      peak = {jerk_mps3, i - 1};
    }
  }
  return peak;
}

} // namespace ifom::vobc::test
