// The ATS's judgment loop of Fig. 2 over a run: every evaluation interval it takes, per
// direction, the forecast Kp in force and
// the vehicles in service, computes Kc (mode_decision.hpp), decides with the rule
// |Kp - Kc| > Kq and the hold time, and reports the capacity offered against the demand
// and each decision with its reason. Pure core (no DDS): the node feeds it the fleet
// and publishes what it returns.
#pragma once

#include "ifom/ats/mode_decision.hpp"
#include "ifom/common/config.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ifom::ats {

// The mode-decision parameters of a scenario's supervision file, for a fleet of
// `fleet_vehicles` vehicles.
DecisionParams decision_params(const config::SupervisionParams &params, int fleet_vehicles);

// A forecast Kp this many times what the whole fleet carries in one direction is an
// input error: the decision adds at most the whole fleet (ModeDecider), so refusing it
// loses no decision, and a real forecast does not exceed the fleet's capacity by an order
// of magnitude (a flow in passengers/h given as Kp does) [-].
inline constexpr double kMaxDemandOverFleetCapacity = 10.0;

// The ATS's bounds of a forecast in the scenario: Kp at most
// kMaxDemandOverFleetCapacity x the Kc of the whole fleet with the scenario's
// supervision parameters (and never above kMaxForecastKp), issued and valid from no
// later than the end of the run. Without supervision parameters, the absolute bounds
// with the run's end.
ForecastLimits forecast_limits(const config::Scenario &scenario);

// What is in service in one direction.
struct FleetCount {
  int vehicles_in_service{}; // SVOM or IFOM, running in the direction [-]
  int formations{};          // IFOM formations among them [-]
};

// One judgment of one direction (CapacityStatus on the bus, a row of capacity.csv).
struct CapacityRecord {
  Direction direction{Direction::up};
  double time_s{};                  // [s]
  std::optional<double> kp;         // forecast in force; none without one [-]
  double kc{};                      // [-]
  double kq{};                      // [-]
  FleetCount fleet;                 //
  double capacity_pph{};            // capacity offered [passengers/h]
  std::optional<double> demand_pph; // Kp x C_ref; none without a forecast [passengers/h]
};

// A decision worth an operator's event: an adjustment, or a change of outcome (keep ->
// hold, hold -> keep, no forecast -> keep, ...).
struct DecisionRecord {
  Direction direction{Direction::up};
  double time_s{}; // [s]
  ModeDecision decision;
  bool has_forecast{true}; // false: no forecast in force, capacity kept
};

// The vehicles in service per direction under the given orders: every vehicle in SVOM
// or IFOM counts in the direction of its journey (journey_direction, regrouping.hpp),
// every formation once; INACTIVE vehicles and withdrawn ones (marked to park) do not
// count.
struct OperationOrder;
std::map<Direction, FleetCount> fleet_in_service(const config::Scenario &scenario,
                                                 const std::vector<OperationOrder> &orders);

// Kc of one direction from the service run (service_capacity.hpp), and one vehicle's
// share of it (per_vehicle_kc) [-].
struct MeasuredKc {
  double kc{};          // [-]
  double per_vehicle{}; // > 0 [-]
};

class CapacityPlanner {
public:
  // Validates; fleet_vehicles is the number of vehicles of the scenario; kc_settle_s:
  // DecisionParams::kc_settle_s (with Kc from the service run) [s].
  CapacityPlanner(const config::SupervisionParams &params, int fleet_vehicles,
                  double kc_settle_s = 0.0);

  struct Judgment {
    std::vector<CapacityRecord> capacity;  // both directions, up first
    std::vector<DecisionRecord> decisions; // only those worth an event
  };
  // Judges both directions at now_s. The node calls it every evaluation_interval_s of
  // simulated time (the ATS's judgment grid, docs/design.md). day: the day's forecasts
  // (scenario key day_forecast), Kp from kp_in_force (a live one in force overrides
  // them); none: the live ones alone. service_kc: Kc per direction from the service
  // actually run (a service plan, service_capacity.hpp), instead of the vehicles in
  // service x 3600 / cycle_time_s, and the vehicles to add or withdraw counted in its
  // per-vehicle share.
  Judgment update(double now_s, const ForecastBook &forecasts,
                  const std::map<Direction, FleetCount> &fleet, const ForecastBook *day = nullptr,
                  const std::map<Direction, MeasuredKc> *service_kc = nullptr);

  // The adjustment just decided for the direction moved no vehicle: no hold time after it
  // (the next judgment decides afresh).
  void not_carried_out(Direction direction) { decider_.not_carried_out(direction); }
  const config::SupervisionParams &params() const { return params_; }

private:
  enum class Outcome { none, no_forecast, keep, add, withdraw, hold };

  config::SupervisionParams params_;
  DecisionParams decision_params_;
  ModeDecider decider_;
  std::map<Direction, Outcome> seen_;
};

} // namespace ifom::ats
