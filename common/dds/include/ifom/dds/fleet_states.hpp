// Lock-step input of the whole fleet's states: waits until every vehicle's
// VehicleState of step k is in, or names the plants that did not deliver in time.
#pragma once

#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include "ifom/common/config.hpp"

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ifom::dds {

// The partition of a reader that follows no vehicle: no vehicle id is this (ids are
// validated by the scenario loader to be letters, digits, '-' and '_').
inline constexpr const char *kNoVehiclePartition = "ifom.none";

// The ids of the scenario's vehicles, in scenario order.
std::vector<std::string> vehicle_ids(const config::Scenario &scenario);

class FleetStates {
public:
  // Follows the vehicles in `vehicle_ids` only: the reader subscribes to their
  // partitions (the plants write each vehicle's state in the partition of its id,
  // Participant::create_writer), so it is not matched with the other plants at all.
  //
  // `observer` (the ATS without supervision parameters): nothing waits for it, so on
  // loaded cores it can fall behind the plants by more than the writers' history
  // (keep-last 1000 steps); a writer then drops a state the observer has not
  // acknowledged, and the observer sees
  // a later step of that vehicle instead. An observer's wait() then returns ready with
  // `states` empty for that step (skipped, logged) rather than waiting for a sample that
  // will never come; a vehicle in the lock-step (a plant's radar) never skips.
  //
  // `topic`: kTopicVehicleState (every step) or kTopicCycleState (the OC's cycle steps).
  FleetStates(Participant &participant, Signal &signal, std::vector<std::string> vehicle_ids,
              bool observer = false, const char *topic = kTopicVehicleState);

  // Waits for the states of `step` of the vehicles in `wanted` (all when empty).
  // ready: `states` holds them in the order of `wanted` (an observer: or is empty, the
  // step skipped); timeout: `missing` lists the
  // participants ("plant.<id>") that did not deliver.
  WaitResult wait(std::uint32_t step, std::chrono::duration<double> timeout,
                  std::vector<ifom::msg::VehicleState> &states, std::string &missing,
                  const std::vector<std::string> &wanted = {});

  // wait() for the vehicles in `wanted` (all when empty); on a timeout reports the fault
  // naming the plants that did not deliver (RunReporter::fail). Returns nullopt when
  // `states` holds the step, otherwise the exit status the node must end with.
  std::optional<int> wait_or_fail(std::uint32_t step, double timeout_s, RunReporter &reporter,
                                  std::vector<ifom::msg::VehicleState> &states,
                                  const std::vector<std::string> &wanted = {});

  const std::vector<std::string> &vehicle_ids() const { return vehicle_ids_; }

  // Follows `vehicle_ids` from now on (a radar whose set changes, docs/design.md "Radar
  // neighbours"): the reader's partitions become theirs (an empty list: the partition
  // kNoVehiclePartition, which no vehicle writes in); a vehicle it joins replays its
  // history (transient local) and the steps already waited for are dropped on arrival.
  // wait() with `wanted` empty then waits for all of them (none: ready at once).
  // Under DDS Security (participant.secure()) the partitions stay those the reader was
  // created with and only the vehicles taken change: in Fast DDS 2.9.1 a secure reader
  // whose partitions change at run time stopped getting a writer's samples it stayed
  // matched with (docs/design.md, "Security"); so create it with every vehicle it may
  // follow.
  void follow(std::vector<std::string> vehicle_ids);

  // How many states of vehicle `id` the reader received (valid samples, replays too).
  std::uint64_t received(const std::string &id) const;
  // For a fault message: how many writers the reader is matched with and how many states
  // of each followed vehicle it received, " (the reader is matched with ...)".
  std::string delivery_text() const;

private:
  Participant &participant_;
  Signal &signal_;
  std::vector<std::string> vehicle_ids_;
  std::set<std::string> wanted_; // under signal_'s mutex: other vehicles are dropped
  bool observer_;
  std::map<std::string, std::uint64_t> received_; // under signal_'s mutex, by vehicle
  std::uint32_t skipped_steps_{0};
  StepInbox<ifom::msg::VehicleState> inbox_;
  Reader<ifom::msg::VehicleStatePubSubType> reader_;
};

} // namespace ifom::dds
