#include "ifom/ats/passengers.hpp"

#include "ifom/common/line_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ifom::ats {
namespace {

constexpr double seconds_per_hour = 3600.0;

} // namespace

double mean_wait_s(const std::vector<double> &waits_s) {
  if (waits_s.empty()) {
    return 0.0;
  }
  return std::accumulate(waits_s.begin(), waits_s.end(), 0.0) / static_cast<double>(waits_s.size());
}

double percentile_95_wait_s(std::vector<double> waits_s) {
  if (waits_s.empty()) {
    return 0.0;
  }
  // Nearest rank: the smallest wait with at least 95 % of the waits at or below it.
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(waits_s.size())));
  const auto nth = waits_s.begin() + static_cast<std::ptrdiff_t>(rank - 1);
  std::nth_element(waits_s.begin(), nth, waits_s.end());
  return *nth;
}

double held_dwell_s(double passenger_dwell_s, double early_s,
                    const config::ServiceBandDirection &bounds) {
  return std::min(bounds.dwell_max_s, passenger_dwell_s + std::max(0.0, early_s));
}

PassengerModel::PassengerModel(const config::ServicePlan &plan, const config::Line &line,
                               double reference_capacity_pph)
    : params_(plan.params), reference_capacity_pph_(reference_capacity_pph) {
  if (!(reference_capacity_pph > 0.0) || !std::isfinite(reference_capacity_pph)) {
    throw std::invalid_argument("reference_capacity_pph must be > 0 and finite");
  }
  // Platforms in line order (sorted by stopping point: each direction in running order).
  for (const auto &station : line.stations) {
    const auto w = std::find_if(
        plan.stations.begin(), plan.stations.end(),
        [&station](const config::StationWeights &s) { return s.station_id == station.id; });
    if (w == plan.stations.end()) {
      throw std::invalid_argument("station '" + station.id + "' has no weights in " +
                                  plan.source_file);
    }
    Platform p;
    p.station_id = station.id;
    p.direction = station_direction(line, station);
    p.arrival_share = w->arrival_weight;
    p.alighting_weight = w->alighting_weight;
    platforms_.push_back(p);
  }
  for (const int direction : {1, -1}) {
    double arrivals = 0.0;
    double ahead = 0.0;
    bool last = true;
    for (auto p = platforms_.rbegin(); p != platforms_.rend(); ++p) {
      if (p->direction != direction) {
        continue;
      }
      arrivals += p->arrival_share;
      ahead += p->alighting_weight;
      p->alighting_ahead = ahead;
      p->last = last;
      last = false;
    }
    for (auto &p : platforms_) {
      if (p.direction == direction) {
        p.arrival_share = arrivals > 0.0 ? p.arrival_share / arrivals : 0.0;
      }
    }
  }
}

template <typename Platforms>
auto &PassengerModel::find_platform(Platforms &platforms, const std::string &station_id) {
  const auto it =
      std::find_if(platforms.begin(), platforms.end(),
                   [&station_id](const Platform &p) { return p.station_id == station_id; });
  if (it == platforms.end()) {
    throw std::invalid_argument("unknown station '" + station_id + "'");
  }
  return *it;
}

PassengerModel::Platform &PassengerModel::platform(const std::string &station_id) {
  return find_platform(platforms_, station_id);
}

const PassengerModel::Platform &PassengerModel::platform(const std::string &station_id) const {
  return find_platform(platforms_, station_id);
}

void PassengerModel::arrive(double now_s, double dt_s, std::optional<double> kp_up,
                            std::optional<double> kp_down) {
  if (!(dt_s > 0.0)) {
    throw std::invalid_argument("arrive: dt_s must be > 0");
  }
  for (auto &p : platforms_) {
    const std::optional<double> kp = p.direction > 0 ? kp_up : kp_down;
    if (!kp || !(*kp > 0.0)) {
      continue;
    }
    p.accumulated += *kp * reference_capacity_pph_ / seconds_per_hour * p.arrival_share * dt_s;
    const double whole = std::floor(p.accumulated);
    p.accumulated -= whole;
    const auto n = static_cast<std::int64_t>(whole);
    p.queue_s.insert(p.queue_s.end(), static_cast<std::size_t>(n), now_s);
    p.record.arrived += n;
  }
}

