// The ATS's domain logic over a run, pure (no DDS): what the node calls at every step of
// the OC's cycle grid with the fleet's states, the forecasts that arrived and the OC's
// route answers that hold, and what it returns for the node to publish and record.
// Per step (ats/README.md): at the ATS's cycle steps the forecasts are validated
// (ForecastBook), at judgment steps the capacity is judged (CapacityPlanner) and the
// decisions carried out (Regrouper), the units in service that arrived are given their
// next leg (ServiceDispatcher), on a line with routes the route requests are made
// (RoutePlanner); at every step the train describer reports departures and arrivals.
#pragma once

#include "ifom/ats/capacity_planner.hpp"
#include "ifom/ats/failures.hpp"
#include "ifom/ats/forecast_schedule.hpp"
#include "ifom/ats/mode_decision.hpp"
#include "ifom/ats/passengers.hpp"
#include "ifom/ats/regrouping.hpp"
#include "ifom/ats/route_planner.hpp"
#include "ifom/ats/service.hpp"
#include "ifom/ats/service_capacity.hpp"
#include "ifom/ats/service_regrouping.hpp"
#include "ifom/ats/supervision.hpp"
#include "ifom/common/config.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ifom::ats {

// A leaving member stops at the first station beyond its comfortable stopping distance
// plus this margin [m].
inline constexpr double kLeaverStopMargin_m = 30.0;

// A vehicle's state at a step, as the ATS reads it (VehicleState).
struct FleetVehicle {
  std::string id;
  std::string track_id;      // track its front is on
  double front_m{};          // [m]
  double speed_mps{};        // [m/s]
  double length_m{};         // [m]
  bool commands_lost{false}; // its plant lost its VOBC's commands: failed (failures.hpp)
};

// An answer of the OC (RouteStatus) that holds at the step.
struct RouteAnswer {
  std::string route_id;
  std::string vehicle_id;
  PlannedRouteState state{PlannedRouteState::refused};
  std::uint32_t step{}; // the OC's cycle step it was decided at [steps]
};

// Something for the operator: an event on the bus and a line in the log.
struct Notice {
  enum class Kind { log, departure, arrival, mode_decision, forecast_rejected };
  enum class Severity { info, warning };
  Kind kind{Kind::log};
  Severity severity{Severity::info};
  std::string vehicle_id; // empty: not about one vehicle
  std::string text;
};

// One row of decisions.csv: a decision worth an event and what became of it.
struct DecisionRow {
  DecisionRecord record;
  std::string carried_out; // vehicles moved (+ added, - withdrawn); empty: no adjustment
  std::string text;        // the reason with the regrouper's notes
};

// One row of stops.csv (records::kStopColumns): one vehicle of a unit at a passenger stop
// (a service plan's passenger model; ats/README.md, "Passengers").
struct StopRow {
  double time_s{};     // the unit's arrival, as the train describer saw it [s]
  std::string unit_id; // the formation id, or the vehicle id of a vehicle alone
  std::string station_id;
  Direction direction{Direction::up};
  VehicleAtStop vehicle; // alighted, boarded, on board after the stop, its load
  double dwell_s{};      // the unit's dwell, the headway hold included [s]
  double held_s{};       // the headway hold in it [s]
  double early_s{};      // against the plan's headway (negative: late); 0 for the first unit [s]
  std::int64_t waiting_after{}; // on the platform when the unit leaves [passengers]
  std::int64_t left_behind{};   // of those, the ones the unit had no room for [passengers]
};

// What one step gives, in the order the node publishes it.
struct AtsStepOutput {
  std::vector<Notice> notices;                // events, in order
  std::vector<OperationOrder> orders;         // changed orders, in order
  std::vector<CapacityRecord> capacity;       // a judgment: both directions
  std::vector<DecisionRow> decisions;         // a judgment: the decisions worth an event
  std::vector<PlannedRequest> route_requests; // by vehicle id
  std::vector<StopRow> stops;                 // the passenger stops dispatched, in order
  bool cycle_step{false}; // an ATS cycle step: the node writes the orders' marker, and on
                          // a line with routes the route requests' marker
};

class AtsCore {
public:
  // Checks the scenario's supervision parameters (config::ConfigError, check_startup).
  explicit AtsCore(const config::Scenario &scenario);

  // The orders in force at the start, published before step 0.
  const std::vector<OperationOrder> &orders() const { return orders_; }
  // The grid the node calls step() on: the OC's cycle [steps].
  std::uint32_t grid_steps() const { return grid_steps_; }
  // An order issued at step E takes effect at E + this [steps].
  std::uint32_t command_lead_steps() const { return command_lead_steps_; }
  // With supervision parameters the ATS decides and is in the lock-step; without, it
  // only describes (an observer).
  bool supervises() const { return planner_ != nullptr; }
  // Sets routes (supervision parameters and a line with routes).
  bool sets_routes() const { return routes_ != nullptr; }
  // Runs the passenger model (a service plan, with supervision parameters).
  bool carries_passengers() const { return passengers_ != nullptr; }
  // The rows of platforms.csv (records::kPlatformColumns) so far, one per platform in line
  // order, no line end; none without passengers.
  std::vector<std::string> platform_rows() const;
  // The OC's cycle step whose route answers (and marker) step() needs at `step`: its
  // last cycle whose outputs hold by then; none when step() needs none.
  std::optional<std::uint32_t> route_answers_needed(std::uint32_t step) const;

