#include "ifom/ats/regrouping.hpp"

#include "ifom/common/line_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ifom::ats {
namespace {

// A formation or a vehicle running alone, in service.
struct Unit {
  std::string formation_id;              // empty for a single vehicle
  std::vector<OperationOrder *> members; // front to back
};

std::vector<Unit> units_in_service(std::vector<OperationOrder> &orders) {
  std::vector<Unit> units;
  std::map<std::string, std::size_t> by_formation;
  for (OperationOrder &o : orders) {
    if (o.mode == Mode::inactive || o.park_when_stopped) {
      continue;
    }
    if (o.mode == Mode::svom) {
      units.push_back({"", {&o}});
      continue;
    }
    auto [it, fresh] = by_formation.try_emplace(o.formation_id, units.size());
    if (fresh) {
      units.push_back({o.formation_id, {}});
    }
    units[it->second].members.push_back(&o);
  }
  for (Unit &u : units) {
    std::sort(u.members.begin(), u.members.end(),
              [](const OperationOrder *a, const OperationOrder *b) {
                return a->position_in_formation < b->position_in_formation;
              });
  }
  return units;
}

// The units running in `direction` (all without one).
std::vector<Unit> units_running(const config::Scenario &scenario,
                                std::vector<OperationOrder> &orders,
                                std::optional<Direction> direction) {
  std::vector<Unit> units = units_in_service(orders);
  if (direction) {
    units.erase(std::remove_if(units.begin(), units.end(),
                               [&](const Unit &u) {
                                 return journey_direction(scenario, *u.members.front()) !=
                                        *direction;
                               }),
                units.end());
  }
  return units;
}

void touch(std::vector<OperationOrder *> &touched, OperationOrder *order) {
  if (std::find(touched.begin(), touched.end(), order) == touched.end()) {
    touched.push_back(order);
  }
}

// A failed vehicle (failures.hpp) stands with its front between chainages from_m and
// to_m: no parked vehicle joins a unit across it.
bool failed_between(const std::vector<OperationOrder> &orders,
                    const std::map<std::string, VehicleView> &vehicles, double from_m,
                    double to_m) {
  return std::any_of(orders.begin(), orders.end(), [&](const OperationOrder &o) {
    if (!o.failed) {
      return false;
    }
    const double front_m = vehicles.at(o.vehicle_id).front_m;
    return front_m > from_m && front_m <= to_m;
  });
}

} // namespace

std::vector<OperationOrder> issue(const std::vector<OperationOrder *> &touched,
                                  std::uint32_t issued_step, std::uint32_t effective_step) {
  std::vector<OperationOrder> changed;
  for (OperationOrder *o : touched) {
    ++o->revision;
    o->issued_step = issued_step;
    o->effective_step = effective_step;
    changed.push_back(*o);
  }
  return changed;
}

void renumber(const std::string &formation_id, const std::vector<OperationOrder *> &members,
              std::vector<OperationOrder *> &touched) {
  const bool alone = members.size() == 1;
  for (std::size_t place = 0; place < members.size(); ++place) {
    OperationOrder &o = *members[place];
    o.mode = alone ? Mode::svom : Mode::ifom;
    o.formation_id = alone ? "" : formation_id;
    o.position_in_formation = static_cast<std::uint8_t>(alone ? 0 : place);
    o.formation_size = static_cast<std::uint8_t>(members.size());
    o.vehicle_ahead_id = place == 0 ? "" : members[place - 1]->vehicle_id;
    o.formation_rear_id = place == 0 && !alone ? members.back()->vehicle_id : "";
    touch(touched, &o);
  }
}

Direction journey_direction(const config::Scenario &scenario, const OperationOrder &order) {
  const auto destination_m = destination_stopping_point_m(scenario.line, order.destination_station);
  if (!destination_m) {
    return Direction::up;
  }
  if (const config::TrackPiece *piece = piece_at(scenario.line, *destination_m)) {
    return piece->direction < 0 ? Direction::down : Direction::up;
  }
  const config::ScenarioVehicle &vehicle = scenario.vehicle(order.vehicle_id);
  return *destination_m > vehicle.initial_position_m ? Direction::up : Direction::down;
}

std::optional<double> destination_stopping_point_m(const config::Line &line,
                                                   const std::string &destination) {
  for (const auto &station : line.stations) {
    if (station.id == destination) {
      return station.stopping_point_m;
    }
  }
  for (const auto &point : line.stabling_points) {
    if (point.id == destination) {
      return point.stopping_point_m;
    }
  }
  return std::nullopt;
}

