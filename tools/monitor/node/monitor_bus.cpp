#include "monitor_bus.hpp"

#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/run_reporter.hpp"

namespace ifom::monitor {
namespace {

ats::Mode mode_of(ifom::msg::OperationMode mode) {
  switch (mode) {
  case ifom::msg::OPERATION_MODE_INACTIVE:
    return ats::Mode::inactive;
  case ifom::msg::OPERATION_MODE_SVOM:
    return ats::Mode::svom;
  case ifom::msg::OPERATION_MODE_IFOM:
    return ats::Mode::ifom;
  }
  return ats::Mode::inactive;
}

const char *kind_name(ifom::msg::EventKind kind) {
  switch (kind) {
  case ifom::msg::EVENT_KIND_LOG:
    return "log";
  case ifom::msg::EVENT_KIND_DEPARTURE:
    return "departure";
  case ifom::msg::EVENT_KIND_ARRIVAL:
    return "arrival";
  case ifom::msg::EVENT_KIND_MODE_DECISION:
    return "mode decision";
  case ifom::msg::EVENT_KIND_PROTECTION:
    return "protection";
  case ifom::msg::EVENT_KIND_FORECAST_REJECTED:
    return "forecast rejected";
  case ifom::msg::EVENT_KIND_PARTICIPANT_FAULT:
    return "participant fault";
  }
  return "log";
}

EventLine::Severity severity_of(ifom::msg::EventSeverity severity) {
  switch (severity) {
  case ifom::msg::EVENT_SEVERITY_INFO:
    return EventLine::Severity::info;
  case ifom::msg::EVENT_SEVERITY_WARNING:
    return EventLine::Severity::warning;
  case ifom::msg::EVENT_SEVERITY_FAULT:
    return EventLine::Severity::fault;
  }
  return EventLine::Severity::info;
}

ParticipantStatus::State state_of(ifom::msg::ParticipantState state) {
  switch (state) {
  case ifom::msg::PARTICIPANT_STATE_STARTING:
    return ParticipantStatus::State::starting;
  case ifom::msg::PARTICIPANT_STATE_RUNNING:
    return ParticipantStatus::State::running;
  case ifom::msg::PARTICIPANT_STATE_FINISHED:
    return ParticipantStatus::State::finished;
  case ifom::msg::PARTICIPANT_STATE_FAULT:
    return ParticipantStatus::State::fault;
  }
  return ParticipantStatus::State::starting;
}

} // namespace

VehicleReading from_msg(const ifom::msg::VehicleState &sample) {
  return {sample.vehicle_id().to_string(),
          sample.step(),
          sample.sim_time_s(),
          sample.track_id().to_string(),
          sample.position_m(),
          sample.speed_mps(),
          sample.mass_kg(),
          sample.lap()};
}

ats::OperationOrder from_msg(const ifom::msg::OperationCommand &sample) {
  ats::OperationOrder order;
  order.vehicle_id = sample.vehicle_id().to_string();
  order.revision = sample.revision();
  order.issued_step = sample.issued_step();
  order.effective_step = sample.effective_step();
  order.mode = mode_of(sample.mode());
  order.profile = sample.profile() == ifom::msg::DRIVING_PROFILE_SPEED_CURVE
                      ? config::DrivingProfile::speed_curve
                      : config::DrivingProfile::ato;
  order.formation_id = sample.formation_id().to_string();
  order.position_in_formation = sample.position_in_formation();
  order.formation_size = sample.formation_size();
  order.vehicle_ahead_id = sample.vehicle_ahead_id().to_string();
  order.formation_rear_id = sample.formation_rear_id().to_string();
  order.standstill_distance_m = sample.standstill_distance_m();
  order.time_gap_s = sample.time_gap_s();
  order.destination_station = sample.destination_station().to_string();
  order.departure_time_s = sample.departure_time_s();
  return order;
}

ats::CapacityRecord from_msg(const ifom::msg::CapacityStatus &sample) {
  ats::CapacityRecord record;
  record.direction =
      sample.direction() == ifom::msg::DIRECTION_UP ? ats::Direction::up : ats::Direction::down;
  record.time_s = sample.sim_time_s();
  if (sample.kp() >= 0.0) { // -1: no forecast in force (docs/topics.md)
    record.kp = sample.kp();
  }
  record.kc = sample.kc();
  record.kq = sample.kq();
  record.fleet.vehicles_in_service = sample.vehicles_in_service();
  record.fleet.formations = sample.formations();
  record.capacity_pph = sample.capacity_pax_per_h();
  return record;
}

EventLine from_msg(const ifom::msg::Event &sample) {
  return {sample.source().to_string(),    sample.sequence_number(), sample.sim_time_s(),
          severity_of(sample.severity()), kind_name(sample.kind()), sample.vehicle_id().to_string(),
          sample.text().to_string()};
}

ParticipantStatus from_msg(const ifom::msg::SimStatus &sample) {
  return {sample.participant().to_string(),
          state_of(sample.state()),
          sample.step(),
          sample.final_step(),
          sample.sim_time_s(),
          sample.detail().to_string()};
}

MonitorBus::MonitorBus(const config::Scenario &scenario, int domain_id,
                       const std::filesystem::path &qos_file, std::size_t event_lines)
    : view_(scenario, event_lines), participant_("monitor", domain_id, qos_file),
      // The plants write each vehicle's states in the partition of its id.
      states_(
          participant_, dds::kTopicCycleState, dds::QosKind::monitor_latest,
          [this](const ifom::msg::VehicleState &s) {
            std::lock_guard lock(mutex_);
            view_.on_state(from_msg(s));
          },
          dds::vehicle_ids(scenario)),
      // The ATS writes each vehicle's orders in the partition of its id, too.
      orders_(participant_, dds::kTopicOperationCommand, dds::QosKind::durable_state,
              [this](const ifom::msg::OperationCommand &s) {
                std::lock_guard lock(mutex_);
                view_.on_order(from_msg(s));
              },
              dds::vehicle_ids(scenario)),
      capacity_(participant_, dds::kTopicCapacity, dds::QosKind::durable_state,
                [this](const ifom::msg::CapacityStatus &s) {
                  std::lock_guard lock(mutex_);
                  view_.on_capacity(from_msg(s));
                }),
      events_(participant_, dds::kTopicEvents, dds::QosKind::monitor_event,
              [this](const ifom::msg::Event &s) {
                std::lock_guard lock(mutex_);
                view_.on_event(from_msg(s));
              }),
      statuses_(participant_, dds::kTopicSimStatus, dds::QosKind::monitor_latest,
                [this](const ifom::msg::SimStatus &s) {
                  std::lock_guard lock(mutex_);
                  view_.on_status(from_msg(s));
                }) {}

MonitorBus::~MonitorBus() {
  participant_.close(); // before the readers and the view their callbacks use go away
}

std::string MonitorBus::render() {
  std::lock_guard lock(mutex_);
  return view_.render();
}

std::vector<std::string> MonitorBus::unseen_vehicles() {
  std::lock_guard lock(mutex_);
  return view_.unseen_vehicles();
}

std::vector<std::string> MonitorBus::missing() {
  std::lock_guard lock(mutex_);
  return view_.missing();
}

RunState MonitorBus::run_state() {
  std::lock_guard lock(mutex_);
  return view_.run_state();
}

std::vector<FleetRow> MonitorBus::rows() {
  std::lock_guard lock(mutex_);
  return view_.rows();
}

std::vector<EventLine> MonitorBus::latest_events() {
  std::lock_guard lock(mutex_);
  return view_.latest_events();
}

bool MonitorBus::run_left() const {
  eprosima::fastdds::dds::SubscriptionMatchedStatus matched;
  statuses_.entity()->get_subscription_matched_status(matched);
  return matched.total_count > 0 && matched.current_count == 0;
}

} // namespace ifom::monitor
