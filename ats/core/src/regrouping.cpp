#include "ifom/ats/regrouping.hpp"

#include <algorithm>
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

void touch(std::vector<OperationOrder *> &touched, OperationOrder *order) {
  if (std::find(touched.begin(), touched.end(), order) == touched.end()) {
    touched.push_back(order);
  }
}

// Sizes, places, the vehicle ahead and the leader's rear from the members' order.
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

} // namespace

Regrouper::Regrouper(const config::Scenario &scenario, double comfortable_deceleration_mps2,
                     double margin_m)
    : scenario_(scenario), line_(scenario.line), deceleration_mps2_(comfortable_deceleration_mps2),
      margin_m_(margin_m) {}

bool Regrouper::add_one(std::vector<OperationOrder> &orders,
                        const std::map<std::string, VehicleView> &vehicles, RegroupResult &result,
                        std::vector<OperationOrder *> &touched) const {
  std::vector<Unit> units = units_in_service(orders);
  OperationOrder *best_joiner = nullptr;
  Unit *best_unit = nullptr;
  double best_gap_m = std::numeric_limits<double>::infinity();
  for (OperationOrder &candidate : orders) {
    if (candidate.mode != Mode::inactive) {
      continue;
    }
    const VehicleView &c = vehicles.at(candidate.vehicle_id);
    for (Unit &unit : units) {
      if (static_cast<int>(unit.members.size()) >= scenario_.controller.max_formation_size) {
        continue;
      }
      const VehicleView &rear = vehicles.at(unit.members.back()->vehicle_id);
      const double gap_m = rear.front_m - rear.length_m - c.front_m;
      if (gap_m > 0.0 && gap_m < best_gap_m) {
        best_gap_m = gap_m;
        best_joiner = &candidate;
        best_unit = &unit;
      }
    }
  }
  if (best_joiner == nullptr) {
    result.notes.push_back("no parked vehicle behind a unit with room: not added");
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

bool Regrouper::withdraw_one(std::vector<OperationOrder> &orders,
                             const std::map<std::string, VehicleView> &vehicles,
                             RegroupResult &result, std::vector<OperationOrder *> &touched) const {
  std::vector<Unit> units = units_in_service(orders);
  if (units.empty()) {
    result.notes.push_back("no vehicle in service: nothing withdrawn");
    return false;
  }
  // The largest formation; among single vehicles, the rearmost.
  const auto pick = std::max_element(units.begin(), units.end(), [&](const Unit &a, const Unit &b) {
    if (a.members.size() != b.members.size()) {
      return a.members.size() < b.members.size();
    }
    return vehicles.at(a.members.back()->vehicle_id).front_m >
           vehicles.at(b.members.back()->vehicle_id).front_m;
  });
  Unit &unit = *pick;
  OperationOrder &leaver = *unit.members.back();
  const VehicleView &v = vehicles.at(leaver.vehicle_id);
  const double stopping_m = v.speed_mps * v.speed_mps / (2.0 * deceleration_mps2_) + margin_m_;
  const config::Station *station = line_.next_station(v.front_m + stopping_m, 0.0);
  if (station == nullptr && v.speed_mps >= kStandstill_mps) {
    result.notes.push_back(leaver.vehicle_id + " cannot leave: no station ahead to stop at");
    return false;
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
  if (station != nullptr) {
    leaver.destination_station = station->id;
  }
  leaver.departure_time_s = 0.0;
  leaver.park_when_stopped = true;
  touch(touched, &leaver);
  if (!unit.members.empty()) {
    renumber(formation_id, unit.members, touched);
  }
  result.notes.push_back(leaver.vehicle_id + " leaves" +
                         (formation_id.empty() ? std::string() : " " + formation_id) +
                         ", runs alone to " + leaver.destination_station + " and parks there");
  --result.done;
  return true;
}

RegroupResult Regrouper::regroup(int change, std::vector<OperationOrder> &orders,
                                 const std::map<std::string, VehicleView> &vehicles,
                                 std::uint32_t issued_step, std::uint32_t effective_step) const {
  RegroupResult result;
  std::vector<OperationOrder *> touched;
  for (int k = 0; k < std::abs(change); ++k) {
    const bool ok = change > 0 ? add_one(orders, vehicles, result, touched)
                               : withdraw_one(orders, vehicles, result, touched);
    if (!ok) {
      break;
    }
  }
  for (OperationOrder *o : touched) {
    ++o->revision;
    o->issued_step = issued_step;
    o->effective_step = effective_step;
    result.changed.push_back(*o);
  }
  return result;
}

RegroupResult Regrouper::park(std::vector<OperationOrder> &orders,
                              const std::map<std::string, VehicleView> &vehicles,
                              std::uint32_t issued_step, std::uint32_t effective_step) const {
  RegroupResult result;
  for (OperationOrder &o : orders) {
    if (!o.park_when_stopped || vehicles.at(o.vehicle_id).speed_mps >= kStandstill_mps) {
      continue;
    }
    o.park_when_stopped = false;
    o.mode = Mode::inactive;
    o.vehicle_ahead_id.clear();
    ++o.revision;
    o.issued_step = issued_step;
    o.effective_step = effective_step;
    result.changed.push_back(o);
    result.notes.push_back(o.vehicle_id + " parked at " +
                           std::to_string(static_cast<int>(vehicles.at(o.vehicle_id).front_m)) +
                           " m");
  }
  return result;
}

} // namespace ifom::ats
