#include "ifom/ats/service_regrouping.hpp"

#include "ifom/common/line_pieces.hpp"

#include <algorithm>
#include <utility>

namespace ifom::ats {
namespace {

// The direction in which a depot track's exit route joins the main track; up when the
// line has no pieces or no exit route.
Direction exit_direction(const config::Line &line, const std::string &depot_track) {
  for (const config::Route &route : line.routes) {
    if (route.from_track == depot_track && route.to_track == line.main_track_id) {
      const config::TrackPiece *piece = piece_at(line, route.join_m);
      return piece != nullptr && piece->direction < 0 ? Direction::down : Direction::up;
    }
  }
  return Direction::up;
}

// The ids of the first n (key, id) pairs in order of key, then id.
template <typename Key>
std::vector<std::string> first_ids(std::vector<std::pair<Key, std::string>> ranked, int n) {
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < ranked.size() && static_cast<int>(i) < n; ++i) {
    ids.push_back(ranked[i].second);
  }
  return ids;
}

} // namespace

bool withdrawal_platform(const config::Line &line, const ServiceDispatcher &service,
                         const std::string &station_id) {
  if (service.terminal_platform(station_id)) {
    return true;
  }
  const config::Station *next = service.next_station(station_id);
  const auto station = std::find_if(line.stations.begin(), line.stations.end(),
                                    [&](const config::Station &s) { return s.id == station_id; });
  if (next == nullptr || station == line.stations.end()) {
    return false;
  }
  const double to_next_m =
      distance_ahead_m(line, station->stopping_point_m, next->stopping_point_m, 0.0);
  return std::any_of(line.routes.begin(), line.routes.end(), [&](const config::Route &route) {
    const config::Track *to = line.track(route.to_track);
    if (route.from_track != line.main_track_id || to == nullptr ||
        to->kind != config::TrackKind::depot || !line.has_stabling_points(to->id)) {
      return false;
    }
    const double entry_m = distance_ahead_m(line, station->stopping_point_m, route.entry_m, 0.0);
    return entry_m > 0.0 && entry_m < to_next_m;
  });
}

std::optional<double> distance_to_withdrawal_platform_m(const config::Line &line,
                                                        const ServiceDispatcher &service,
                                                        double front_m) {
  std::optional<double> best;
  for (const config::Station &station : line.stations) {
    if (!withdrawal_platform(line, service, station.id)) {
      continue;
    }
    const double d_m = distance_ahead_m(line, front_m, station.stopping_point_m,
                                        -TrainDescriber::kPlatformCapture_m);
    if (d_m > TrainDescriber::kPlatformCapture_m && (!best || d_m < *best)) {
      best = d_m;
    }
  }
  return best;
}

std::vector<std::string> depot_vehicles_to_add(const config::Scenario &scenario,
                                               const std::vector<OperationOrder> &orders,
                                               const std::map<std::string, VehicleView> &vehicles,
                                               Direction direction, int k) {
  // ((0: exits the direction's way, -front [m]), id): on one depot track the vehicle
  // nearest its exit first, so that none is ordered out behind a parked one.
  std::vector<std::pair<std::pair<int, double>, std::string>> candidates;
  for (const OperationOrder &order : orders) {
    const auto view = vehicles.find(order.vehicle_id);
    if (order.mode != Mode::inactive || order.failed || view == vehicles.end()) {
      continue;
    }
    const config::Track *track = scenario.line.track(view->second.track_id);
    if (track == nullptr || track->kind != config::TrackKind::depot) {
      continue;
    }
    candidates.emplace_back(std::pair{exit_direction(scenario.line, track->id) == direction ? 0 : 1,
                                      -view->second.front_m},
                            order.vehicle_id);
  }
  return first_ids(std::move(candidates), k);
}

std::vector<std::string> units_to_withdraw(const config::Scenario &scenario,
                                           const ServiceDispatcher &service,
                                           const std::vector<OperationOrder> &orders,
                                           const std::map<std::string, VehicleView> &vehicles,
                                           Direction direction, int k,
                                           const std::set<std::string> &withdrawing) {
  int staying = 0;                                     // units in service not withdrawing
  std::vector<std::pair<double, std::string>> running; // (distance [m], id) in the direction
  for (const OperationOrder &order : orders) {
    if (order.mode == Mode::inactive || order.park_when_stopped ||
        order.position_in_formation != 0 || !service.in_service(order.vehicle_id) ||
        withdrawing.count(order.vehicle_id) != 0) {
      continue;
    }
    ++staying;
    const auto view = vehicles.find(order.vehicle_id);
    if (view == vehicles.end() || journey_direction(scenario, order) != direction) {
      continue;
    }
    const std::optional<double> d_m =
        distance_to_withdrawal_platform_m(scenario.line, service, view->second.front_m);
    if (d_m) {
      running.emplace_back(*d_m, order.vehicle_id);
    }
  }
  return first_ids(std::move(running), std::min(k, staying - 1)); // the last unit stays
}

} // namespace ifom::ats