Regrouper::Regrouper(const config::Scenario &scenario, double comfortable_deceleration_mps2,
                     double margin_m)
    : scenario_(scenario), line_(scenario.line), deceleration_mps2_(comfortable_deceleration_mps2),
      margin_m_(margin_m) {}

bool Regrouper::add_one(std::vector<OperationOrder> &orders,
                        const std::map<std::string, VehicleView> &vehicles, RegroupResult &result,
                        std::vector<OperationOrder *> &touched,
                        std::optional<Direction> direction) const {
  std::vector<Unit> units = units_running(scenario_, orders, direction);
  OperationOrder *best_joiner = nullptr;
  Unit *best_unit = nullptr;
  double best_gap_m = std::numeric_limits<double>::infinity();
  for (OperationOrder &candidate : orders) {
    if (candidate.mode != Mode::inactive || candidate.failed) {
      continue;
    }
    const VehicleView &c = vehicles.at(candidate.vehicle_id);
    for (Unit &unit : units) {
      if (static_cast<int>(unit.members.size()) >= scenario_.controller.max_formation_size) {
        continue;
      }
      const VehicleView &rear = vehicles.at(unit.members.back()->vehicle_id);
      const double gap_m = rear.front_m - rear.length_m - c.front_m;
      if (gap_m > 0.0 && gap_m < best_gap_m &&
          !failed_between(orders, vehicles, c.front_m, rear.front_m - rear.length_m)) {
        best_gap_m = gap_m;
        best_joiner = &candidate;
        best_unit = &unit;
      }
    }
  }
  if (best_joiner == nullptr) {
    result.notes.push_back(
        std::string("no parked vehicle behind a unit with room") +
        (direction ? " running " + std::string(direction_name(*direction)) : std::string()) +
        ": not added");
    return false;
  }
  const OperationOrder &leader = *best_unit->members.front();
  const std::string formation_id =
      best_unit->formation_id.empty() ? "F-" + leader.vehicle_id : best_unit->formation_id;
  OperationOrder &joiner = *best_joiner;
  joiner.profile = leader.profile;
  joiner.destination_station = leader.destination_station;
  joiner.departure_time_s = 0.0;
  joiner.standstill_distance_m = scenario_.controller.standstill_distance_m;
  joiner.time_gap_s = scenario_.controller.time_gap_s;
  for (OperationOrder *member : best_unit->members) {
    member->standstill_distance_m = scenario_.controller.standstill_distance_m;
    member->time_gap_s = scenario_.controller.time_gap_s;
  }
  best_unit->members.push_back(&joiner);
  renumber(formation_id, best_unit->members, touched);
  result.notes.push_back(joiner.vehicle_id + " joins " + formation_id + " behind " +
                         joiner.vehicle_ahead_id + " (gap " +
                         std::to_string(static_cast<int>(best_gap_m)) + " m)");
  ++result.done;
  return true;
}

const config::StablingPoint *
Regrouper::reachable_stabling_point(const VehicleView &v, const std::vector<OperationOrder> &orders,
                                    const std::map<std::string, VehicleView> &vehicles) const {
  const config::Line &line = scenario_.line;
  const std::string track = v.track_id.empty() ? line.main_track_id : v.track_id;
  const double stopping_m = v.speed_mps * v.speed_mps / (2.0 * deceleration_mps2_) + margin_m_;
  const config::Route *first = nullptr; // the first junction ahead onto a track with points
  for (const auto &route : line.routes) {
    const bool has_points = line.has_stabling_points(route.to_track);
    if (route.from_track == track && route.to_track != track && has_points &&
        route.leave_m > v.front_m && (first == nullptr || route.entry_m < first->entry_m)) {
      first = &route;
    }
  }
  if (first == nullptr) {
    return nullptr;
  }
  const config::StablingPoint *best = nullptr;
  for (const auto &point : line.stabling_points) {
    if (point.track_id != first->to_track || point.stopping_point_m < v.front_m + stopping_m) {
      continue;
    }
    const bool heading = std::any_of(orders.begin(), orders.end(), [&](const OperationOrder &o) {
      return o.destination_station == point.id && o.mode != Mode::inactive;
    });
    const bool standing = std::any_of(vehicles.begin(), vehicles.end(), [&](const auto &entry) {
      const VehicleView &w = entry.second;
      return w.track_id == point.track_id && w.front_m > point.stopping_point_m - w.length_m &&
             w.front_m - w.length_m < point.stopping_point_m;
    });
    if (!heading && !standing &&
        (best == nullptr || point.stopping_point_m > best->stopping_point_m)) {
      best = &point;
    }
  }
  return best;
}

