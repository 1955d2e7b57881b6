// On-board sensors of one vehicle: radar to the vehicle ahead and odometry, with
// Gaussian noise from a per-vehicle pseudo-random stream.
//
// Determinism: the stream is std::mt19937_64 (fully specified by the standard) and
// normal samples come from its raw 64-bit outputs by the Box-Muller transform written
// here, not from std::normal_distribution (whose algorithm is implementation-defined),
// so a seed gives the same measurements with any standard library. Each call draws a
// fixed number of samples whether or not a target is present, so the noise of one
// step never depends on the traffic of another.
#pragma once

#include "ifom/common/config.hpp"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace ifom::plant {

// Default 1-sigma noise of the radar's closing speed (Doppler range rate).
// VehicleParams has no field for it yet; 0.05 m/s is the order of the range-rate
// accuracy of 77 GHz automotive radars (about 0.1-0.2 km/h) [m/s].
inline constexpr double kRadarClosingSpeedNoise_mps = 0.05;

// Another vehicle on the same track, as the radar sees it.
struct OtherVehicle {
  double front_position_m{}; // front chainage [m]
  double speed_mps{};        // [m/s]
  double length_m{};         // [m]
};

struct RadarMeasurement {
  bool target{false};         // a vehicle ahead within range; otherwise gap and speed are 0
  double gap_m{};             // rear of the vehicle ahead - own front, noisy [m]
  double closing_speed_mps{}; // own speed - speed ahead, > 0 closing, noisy [m/s]
  double range_m{};           // radar range [m]
};

struct OdometryMeasurement {
  double position_m{}; // front chainage, true position + integrated speed error [m]
  double speed_mps{};  // true speed + noise, >= 0, exactly 0 at standstill [m/s]
};

// The vehicles whose states the radar of vehicle_id reads: a formation follower only
// the member ahead of it; any other vehicle every vehicle outside its own formation
// (its followers are behind it); in a scenario with parked vehicles (the ATS regroups
// during the run) every other vehicle. Empty: no radar input (a lone vehicle, a
// formation alone on the line).
std::vector<std::string> radar_targets(const config::Scenario &scenario,
                                       const std::string &vehicle_id);

// Stream seed of one vehicle from the scenario seed and the vehicle's index
// (splitmix64 finaliser, so neighbouring indices give unrelated streams).
std::uint64_t sensor_seed(std::uint32_t scenario_seed, std::uint32_t vehicle_index);

class Sensors {
public:
  Sensors(const config::VehicleParams &params, std::uint64_t seed,
          double closing_speed_noise_mps = kRadarClosingSpeedNoise_mps);

  // The nearest vehicle whose front is ahead of own front and whose rear is at most
  // radar_range_m ahead of it. An overlapping vehicle (rear behind own front) gives a
  // negative gap: a collision. `others` must hold only vehicles on the same track,
  // not this one. Draws two normal samples.
  RadarMeasurement radar(double own_front_m, double own_speed_mps,
                         const std::vector<OtherVehicle> &others);

  // Odometry for a period of dt_s: the speed error is white; the position is the
  // integral of the measured speed, so its error is a random walk (no balise
  // re-location is modelled). Draws one normal sample.
  OdometryMeasurement odometry(double position_m, double speed_mps, double dt_s);

private:
  double standard_normal();

  double radar_range_m_;
  double radar_noise_m_;
  double closing_speed_noise_mps_;
  double odometry_noise_mps_;
  std::mt19937_64 engine_;
  double odometry_error_m_{0.0};
};

} // namespace ifom::plant