  // One step of the grid (a whole multiple of grid_steps()). `forecasts`: those that
  // arrived since the last call, in arrival order (taken at the next cycle step);
  // `answers`: the OC's answers that hold at `step`, in the order the OC wrote them.
  AtsStepOutput step(std::uint32_t step, const std::vector<FleetVehicle> &states,
                     const std::vector<Forecast> &forecasts,
                     const std::vector<RouteAnswer> &answers);

private:
  void take_forecasts(std::uint32_t step, AtsStepOutput &out);
  // The vehicles failed by `step` leave service (failures.hpp); at the cycle steps.
  void take_out_failed(std::uint32_t step, const std::vector<FleetVehicle> &states,
                       AtsStepOutput &out);
  void judge_capacity(std::uint32_t step, AtsStepOutput &out);
  // An add or withdraw decision in a service plan's day (service_regrouping.hpp): depot
  // vehicles enter service, units are chosen to leave at their withdrawal platform.
  void carry_out_in_service(const DecisionRecord &decision, std::uint32_t step,
                            std::uint32_t effective_step, DecisionRow &row, AtsStepOutput &out);
  void set_routes(std::uint32_t step, const std::vector<FleetVehicle> &states,
                  const std::vector<RouteAnswer> &answers, AtsStepOutput &out);
  void describe(std::uint32_t step, const std::vector<FleetVehicle> &states, AtsStepOutput &out);
  // A unit in service stops at its order's destination: the passengers alight and board
  // (PassengerModel::stop), the dwell with the headway hold (held_dwell_s), the rows.
  StopOutcome stop_unit(const std::string &station_id, double arrived_s,
                        const std::vector<std::string> &unit, AtsStepOutput &out);
  // A departure seen: a unit leaving its direction's first platform passes the reference
  // point of Kc from the service run.
  void count_pass(const DescriberEvent &departure);
  Direction direction_of(const std::string &station_id) const;
  // The vehicles in service whose passes make a direction's Kc (per_vehicle_kc).
  int vehicles_for_kc(const std::map<Direction, FleetCount> &fleet, Direction direction) const;
  double time_s(std::uint32_t step) const { return static_cast<double>(step) * period_s_; }

  const config::Scenario &scenario_;
  double period_s_;
  TrainDescriber describer_;
  ForecastBook forecasts_;
  std::vector<Forecast> pending_; // arrived, taken at the next cycle step
  std::vector<OperationOrder> orders_;
  std::unique_ptr<CapacityPlanner> planner_; // none without supervision parameters
  std::unique_ptr<Regrouper> regrouper_;
  std::unique_ptr<RoutePlanner> routes_; // lines with routes, with supervision parameters
  ServiceDispatcher service_;            // the service runs (with supervision parameters)
  std::uint32_t grid_steps_;             // the OC's cycle [steps]
  std::uint32_t cycle_steps_{1};         // the ATS's cycle; every step without supervision
  std::uint32_t evaluation_steps_{1};    // the judgment grid [steps]
  std::uint32_t command_lead_steps_{0};  // issued_step to effective_step [steps]
  ForecastBook day_;                     // the day's forecasts (day_forecast); empty: none
  // With a service plan (and supervision parameters):
  std::unique_ptr<PassengerModel> passengers_;
  std::unique_ptr<ServiceCapacityMeter> service_capacity_;
  std::map<Direction, std::string> reference_station_; // each direction's first platform
  std::map<std::string, double> last_departure_s_;     // per platform, the last unit's [s]
  std::set<std::string> withdrawing_;        // units chosen to leave service at their next
                                             // withdrawal platform (leaders, vehicles alone)
  std::map<std::string, VehicleView> views_; // the fleet at the last cycle step
  std::map<Direction, int> at_start_;        // vehicles in service at the start, counted
                                             // for each direction's Kc (kc_from_start)
};

// What the ATS core would refuse at start-up (its constructor's checks), for
// ifom_validate and the node: throws config::ConfigError naming the file and field.
void check_startup(const config::Scenario &scenario);

// The log line of an order ("operation command for V1: revision 2, IFOM in F1 ...").
std::string describe(const OperationOrder &order);
// "ifom", "svom" or "inactive" (orders.csv).
const char *mode_name(Mode mode);

// The rows of <out>/*.csv (the columns of ifom/common/operation_records.hpp), no line
// end: a judgment's capacity row, a decision's row (the reason quoted), an order's row.
std::string capacity_row(const CapacityRecord &record);
std::string decision_row(const DecisionRow &row);
std::string order_row(const OperationOrder &order, double period_s);
// A row of stops.csv (records::kStopColumns), no line end.
std::string stop_row(const StopRow &row);

} // namespace ifom::ats
