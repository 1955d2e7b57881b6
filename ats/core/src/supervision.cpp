#include "ifom/ats/supervision.hpp"

#include <algorithm>
#include <cmath>

namespace ifom::ats {

std::vector<OperationOrder> initial_orders(const config::Scenario &scenario) {
  std::vector<OperationOrder> orders;
  orders.reserve(scenario.vehicles.size());
  for (const auto &vehicle : scenario.vehicles) {
    OperationOrder order;
    order.vehicle_id = vehicle.id;
    order.mode = vehicle.parked ? Mode::inactive : Mode::svom;
    // A member's journey is its leader's (the loader gives followers the same values).
    const config::ScenarioVehicle *journey = &vehicle;
    if (const config::Formation *formation = scenario.formation_of(vehicle.id)) {
      const auto &members = formation->members;
      const auto place = static_cast<std::size_t>(
          std::find(members.begin(), members.end(), vehicle.id) - members.begin());
      order.mode = Mode::ifom;
      order.formation_id = formation->id;
      order.position_in_formation = static_cast<std::uint8_t>(place);
      order.formation_size = static_cast<std::uint8_t>(members.size());
      if (place == 0) {
        order.formation_rear_id = members.back();
      } else {
        order.vehicle_ahead_id = members[place - 1];
      }
      journey = &scenario.vehicle(members.front());
    }
    order.profile = journey->profile;
    order.standstill_distance_m = scenario.controller.standstill_distance_m;
    order.time_gap_s = scenario.controller.time_gap_s;
    order.destination_station = journey->destination_station;
    order.departure_time_s = journey->departure_time_s;
    orders.push_back(order);
  }
  return orders;
}

TrainDescriber::TrainDescriber(const config::Line &line, double platform_capture_m)
    : geometry_(line), capture_m_(platform_capture_m) {}

const config::Station *TrainDescriber::station_near(double front_m) const {
  for (const auto &station : geometry_.line().stations) {
    if (std::abs(distance_ahead_m(geometry_.line(), station.stopping_point_m, front_m)) <=
        capture_m_) {
      return &station;
    }
  }
  return nullptr;
}

std::vector<DescriberEvent> TrainDescriber::update(const std::string &vehicle_id,
                                                   std::uint32_t step, double front_m,
                                                   double speed_mps) {
  std::vector<DescriberEvent> events;
  auto [entry, first_seen] = tracks_.try_emplace(vehicle_id);
  Track &track = entry->second;
  const bool standing = speed_mps < kStandstillSpeed_mps;
  if (first_seen) {
    track.standing = standing;
    const auto *station = station_near(front_m);
    track.at_station = station != nullptr && standing ? station->id : "";
    return events;
  }
  if (track.standing && !standing) {
    if (!track.at_station.empty()) {
      events.push_back({DescriberEvent::Kind::departure, vehicle_id, track.at_station, step, 0.0});
    }
    track.at_station.clear();
  } else if (!track.standing && standing) {
    if (const auto *station = station_near(front_m); station != nullptr) {
      track.at_station = station->id;
      events.push_back({DescriberEvent::Kind::arrival, vehicle_id, station->id, step,
                        distance_ahead_m(geometry_.line(), station->stopping_point_m, front_m)});
    }
  }
  track.standing = standing;
  return events;
}

} // namespace ifom::ats
