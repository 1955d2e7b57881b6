// The ATS node: owns the supervision core, publishes operation commands, follows the
// fleet's states in lock-step and publishes departures and arrivals as events. It takes
// the operators' passenger-flow forecasts (ifom/ats/forecast), validates each one at the
// next step and reports it as an event: accepted, or refused with the reason (the last
// good one stays in force). Mode decisions from them are not made yet.
#pragma once

#include "ifom/ats/mode_decision.hpp"
#include "ifom/ats/supervision.hpp"
#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/node_options.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <mutex>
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
};

} // namespace ifom::ats
