// The DDS part of ifom_monitor: one extra participant on the run's domain whose readers
// feed a FleetView (fleet_view.hpp). It is no part of the lock-step: it writes nothing
// and no node waits for it. The states (ifom/vehicle/cycle_state), statuses and events
// are read best effort and volatile (no acknowledgment for a writer to wait for, no
// repair traffic; what was written before the monitor joined is not seen); the orders
// and the capacity reliable and transient local (the ones in force when it joins; their
// writers keep the last sample only, so a slow monitor never blocks them); docs/topics.md.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/monitor/fleet_view.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <cstddef>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace ifom::monitor {

class MonitorBus {
public:
  // Joins domain `domain_id` as participant "monitor" (QoS profiles from `qos_file`) and
  // follows the vehicles of `scenario`. Throws dds::DdsError.
  MonitorBus(const config::Scenario &scenario, int domain_id, const std::filesystem::path &qos_file,
             std::size_t event_lines);
  ~MonitorBus();
  MonitorBus(const MonitorBus &) = delete;
  MonitorBus &operator=(const MonitorBus &) = delete;

  // The view's answers, taken under the lock the readers' callbacks hold.
  std::string render();
  std::vector<std::string> unseen_vehicles();
  std::vector<std::string> missing();
  RunState run_state();
  std::vector<FleetRow> rows();
  std::vector<EventLine> latest_events();
  // True once participants of the run had been matched and all of them have left the
  // domain (their processes ended, whether or not they finished).
  bool run_left() const;

private:
  std::mutex mutex_;
  FleetView view_;
  dds::Participant participant_;
  dds::Reader<ifom::msg::VehicleStatePubSubType> states_;
  dds::Reader<ifom::msg::OperationCommandPubSubType> orders_;
  dds::Reader<ifom::msg::CapacityStatusPubSubType> capacity_;
  dds::Reader<ifom::msg::EventPubSubType> events_;
  dds::Reader<ifom::msg::SimStatusPubSubType> statuses_;
};

// The samples as the view's plain values.
VehicleReading from_msg(const ifom::msg::VehicleState &sample);
ats::OperationOrder from_msg(const ifom::msg::OperationCommand &sample);
ats::CapacityRecord from_msg(const ifom::msg::CapacityStatus &sample);
EventLine from_msg(const ifom::msg::Event &sample);
ParticipantStatus from_msg(const ifom::msg::SimStatus &sample);

} // namespace ifom::monitor
