#include "ifom/plant/sensors.hpp"

#include "ifom/common/seed_mix.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>

namespace ifom::plant {

namespace {

constexpr int kMantissaBits = 53;
constexpr int kDiscardedBits = 64 - kMantissaBits;

// Uniform in (0, 1]: the top 53 bits of a 64-bit draw, offset by one ulp so that the
// logarithm in Box-Muller stays finite.
double uniform_open_closed(std::mt19937_64 &engine) {
  const double scale = std::ldexp(1.0, -kMantissaBits);
  return (static_cast<double>(engine() >> kDiscardedBits) + 1.0) * scale;
}

} // namespace

std::vector<std::string> radar_targets(const config::Scenario &scenario,
                                       const std::string &vehicle_id) {
  // With parked vehicles the ATS may regroup during the run: the formations of the
  // scenario do not last, every vehicle reads every other one.
  const bool regrouping = std::any_of(scenario.vehicles.begin(), scenario.vehicles.end(),
                                      [](const config::ScenarioVehicle &v) { return v.parked; });
  const config::Formation *own = regrouping ? nullptr : scenario.formation_of(vehicle_id);
  if (own != nullptr && own->members.front() != vehicle_id) {
    const auto place = std::find(own->members.begin(), own->members.end(), vehicle_id);
    return {*std::prev(place)};
  }
  std::vector<std::string> ids;
  for (const auto &vehicle : scenario.vehicles) {
    if (vehicle.id != vehicle_id && (own == nullptr || scenario.formation_of(vehicle.id) != own)) {
      ids.push_back(vehicle.id);
    }
  }
  return ids;
}

std::uint64_t sensor_seed(std::uint32_t scenario_seed, std::uint32_t vehicle_index) {
  // splitmix64 of (seed, index) (ifom/common/seed_mix.hpp).
  const std::uint64_t z = (static_cast<std::uint64_t>(scenario_seed) << 32) | vehicle_index;
  return splitmix64_finalise(z + kGoldenGamma);
}

Sensors::Sensors(const config::VehicleParams &params, std::uint64_t seed,
                 double closing_speed_noise_mps)
    : radar_range_m_(params.radar_range_m), radar_noise_m_(params.radar_noise_m),
      closing_speed_noise_mps_(closing_speed_noise_mps),
      odometry_noise_mps_(params.odometry_noise_mps), engine_(seed) {}

double Sensors::standard_normal() {
  const double u1 = uniform_open_closed(engine_);
  const double u2 = uniform_open_closed(engine_);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

RadarMeasurement Sensors::radar(double own_front_m, double own_speed_mps,
                                const std::vector<OtherVehicle> &others) {
  const double gap_noise_m = radar_noise_m_ * standard_normal();
  const double speed_noise_mps = closing_speed_noise_mps_ * standard_normal();

  RadarMeasurement m;
  m.range_m = radar_range_m_;
  double nearest_gap_m = std::numeric_limits<double>::infinity();
  const OtherVehicle *nearest = nullptr;
  for (const OtherVehicle &other : others) {
    const double gap_m = other.front_position_m - other.length_m - own_front_m;
    if (other.front_position_m > own_front_m && gap_m <= radar_range_m_ && gap_m < nearest_gap_m) {
      nearest_gap_m = gap_m;
      nearest = &other;
    }
  }
  if (nearest != nullptr) {
    m.target = true;
    m.gap_m = nearest_gap_m + gap_noise_m;
    m.closing_speed_mps = own_speed_mps - nearest->speed_mps + speed_noise_mps;
  }
  return m;
}

OdometryMeasurement Sensors::odometry(double position_m, double speed_mps, double dt_s) {
  const double speed_noise_mps = odometry_noise_mps_ * standard_normal();
  OdometryMeasurement m;
  m.speed_mps = speed_mps > 0.0 ? std::max(speed_mps + speed_noise_mps, 0.0) : 0.0;
  odometry_error_m_ += (m.speed_mps - speed_mps) * dt_s;
  m.position_m = position_m + odometry_error_m_;
  return m;
}

} // namespace ifom::plant