bool Regrouper::withdraw_one(std::vector<OperationOrder> &orders,
                             const std::map<std::string, VehicleView> &vehicles,
                             RegroupResult &result, std::vector<OperationOrder *> &touched,
                             std::optional<Direction> direction,
                             std::vector<OperationOrder *> &leavers,
                             std::vector<std::string> &left_formations) const {
  std::vector<Unit> units = units_running(scenario_, orders, direction);
  if (units.empty()) {
    result.notes.push_back(
        std::string("no vehicle in service") +
        (direction ? " running " + std::string(direction_name(*direction)) : std::string()) +
        ": nothing withdrawn");
    return false;
  }
  const bool stabling = !scenario_.line.stabling_points.empty();
  const auto can_stable = [&](const Unit &u) {
    return stabling && reachable_stabling_point(vehicles.at(u.members.back()->vehicle_id), orders,
                                                vehicles) != nullptr;
  };
  // The largest formation (of equal ones, the one that can reach a stabling point);
  // among single vehicles, the rearmost.
  const auto pick = std::max_element(units.begin(), units.end(), [&](const Unit &a, const Unit &b) {
    if (a.members.size() != b.members.size()) {
      return a.members.size() < b.members.size();
    }
    if (can_stable(a) != can_stable(b)) {
      return can_stable(b);
    }
    return vehicles.at(a.members.back()->vehicle_id).front_m >
           vehicles.at(b.members.back()->vehicle_id).front_m;
  });
  Unit &unit = *pick;
  OperationOrder &leaver = *unit.members.back();
  const VehicleView &v = vehicles.at(leaver.vehicle_id);
  std::string destination;
  if (stabling) {
    const config::StablingPoint *point = reachable_stabling_point(v, orders, vehicles);
    if (point == nullptr) {
      result.notes.push_back(leaver.vehicle_id +
                             " cannot leave: no free stabling point it can reach ahead");
      return false;
    }
    destination = point->id;
  } else {
    const double stopping_m = v.speed_mps * v.speed_mps / (2.0 * deceleration_mps2_) + margin_m_;
    const config::Station *station = line_.next_station(v.front_m + stopping_m, 0.0);
    if (station == nullptr && v.speed_mps >= kStandstillSpeed_mps) {
      result.notes.push_back(leaver.vehicle_id + " cannot leave: no station ahead to stop at");
      return false;
    }
    destination = station != nullptr ? station->id : leaver.destination_station;
  }
  const std::string formation_id = unit.formation_id;
  unit.members.pop_back();
  leaver.mode = Mode::svom;
  leaver.profile = config::DrivingProfile::ato;
  leaver.formation_id.clear();
  leaver.position_in_formation = 0;
  leaver.formation_size = 1;
  // It keeps single-vehicle spacing to the member it leaves (vobc: "Single-vehicle
  // spacing"); a single vehicle withdrawn keeps it to none (its radar still sees).
  leaver.vehicle_ahead_id = unit.members.empty() ? "" : unit.members.back()->vehicle_id;
  leaver.formation_rear_id.clear();
  leaver.destination_station = destination;
  leaver.departure_time_s = 0.0;
  leaver.park_when_stopped = true;
  touch(touched, &leaver);
  leavers.push_back(&leaver);
  if (!unit.members.empty()) {
    renumber(formation_id, unit.members, touched);
  }
  left_formations.push_back(formation_id);
  --result.done;
  return true;
}

