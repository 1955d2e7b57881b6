// How the ATS carries out a capacity decision in a service plan's day (issue 15, item 4;
// ats/README.md, "Regrouping in a service plan's day"). Pure core (no DDS).
// - add k: k parked vehicles from the depot enter service. Of the INACTIVE vehicles
//   standing on a depot track (not a main-track parking place), first those whose depot
//   track's exit route joins the main track in the decision's direction, then the others;
//   within each, the one nearest its track's exit first (the largest front chainage: none
//   ordered out behind a parked one, the depot tracks being run through one way), then by
//   vehicle id. The ATS orders each in SVOM to the first station ahead of
//   its front, departing at the order's effective time; its first stop is held to the
//   plan's headway (held_dwell_s) as every stop is. Joining into formations is not used.
// - withdraw k: k units in service running in the decision's direction, the one nearest
//   (along its path) to its next withdrawal platform first, ties by id, never the last
//   unit in service on the line. Each leaves service at its next stop at a withdrawal
//   platform from which a free stabling point is reachable: every passenger alights,
//   none boards, and it runs to that point (Regrouper::reachable_stabling_point) through
//   the OC's switches and parks (Regrouper::park).
#pragma once

#include "ifom/ats/mode_decision.hpp"
#include "ifom/ats/regrouping.hpp"
#include "ifom/ats/service.hpp"
#include "ifom/ats/supervision.hpp"
#include "ifom/common/config.hpp"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ifom::ats {

// Whether a unit may leave service at station_id: a terminal platform
// (ServiceDispatcher::terminal_platform) or a depot-side one (a route from the main track
// onto a depot track with stabling points begins between its stopping point and the next
// station's).
bool withdrawal_platform(const config::Line &line, const ServiceDispatcher &service,
                         const std::string &station_id);

// How far ahead of front_m along the path the next withdrawal platform's stopping point
// lies (more than TrainDescriber::kPlatformCapture_m ahead: not the one a unit stands
// at) [m]; none when the line has no withdrawal platform.
std::optional<double> distance_to_withdrawal_platform_m(const config::Line &line,
                                                        const ServiceDispatcher &service,
                                                        double front_m);

// The vehicles (ids, in the order they enter service, at most k) that enter service for
// an add decision in `direction` (rule above).
std::vector<std::string> depot_vehicles_to_add(const config::Scenario &scenario,
                                               const std::vector<OperationOrder> &orders,
                                               const std::map<std::string, VehicleView> &vehicles,
                                               Direction direction, int k);

// The units (their leaders' or single vehicles' ids, at most k) chosen to leave service
// for a withdraw decision in `direction` (rule above); `withdrawing`: units chosen
// before, in service until their withdrawal platform (not chosen again, and not counted
// as staying in service).
std::vector<std::string> units_to_withdraw(const config::Scenario &scenario,
                                           const ServiceDispatcher &service,
                                           const std::vector<OperationOrder> &orders,
                                           const std::map<std::string, VehicleView> &vehicles,
                                           Direction direction, int k,
                                           const std::set<std::string> &withdrawing);

} // namespace ifom::ats
