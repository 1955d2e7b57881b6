// The ATS node: owns the ATS core (ifom/ats/ats_core.hpp) and does the DDS around it. It
// publishes the operation commands in force before step 0, then at every step of the
// OC's cycle grid reads every vehicle's state (ifom/vehicle/cycle_state), the forecasts
// that came (ifom/ats/forecast) and, on a line with routes at its cycle steps, the OC's
// answers that hold (ifom/oc/route_status, after the OC's marker of their cycle); it
// calls the core and writes what it returns: events, operation commands, capacity
// statuses (ifom/ats/capacity), route requests (ifom/ats/route_request) and the cycle's
// markers, and the records <out>/capacity.csv, decisions.csv, orders.csv
// (docs/design.md, "Time"; ats/README.md).
#pragma once

#include "ifom/ats/ats_core.hpp"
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
  void publish(std::uint32_t step, const AtsStepOutput &out);
  std::vector<Forecast> take_forecasts();
  // Waits for the OC's route answers the core needs at `step` and takes those that hold
  // by then; the exit status when they do not come.
  std::optional<int> take_route_answers(std::uint32_t step, std::vector<RouteAnswer> &answers);

  dds::NodeOptions options_;
  const config::Scenario &scenario_;
  AtsCore core_;
  dds::Participant participant_;
  dds::Signal signal_;
  dds::RunReporter reporter_;
  dds::VehicleWriters<ifom::msg::OperationCommandPubSubType> command_writer_; // per vehicle
  dds::FleetStates fleet_;
  std::mutex forecasts_mutex_;
  std::vector<ifom::msg::PassengerFlowForecast> arrived_; // by the reader's thread
  dds::Reader<ifom::msg::PassengerFlowForecastPubSubType> forecast_reader_;
  std::unique_ptr<dds::Writer<ifom::msg::CapacityStatusPubSubType>> capacity_writer_;
  std::ofstream capacity_csv_;
  std::ofstream decisions_csv_;
  std::ofstream orders_csv_; // every order published, at its effective time
  std::ofstream stops_csv_;  // with passengers: every vehicle at every stop
  std::unique_ptr<dds::Writer<ifom::msg::RouteRequestPubSubType>> request_writer_;
  dds::CycleInbox<ifom::msg::RouteStatus> statuses_; // taken at the ATS's cycle steps
  std::unique_ptr<dds::Reader<ifom::msg::RouteStatusPubSubType>> status_reader_;
};

} // namespace ifom::ats