void Regrouper::order_stabling(std::vector<OperationOrder> &orders,
                               const std::map<std::string, VehicleView> &vehicles,
                               std::vector<OperationOrder *> &touched,
                               std::vector<std::string> &notes) const {
  const config::Line &line = scenario_.line;
  for (const config::Route &entry : line.routes) {
    if (entry.from_track != line.main_track_id || entry.to_track == line.main_track_id ||
        !line.has_stabling_points(entry.to_track)) {
      continue; // not a junction into a depot track with points
    }
    // How far a vehicle still has to its way in: along the main track to the entry, or
    // (past it, on the junction or on the depot track already) how far it is in, as a
    // negative distance [m]. On the main track a front up to kOverrunAllowance_m past the
    // entry is on the junction (not a lap away), so the order does not flip while a
    // vehicle crosses it.
    const auto to_go_m = [&](const VehicleView &v) {
      return v.track_id == entry.to_track
                 ? entry.entry_m - v.front_m
                 : distance_ahead_m(line, v.front_m, entry.entry_m, kOverrunAllowance_m);
    };
    std::vector<OperationOrder *> heading;
    std::vector<const config::StablingPoint *> points;
    for (OperationOrder &o : orders) {
      const config::StablingPoint *point = line.stabling_point(o.destination_station);
      const VehicleView &v = vehicles.at(o.vehicle_id);
      if (o.park_when_stopped && o.mode != Mode::inactive && point != nullptr &&
          point->track_id == entry.to_track &&
          (v.track_id == entry.to_track || v.track_id.empty() ||
           v.track_id == line.main_track_id)) {
        heading.push_back(&o);
        points.push_back(point);
      }
    }
    std::stable_sort(
        heading.begin(), heading.end(), [&](const OperationOrder *a, const OperationOrder *b) {
          return to_go_m(vehicles.at(a->vehicle_id)) < to_go_m(vehicles.at(b->vehicle_id));
        });
    std::stable_sort(points.begin(), points.end(),
                     [](const config::StablingPoint *a, const config::StablingPoint *b) {
                       return a->stopping_point_m > b->stopping_point_m;
                     });
    for (std::size_t i = 0; i < heading.size(); ++i) {
      if (heading[i]->destination_station != points[i]->id) {
        notes.push_back(heading[i]->vehicle_id + " now runs to " + points[i]->id + " (was " +
                        heading[i]->destination_station + "): of the vehicles heading for " +
                        entry.to_track + ", the one ahead takes the point furthest in");
        heading[i]->destination_station = points[i]->id;
        touch(touched, heading[i]);
      }
    }
  }
}

RegroupResult Regrouper::order_stabling(std::vector<OperationOrder> &orders,
                                        const std::map<std::string, VehicleView> &vehicles,
                                        std::uint32_t issued_step,
                                        std::uint32_t effective_step) const {
  RegroupResult result;
  std::vector<OperationOrder *> touched;
  order_stabling(orders, vehicles, touched, result.notes);
  result.changed = issue(touched, issued_step, effective_step);
  return result;
}

RegroupResult Regrouper::regroup(int change, std::vector<OperationOrder> &orders,
                                 const std::map<std::string, VehicleView> &vehicles,
                                 std::uint32_t issued_step, std::uint32_t effective_step,
                                 std::optional<Direction> direction) const {
  RegroupResult result;
  std::vector<OperationOrder *> touched;
  std::vector<OperationOrder *> leavers;
  std::vector<std::string> left_formations; // the formation each leaver left, "" alone
  for (int k = 0; k < std::abs(change); ++k) {
    const bool ok = change > 0 ? add_one(orders, vehicles, result, touched, direction)
                               : withdraw_one(orders, vehicles, result, touched, direction, leavers,
                                              left_formations);
    if (!ok) {
      break;
    }
  }
  std::vector<std::string> reordered;
  order_stabling(orders, vehicles, touched, reordered);
  for (std::size_t i = 0; i < leavers.size(); ++i) { // with the points as ordered
    const OperationOrder *leaver = leavers[i];
    const std::string &formation_id = left_formations[i];
    result.notes.push_back(leaver->vehicle_id + " leaves" +
                           (formation_id.empty() ? std::string() : " " + formation_id) +
                           ", runs alone to " + leaver->destination_station + " and parks there");
  }
  result.notes.insert(result.notes.end(), reordered.begin(), reordered.end());
  result.changed = issue(touched, issued_step, effective_step);
  return result;
}

RegroupResult Regrouper::park(std::vector<OperationOrder> &orders,
                              const std::map<std::string, VehicleView> &vehicles,
                              std::uint32_t issued_step, std::uint32_t effective_step) const {
  RegroupResult result;
  for (OperationOrder &o : orders) {
    if (!o.park_when_stopped || vehicles.at(o.vehicle_id).speed_mps >= kStandstillSpeed_mps) {
      continue;
    }
    const config::StablingPoint *point = scenario_.line.stabling_point(o.destination_station);
    if (point != nullptr &&
        std::abs(vehicles.at(o.vehicle_id).front_m - point->stopping_point_m) > kParkCapture_m) {
      continue; // standing short of its stabling point (held at an authority, say)
    }
    o.park_when_stopped = false;
    o.mode = Mode::inactive;
    o.vehicle_ahead_id.clear();
    ++o.revision;
    o.issued_step = issued_step;
    o.effective_step = effective_step;
    result.changed.push_back(o);
    result.notes.push_back(o.vehicle_id + " parked at " + o.destination_station + " (" +
                           std::to_string(static_cast<int>(vehicles.at(o.vehicle_id).front_m)) +
                           " m)");
  }
  return result;
}

} // namespace ifom::ats
