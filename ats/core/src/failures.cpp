#include "ifom/ats/failures.hpp"

#include "ifom/ats/regrouping.hpp"

#include <algorithm>

namespace ifom::ats {

FailureResult take_out_failed(const std::string &failed_id, std::vector<OperationOrder> &orders,
                              std::uint32_t issued_step, std::uint32_t effective_step) {
  FailureResult result;
  const auto failed = std::find_if(orders.begin(), orders.end(), [&](const OperationOrder &o) {
    return o.vehicle_id == failed_id;
  });
  if (failed == orders.end() || failed->failed) {
    return result;
  }
  std::vector<OperationOrder *> touched;
  const std::string formation_id = failed->mode == Mode::ifom ? failed->formation_id : "";
  std::vector<OperationOrder *> members; // the formation's, front to back
  for (OperationOrder &o : orders) {
    if (!formation_id.empty() && o.mode == Mode::ifom && o.formation_id == formation_id) {
      members.push_back(&o);
    }
  }
  std::sort(members.begin(), members.end(), [](const OperationOrder *a, const OperationOrder *b) {
    return a->position_in_formation < b->position_in_formation;
  });
  const auto at = std::find(members.begin(), members.end(), &*failed);
  const std::vector<OperationOrder *> ahead(members.begin(), at);
  const std::vector<OperationOrder *> behind(at == members.end() ? at : at + 1, members.end());
  const std::string destination = members.empty() ? "" : members.front()->destination_station;

  OperationOrder &v = *failed;
  result.notes.push_back(v.vehicle_id + " failed: out of service (INACTIVE, not in Kc)" +
                         (formation_id.empty() ? "" : ", " + formation_id + " cut at it"));
  v.mode = Mode::inactive;
  v.failed = true;
  v.park_when_stopped = false;
  v.formation_id.clear();
  v.position_in_formation = 0;
  v.formation_size = 1;
  v.vehicle_ahead_id.clear();
  v.formation_rear_id.clear();
  touched.push_back(&v);

  // The members ahead: the formation, renumbered (one left: alone in SVOM).
  renumber(formation_id, ahead, touched);
  if (!ahead.empty()) {
    result.notes.push_back(ahead.size() == 1 ? ahead.front()->vehicle_id + " runs alone in SVOM"
                                             : formation_id + " runs on with " +
                                                   std::to_string(ahead.size()) + " members");
  }
  // Each member behind: alone in SVOM, spaced from the vehicle ahead of it.
  for (std::size_t i = 0; i < behind.size(); ++i) {
    OperationOrder &o = *behind[i];
    o.mode = Mode::svom;
    o.profile = config::DrivingProfile::ato;
    o.formation_id.clear();
    o.position_in_formation = 0;
    o.formation_size = 1;
    o.vehicle_ahead_id = i == 0 ? v.vehicle_id : behind[i - 1]->vehicle_id;
    o.formation_rear_id.clear();
    o.destination_station = destination;
    o.departure_time_s = 0.0;
    touched.push_back(&o);
    result.notes.push_back(o.vehicle_id + " leaves " + formation_id + ", runs alone in SVOM to " +
                           destination + " behind " + o.vehicle_ahead_id);
  }
  result.changed = issue(touched, issued_step, effective_step);
  return result;
}

} // namespace ifom::ats
