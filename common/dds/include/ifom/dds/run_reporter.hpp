// Participant status (ifom/sim/status) and events (ifom/events) of one node.
#pragma once

#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/participant.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <cstdint>
#include <optional>
#include <string>

namespace ifom::dds {

inline constexpr const char *kTopicSimStatus = "ifom/sim/status";
inline constexpr const char *kTopicEvents = "ifom/events";
inline constexpr const char *kTopicVehicleState = "ifom/vehicle/state";
// The same VehicleState, written by a plant only at the steps of the OC's cycle grid
// (0, N, 2N, ...: line.interlocking_cycle_s): what the wayside (the OC and the ATS)
// reads, so that they are off the every-step delivery path (docs/design.md, "Time").
inline constexpr const char *kTopicCycleState = "ifom/vehicle/cycle_state";
inline constexpr const char *kTopicSensors = "ifom/vehicle/sensors";
inline constexpr const char *kTopicCommand = "ifom/vehicle/command";
inline constexpr const char *kTopicV2V = "ifom/vehicle/v2v";
inline constexpr const char *kTopicMultibody = "ifom/vehicle/multibody";
inline constexpr const char *kTopicOperationCommand = "ifom/ats/operation_command";
// The instance of ifom/ats/operation_command that is no vehicle's command: the ATS's
// marker "every order of the judgment at issued_step has been written" (docs/design.md).
inline constexpr const char *kOrdersCompleteId = "*";
// The instance "*" of ifom/ats/route_request (route_id), ifom/oc/switch_state (switch_id),
// ifom/oc/route_status (route_id) and ifom/oc/movement_authority (vehicle_id): the
// writer's marker "every sample of the cycle at `step` (request_step) is written"
// (docs/design.md, "Time").
inline constexpr const char *kCycleCompleteId = "*";
inline constexpr const char *kTopicForecast = "ifom/ats/forecast";
inline constexpr const char *kTopicCapacity = "ifom/ats/capacity";
inline constexpr const char *kTopicRouteRequest = "ifom/ats/route_request";
inline constexpr const char *kTopicRouteStatus = "ifom/oc/route_status";
inline constexpr const char *kTopicSwitchState = "ifom/oc/switch_state";
inline constexpr const char *kTopicSectionState = "ifom/oc/section_state";
inline constexpr const char *kTopicMovementAuthority = "ifom/oc/movement_authority";
inline constexpr const char *kTopicRadarNeighbours = "ifom/oc/radar_neighbours";

class RunReporter {
public:
  RunReporter(Participant &participant, double period_s, std::uint32_t final_step);

  // Status once per simulated second while running (and always for step 0 and the end).
  void running(std::uint32_t step);
  // Status FINISHED; logs the lock-step samples the process's readers received
  // (step_samples_received()) as one info line "deliveries: <samples> samples received
  // in <steps> steps (<per_step> per step)", with steps = `step`.
  void finished(std::uint32_t step);
  // Reports a fault: status FAULT with `detail` and a fault event naming it.
  void fault(std::uint32_t step, const std::string &detail);
  // Logs the fault, reports it, waits for the report to be acknowledged and returns
  // the exit status of a fault (the common end of a node that lost an input).
  int fail(std::uint32_t step, const std::string &detail);
  // The end of a lock-step wait: nullopt when `result` is ready; a stop request: logged,
  // exit_interrupted; a timeout: fail(step, detail).
  std::optional<int> settle(WaitResult result, std::uint32_t step, const std::string &detail);
  void event(ifom::msg::EventKind kind, ifom::msg::EventSeverity severity, std::uint32_t step,
             const std::string &vehicle_id, const std::string &text);
  // Waits for readers to acknowledge status and events (call before exiting).
  void flush();

private:
  void publish_status(ifom::msg::ParticipantState state, std::uint32_t step,
                      const std::string &detail);

  Participant &participant_;
  double period_s_;
  std::uint32_t final_step_;
  std::uint32_t steps_per_status_;
  std::uint32_t event_sequence_{0};
  Writer<ifom::msg::SimStatusPubSubType> status_writer_;
  Writer<ifom::msg::EventPubSubType> event_writer_;
};

} // namespace ifom::dds
