// Service runs (issue 15): a vehicle in service (scenario key service_until_s) is
// dispatched by the ATS station by station. When the train describer has seen it
// arrive at the destination of its order, the ATS gives it the next station on its
// path (the next stopping point ahead: on a two-track line's circuit lap after lap, A-down
// then A-up) with departure_time_s = arrival + the station's dwell_s, at its next cycle
// step (effective command_lead_s later, as every order). A formation is dispatched
// through its leader: every member gets the same destination and departure and keeps
// its place. After the service has ended (an arrival at or after service_until_s) the
// unit runs on to the next terminal platform (the last station of its track before a
// turning loop: D-up or A-down; on a line without a circuit the last station) and
// stands there. Pure core (no DDS).
#pragma once

#include "ifom/ats/supervision.hpp"
#include "ifom/common/line_geometry.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ifom::ats {

// What a stop of a unit gives its next order: the dwell (departure = arrival + dwell) and
// each vehicle's load from the order's effective step on (a service plan's passengers).
struct StopOutcome {
  double dwell_s{};                      // [s]
  std::map<std::string, double> load_kg; // by vehicle id [kg]
  // A unit leaving service here (service_regrouping.hpp): the stabling point it runs to
  // and parks at (its orders marked to park); empty: it stays in service.
  std::string withdraw_to;
};
// Called at the dispatch of a unit that arrived at its order's destination: the station,
// the arrival time [s] and the unit's vehicles front to back.
using StopHandler = std::function<StopOutcome(const std::string &station_id, double arrived_s,
                                              const std::vector<std::string> &unit)>;

class ServiceDispatcher {
public:
  explicit ServiceDispatcher(const config::Scenario &scenario);

  // Whether any vehicle of the scenario is in service.
  bool any() const { return !until_s_.empty(); }
  // Whether the unit led by (or the vehicle alone) vehicle_id is in service.
  bool in_service(const std::string &vehicle_id) const { return until_s_.count(vehicle_id) != 0; }
  // A vehicle from the depot enters service until until_s [s] (an add decision in a
  // service plan's day, service_regrouping.hpp): its arrivals are dispatched from now on.
  void enter_service(const std::string &vehicle_id, double until_s) {
    until_s_[vehicle_id] = until_s;
  }
  // An arrival the train describer saw at `step` (remembered for the next dispatch).
  void on_arrival(const std::string &vehicle_id, const std::string &station_id, std::uint32_t step);
  // At an ATS cycle step: the next leg of every unit in service that arrived at its
  // order's destination since the last call; the changed orders (revision + 1, issued
  // at `step`, effective at effective_step) are applied to `orders` and returned, with
  // a note each. With on_stop, the dwell and the loads are the handler's (also at the
  // terminal platform where a unit's service ends: an order with its new loads, the same
  // destination; and for a unit the handler withdraws, StopOutcome::withdraw_to: the
  // stabling point, marked to park, out of service from then on); without, the
  // station's dwell_s and the loads unchanged.
  std::vector<OperationOrder> dispatch(std::uint32_t step, std::uint32_t effective_step,
                                       std::vector<OperationOrder> &orders,
                                       std::vector<std::string> &notes,
                                       const StopHandler &on_stop = {});

  // The first station whose stopping point lies ahead of a front at front_m (on a depot
  // track beside the main track, with the main track's chainage) [m].
  const config::Station *station_ahead(double front_m) const {
    return geometry_.next_station(front_m, 0.0);
  }
  // The station after station_id on the path (nullptr after a line's last one).
  const config::Station *next_station(const std::string &station_id) const;
  // The last station of its track before a turning loop, or a line's last station.
  bool terminal_platform(const std::string &station_id) const;

private:
  struct Arrival {
    std::string vehicle_id;
    std::string station_id;
    std::uint32_t step{};
  };
  LineGeometry geometry_;
  double period_s_;
  std::map<std::string, double> until_s_; // the units in service: leaders and single vehicles
  std::vector<Arrival> arrivals_;         // since the last dispatch, in order
};

} // namespace ifom::ats
