#include "ifom/ats/service.hpp"

#include "ifom/common/line_pieces.hpp"

#include <algorithm>
#include <optional>
#include <sstream>

namespace ifom::ats {

ServiceDispatcher::ServiceDispatcher(const config::Scenario &scenario)
    : geometry_(scenario.line), period_s_(scenario.period_s) {
  for (const auto &vehicle : scenario.vehicles) {
    const config::Formation *formation = scenario.formation_of(vehicle.id);
    if (vehicle.service_until_s && (formation == nullptr || formation->members[0] == vehicle.id)) {
      until_s_[vehicle.id] = *vehicle.service_until_s;
    }
  }
}

void ServiceDispatcher::on_arrival(const std::string &vehicle_id, const std::string &station_id,
                                   std::uint32_t step) {
  if (until_s_.count(vehicle_id) != 0) {
    arrivals_.push_back({vehicle_id, station_id, step});
  }
}

const config::Station *ServiceDispatcher::next_station(const std::string &station_id) const {
  const config::Station *station = geometry_.station(station_id);
  return station == nullptr ? nullptr : geometry_.next_station(station->stopping_point_m, 0.0);
}

bool ServiceDispatcher::terminal_platform(const std::string &station_id) const {
  const config::Station *station = geometry_.station(station_id);
  const config::Station *next = next_station(station_id);
  if (station == nullptr || next == nullptr) {
    return true;
  }
  const config::Line &line = geometry_.line();
  return is_circuit(line) &&
         piece_at(line, station->stopping_point_m) != piece_at(line, next->stopping_point_m);
}

std::vector<OperationOrder> ServiceDispatcher::dispatch(std::uint32_t step,
                                                        std::uint32_t effective_step,
                                                        std::vector<OperationOrder> &orders,
                                                        std::vector<std::string> &notes,
                                                        const StopHandler &on_stop) {
  std::vector<OperationOrder> changed;
  for (const Arrival &arrival : arrivals_) {
    const auto unit = std::find_if(orders.begin(), orders.end(), [&](const OperationOrder &o) {
      return o.vehicle_id == arrival.vehicle_id;
    });
    if (unit == orders.end() || unit->mode == Mode::inactive ||
        unit->destination_station != arrival.station_id) {
      continue; // not its destination (or no longer in service): nothing to dispatch
    }
    const std::string formation_id = unit->formation_id;
    const auto member = [&](const OperationOrder &order) {
      return order.vehicle_id == arrival.vehicle_id ||
             (!formation_id.empty() && order.formation_id == formation_id);
    };
    const double arrived_s = static_cast<double>(arrival.step) * period_s_;
    const bool ended = arrived_s >= until_s_.at(arrival.vehicle_id);
    const config::Station *next = next_station(arrival.station_id);
    std::optional<StopOutcome> stop;
    if (on_stop) {
      std::vector<const OperationOrder *> unit_orders; // front to back
      for (const OperationOrder &order : orders) {
        if (member(order)) {
          unit_orders.push_back(&order);
        }
      }
      std::stable_sort(unit_orders.begin(), unit_orders.end(),
                       [](const OperationOrder *a, const OperationOrder *b) {
                         return a->position_in_formation < b->position_in_formation;
                       });
      std::vector<std::string> ids;
      for (const OperationOrder *order : unit_orders) {
        ids.push_back(order->vehicle_id);
      }
      stop = on_stop(arrival.station_id, arrived_s, ids);
    }
    std::ostringstream note;
    note << arrival.vehicle_id << " arrived at " << arrival.station_id << " at " << arrived_s
         << " s";
    const bool withdrawn = stop && !stop->withdraw_to.empty();
    const bool stands =
        !withdrawn && (next == nullptr || (ended && terminal_platform(arrival.station_id)));
    const double departure_s =
        arrived_s + (stop ? stop->dwell_s : geometry_.station(arrival.station_id)->dwell_s);
    if (withdrawn) {
      note << ": leaves service, every passenger off, to " << stop->withdraw_to << ", departure "
           << departure_s << " s";
      until_s_.erase(arrival.vehicle_id);
    } else if (stands) {
      note << ": service ended, stands there";
    } else {
      note << ": next " << next->id << ", departure " << departure_s << " s"
           << (ended ? " (service ended: to the next terminal platform)" : "");
    }
    notes.push_back(note.str());
    if (stands && !stop) {
      continue;
    }
    for (OperationOrder &order : orders) {
      if (!member(order)) {
        continue;
      }
      order.revision += 1;
      order.issued_step = step;
      order.effective_step = effective_step;
      if (withdrawn) {
        order.destination_station = stop->withdraw_to;
        order.departure_time_s = departure_s;
        order.park_when_stopped = true;
      } else if (!stands) {
        order.destination_station = next->id;
        order.departure_time_s = departure_s;
      }
      if (stop) {
        const auto load = stop->load_kg.find(order.vehicle_id);
        if (load != stop->load_kg.end()) {
          order.load_kg = load->second;
        }
      }
      changed.push_back(order);
    }
  }
  arrivals_.clear();
  return changed;
}

} // namespace ifom::ats
