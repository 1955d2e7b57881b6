// The ATS node: owns the ATS core (ifom/ats/ats_core.hpp) and does the DDS around it. It
// publishes the operation commands in force before step 0, then at every step of the
// OC's cycle grid reads every vehicle's state (ifom/vehicle/cycle_state), the forecasts
// that came (ifom/ats/forecast) and, on a line with routes at its cycle steps, the OC's
// answers that hold (ifom/oc/route_status, after the OC's marker of their cycle); it
// calls the core and writes what it returns: events, operation commands, capacity
// statuses (ifom/ats/capacity), route requests (ifom/ats/route_request) and the cycle's
// markers, and the records <out>/capacity.csv, decisions.csv, orders.csv
// (docs/design.md, "Time"; ats/README.md). With --journal it appends every cycle's
// inputs to a file; started again with --resume it computes those cycles again, writing
// the records but nothing on the bus, and goes on at the next cycle (ats/README.md,
// "Restart").
#pragma once

#include "ifom/ats/ats_core.hpp"
#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/journal.hpp"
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
  // The records (CSV) always; on the bus, events and the log only when `publishing` (a
  // resumed ATS computes its journal's cycles again without).
  void publish(const OperationOrder &order, bool publishing);
  void publish(std::uint32_t step, const AtsStepOutput &out, bool publishing);
  // The forecasts that came since the last call (a resumed ATS: not those it had taken
  // before it died, which the durable reader gets again).
  std::vector<ifom::msg::PassengerFlowForecast> take_forecasts();
  // Waits for the OC's route answers the core needs at `step` and takes those that hold
  // by then; the exit status when they do not come.
  std::optional<int> take_route_answers(std::uint32_t step,
                                        std::vector<ifom::msg::RouteStatus> &answers);
  // One cycle of the core on these inputs, published when `publishing`.
  void run_cycle(std::uint32_t step, const std::vector<ifom::msg::VehicleState> &states,
                 const std::vector<ifom::msg::PassengerFlowForecast> &forecasts,
                 const std::vector<ifom::msg::RouteStatus> &answers, bool publishing);
  // --resume: computes the journal's cycles again; returns the step of the next cycle.
  std::uint32_t resume_from_journal();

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
  std::unique_ptr<dds::Journal> journal_;         // with --journal
  std::optional<config::InjectedFault> injected_; // the scenario's fault of the ATS (not resumed)
  // A resumed ATS: the forecasts of its journal (the durable reader brings the last ones
  // again) and the last step it took route answers at (the OC's writer replays its history).
  std::vector<ifom::msg::PassengerFlowForecast> replayed_forecasts_;
  std::optional<std::uint32_t> answers_through_;
};

} // namespace ifom::ats
