#include "ifom/common/radar_neighbours.hpp"

#include "ifom/common/line_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ifom {
namespace {

// Rounding allowance on the chainage comparisons [m].
constexpr double kSlack_m = 1.0;

bool meet(const std::vector<std::string> &a, const std::vector<std::string> &b) {
  return std::any_of(a.begin(), a.end(), [&](const std::string &t) {
    return std::find(b.begin(), b.end(), t) != b.end();
  });
}

} // namespace

double max_acceleration_mps2(const config::VehicleParams &params, const config::Line &line,
                             const config::Environment &environment) {
  double steepest = 0.0; // rise/run, either sign: a two-track line runs its grades both ways
  for (const auto &gradient : line.gradients) {
    steepest = std::max(steepest, std::abs(gradient.slope));
  }
  const double tail_wind_N = 0.5 * environment.air_density_kgpm3 * params.drag_coefficient *
                             params.frontal_area_m2 * environment.wind_speed_mps *
                             environment.wind_speed_mps;
  return (params.max_traction_force_N + tail_wind_N) / params.empty_mass_kg +
         environment.gravity_mps2 * steepest;
}

std::vector<std::string> reachable_tracks(const config::Line &line, const std::string &track_id,
                                          double front_m, double distance_m) {
  std::vector<std::string> tracks{track_id};
  bool grew = true;
  while (grew) {
    grew = false;
    for (const auto &route : line.routes) {
      if (route.leave_m > front_m && route.leave_m <= front_m + distance_m &&
          std::find(tracks.begin(), tracks.end(), route.from_track) != tracks.end() &&
          std::find(tracks.begin(), tracks.end(), route.to_track) == tracks.end()) {
        tracks.push_back(route.to_track);
        grew = true;
      }
    }
  }
  return tracks;
}

RadarNeighbours::RadarNeighbours(const config::Scenario &scenario, std::uint32_t horizon_steps)
    : line_(scenario.line), horizon_s_(static_cast<double>(horizon_steps) * scenario.period_s) {
  for (const auto &vehicle : scenario.vehicles) {
    ids_.push_back(vehicle.id);
    range_m_.push_back(vehicle.params.radar_range_m);
    max_acceleration_mps2_.push_back(
        max_acceleration_mps2(vehicle.params, scenario.line, scenario.environment));
  }
}

std::vector<NeighbourVehicle> RadarNeighbours::at_start(const config::Scenario &scenario) {
  std::vector<NeighbourVehicle> vehicles;
  for (const auto &vehicle : scenario.vehicles) {
    vehicles.push_back({vehicle.id, vehicle.initial_track_id, vehicle.initial_position_m,
                        vehicle.params.length_m, 0.0});
  }
  return vehicles;
}

const std::vector<std::vector<std::string>> &
RadarNeighbours::update(const std::vector<NeighbourVehicle> &vehicles) {
  if (vehicles.size() != ids_.size()) {
    throw std::invalid_argument("radar neighbours: " + std::to_string(vehicles.size()) +
                                " vehicles given, the scenario has " + std::to_string(ids_.size()));
  }
  std::vector<double> reach_m; // how far each front can run in the horizon [m]
  std::vector<std::vector<std::string>> tracks;
  std::vector<std::vector<std::string>> kept_tracks; // within the hysteresis
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    if (vehicles[i].id != ids_[i]) {
      throw std::invalid_argument("radar neighbours: vehicle " + vehicles[i].id + " given where " +
                                  ids_[i] + " is in the scenario");
    }
    const double v = std::max(vehicles[i].speed_mps, 0.0);
    reach_m.push_back(v * horizon_s_ + 0.5 * max_acceleration_mps2_[i] * horizon_s_ * horizon_s_ +
                      kSlack_m);
    tracks.push_back(
        reachable_tracks(line_, vehicles[i].track_id, vehicles[i].front_m, reach_m.back()));
    kept_tracks.push_back(reachable_tracks(line_, vehicles[i].track_id, vehicles[i].front_m,
                                           reach_m.back() + kNeighbourHysteresis_m));
  }
  std::vector<std::vector<std::string>> sets(vehicles.size());
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const auto &own = vehicles[i];
    const std::vector<std::string> *previous = sets_.empty() ? nullptr : &sets_[i];
    for (std::size_t j = 0; j < vehicles.size(); ++j) {
      if (j == i) {
        continue;
      }
      const auto &other = vehicles[j];
      const bool was_in = previous != nullptr && std::find(previous->begin(), previous->end(),
                                                           other.id) != previous->end();
      const double extra_m = was_in ? kNeighbourHysteresis_m : 0.0;
      // On a circuit the other's front in the own front's lap (across the wrap).
      const double other_front_m = running_chainage_near_m(line_, own.front_m, other.front_m);
      const bool ahead = other_front_m > own.front_m - reach_m[j] - extra_m;
      const bool near =
          other_front_m - other.length_m <= own.front_m + reach_m[i] + range_m_[i] + extra_m;
      const bool same_track =
          was_in ? meet(kept_tracks[i], kept_tracks[j]) : meet(tracks[i], tracks[j]);
      if (ahead && near && same_track) {
        sets[i].push_back(other.id);
      }
    }
  }
  sets_ = std::move(sets);
  return sets_;
}

} // namespace ifom
