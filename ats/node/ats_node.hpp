// The ATS node: owns the supervision core, publishes operation commands, follows the
// fleet's states in lock-step and publishes departures and arrivals as events. It takes
// the operators' passenger-flow forecasts (ifom/ats/forecast), validates each one at the
// next step and reports it as an event: accepted, or refused with the reason (the last
// good one stays in force). With the scenario's supervision parameters it judges the
// capacity against the forecasts (capacity_planner.hpp): CapacityStatus per direction
// on ifom/ats/capacity, each decision as a MODE_DECISION event, both also recorded in
// <out>/capacity.csv and <out>/decisions.csv. It carries the decisions out by regrouping
// (regrouping.hpp): new operation orders, effective command_lead_s after the judgment,
// then at every step of its cycle (ats_cycle_s) the "orders complete" marker the VOBCs
// wait for. On a line with routes it asks the OC for the route at every switch ahead of
// a vehicle with a run (route_planner.hpp), once per cycle: RouteRequest on
// ifom/ats/route_request, then the cycle's marker the OC waits for; it takes the OC's
// answers (ifom/oc/route_status) that hold at its cycle step, after the OC's marker of
// their cycle (docs/design.md, "Time").
#pragma once

#include "ifom/ats/capacity_planner.hpp"
#include "ifom/ats/mode_decision.hpp"
#include "ifom/ats/regrouping.hpp"
#include "ifom/ats/route_planner.hpp"
#include "ifom/ats/supervision.hpp"
#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/node_options.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace ifom::ats {

class AtsNode {
public:
  AtsNode(const dds::NodeOptions &options, const config::Scenario &scenario,
          const std::string &participant_name);
  ~AtsNode();
  int run();

private:
  void publish(const OperationOrder &order);
  // Validates the forecasts that arrived since the last step, at step `step`.
  void take_forecasts(std::uint32_t step);
  // Judges the capacity when due and publishes and records what it found.
  void judge_capacity(std::uint32_t step, const std::vector<ifom::msg::VehicleState> &states);
  // The marker that every order of this cycle step has been written (docs/design.md).
  void publish_orders_complete(std::uint32_t step);
  // Waits for the OC's route answers that hold at `step` (the marker of the OC's last
  // cycle whose outputs take effect by then); nullopt when they are in, otherwise the
  // exit status.
  std::optional<int> wait_route_statuses(std::uint32_t step);
  // Feeds the OC's answers that hold at `step` and the fleet to the route planner, sends
  // what it asks for, then the cycle's request marker.
  void set_routes(std::uint32_t step, const std::vector<ifom::msg::VehicleState> &states);

  dds::NodeOptions options_;
  const config::Scenario &scenario_;
  dds::Participant participant_;
  dds::Signal signal_;
  dds::RunReporter reporter_;
  dds::Writer<ifom::msg::OperationCommandPubSubType> command_writer_;
  dds::FleetStates fleet_;
  TrainDescriber describer_;
  std::mutex forecasts_mutex_;
  std::vector<ifom::msg::PassengerFlowForecast> arrived_; // by the reader's thread
  ForecastBook forecasts_;
  dds::Reader<ifom::msg::PassengerFlowForecastPubSubType> forecast_reader_;
  std::vector<OperationOrder> orders_;       // in force
  std::unique_ptr<CapacityPlanner> planner_; // none without supervision parameters
  std::uint32_t evaluation_steps_{1};        // the judgment grid [steps]
  std::uint32_t cycle_steps_{1};             // the ATS's cycle; every step without supervision
  std::uint32_t oc_cycle_steps_;             // the OC's cycle [steps]
  std::uint32_t command_lead_steps_{0};      // issued_step to effective_step [steps]
  std::unique_ptr<Regrouper> regrouper_;
  std::unique_ptr<dds::Writer<ifom::msg::CapacityStatusPubSubType>> capacity_writer_;
  std::ofstream capacity_csv_;
  std::ofstream decisions_csv_;
  std::ofstream orders_csv_;             // every order published, at its effective time
  std::unique_ptr<RoutePlanner> routes_; // lines with routes, with supervision parameters
  std::unique_ptr<dds::Writer<ifom::msg::RouteRequestPubSubType>> request_writer_;
  dds::CycleInbox<ifom::msg::RouteStatus> statuses_; // taken at the ATS's cycle steps
  std::unique_ptr<dds::Reader<ifom::msg::RouteStatusPubSubType>> status_reader_;
};

} // namespace ifom::ats