StopResult PassengerModel::stop(const std::string &station_id, double now_s,
                                const std::vector<std::string> &unit,
                                const config::ServiceBandDirection &bounds, bool leaving_service) {
  if (unit.empty()) {
    throw std::invalid_argument("stop: a unit has at least one vehicle");
  }
  Platform &p = platform(station_id);
  const double door_rate_pax_per_s = params_.door_flow_pax_per_s * params_.doors_per_vehicle;
  const auto door_limit = static_cast<std::int64_t>(std::floor(
      door_rate_pax_per_s * std::max(0.0, bounds.dwell_max_s - params_.door_overhead_s)));
  const double share = p.last || leaving_service ? 1.0
                       : p.alighting_ahead > 0.0 ? p.alighting_weight / p.alighting_ahead
                                                 : 0.0;
  StopResult result;
  std::vector<std::int64_t> room; // free places each vehicle may still take [passengers]
  for (const auto &id : unit) {
    VehicleAtStop v;
    v.vehicle_id = id;
    const std::int64_t before = on_board(id);
    v.alighted = std::min(
        before, static_cast<std::int64_t>(std::llround(static_cast<double>(before) * share)));
    v.on_board = before - v.alighted;
    room.push_back(std::max<std::int64_t>(
        0, std::min(params_.capacity_pax() - v.on_board, door_limit - v.alighted)));
    result.vehicles.push_back(v);
  }
  while (!leaving_service && !p.queue_s.empty()) {
    const auto most = std::max_element(room.begin(), room.end()); // the first of equals
    if (*most <= 0) {
      break;
    }
    VehicleAtStop &v = result.vehicles[static_cast<std::size_t>(most - room.begin())];
    --*most;
    ++v.boarded;
    ++v.on_board;
    p.record.waits_s.push_back(now_s - p.queue_s.front());
    p.queue_s.pop_front();
  }
  double busiest_s = 0.0;
  for (auto &v : result.vehicles) {
    on_board_[v.vehicle_id] = v.on_board;
    v.load_kg = static_cast<double>(v.on_board) * params_.mass_per_passenger_kg;
    p.record.alighted += v.alighted;
    p.record.boarded += v.boarded;
    busiest_s =
        std::max(busiest_s, static_cast<double>(v.alighted + v.boarded) / door_rate_pax_per_s);
  }
  result.left_behind = static_cast<std::int64_t>(p.queue_s.size());
  p.record.left_behind += result.left_behind;
  result.dwell_s =
      std::clamp(params_.door_overhead_s + busiest_s, bounds.dwell_min_s, bounds.dwell_max_s);
  return result;
}

std::int64_t PassengerModel::on_board(const std::string &vehicle_id) const {
  const auto it = on_board_.find(vehicle_id);
  return it == on_board_.end() ? 0 : it->second;
}

std::int64_t PassengerModel::waiting(const std::string &station_id) const {
  return static_cast<std::int64_t>(platform(station_id).queue_s.size());
}

const PlatformRecord &PassengerModel::record(const std::string &station_id) const {
  return platform(station_id).record;
}

std::int64_t PassengerModel::arrived() const {
  return std::accumulate(platforms_.begin(), platforms_.end(), std::int64_t{0},
                         [](std::int64_t n, const Platform &p) { return n + p.record.arrived; });
}

std::int64_t PassengerModel::boarded() const {
  return std::accumulate(platforms_.begin(), platforms_.end(), std::int64_t{0},
                         [](std::int64_t n, const Platform &p) { return n + p.record.boarded; });
}

std::int64_t PassengerModel::alighted() const {
  return std::accumulate(platforms_.begin(), platforms_.end(), std::int64_t{0},
                         [](std::int64_t n, const Platform &p) { return n + p.record.alighted; });
}

std::int64_t PassengerModel::waiting() const {
  return std::accumulate(platforms_.begin(), platforms_.end(), std::int64_t{0},
                         [](std::int64_t n, const Platform &p) {
                           return n + static_cast<std::int64_t>(p.queue_s.size());
                         });
}

std::int64_t PassengerModel::on_board() const {
  return std::accumulate(on_board_.begin(), on_board_.end(), std::int64_t{0},
                         [](std::int64_t n, const auto &v) { return n + v.second; });
}

} // namespace ifom::ats
