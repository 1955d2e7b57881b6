// The operator's view of a live run (ifom_monitor): what the latest samples of the bus
// say about the fleet, the capacity per direction, the latest events and whether the
// run has ended, rendered as a text table. Pure: plain values in, text out, no DDS
// (the DDS part, monitor_bus.hpp, converts the samples).
#pragma once

#include "ifom/ats/capacity_planner.hpp"
#include "ifom/ats/supervision.hpp"
#include "ifom/common/config.hpp"
#include "ifom/common/line_geometry.hpp"

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ifom::monitor {

// One vehicle's state (ifom/vehicle/cycle_state, VehicleState).
struct VehicleReading {
  std::string vehicle_id;
  std::uint32_t step{}; // [-]
  double sim_time_s{};  // [s]
  std::string track_id; // the track the front is on
  double position_m{};  // front chainage on track_id [m]
  double speed_mps{};   // [m/s]
  double mass_kg{};     // empty mass + load [kg]
  std::uint32_t lap{};  // laps of a circuit completed (VehicleState.lap) [-]
};

// One event (ifom/events, Event).
struct EventLine {
  enum class Severity { info, warning, fault };
  std::string source;       // participant that raised it
  std::uint32_t sequence{}; // per source, from 1 [-]
  double sim_time_s{};      // [s]
  Severity severity{Severity::info};
  std::string kind;       // "departure", "arrival", "mode decision", ...
  std::string vehicle_id; // empty when not about one vehicle
  std::string text;
};

// One participant's status (ifom/sim/status, SimStatus).
struct ParticipantStatus {
  enum class State { starting, running, finished, fault };
  std::string participant; // "plant.V1", "vobc.V1", "ats", "oc"
  State state{State::starting};
  std::uint32_t step{};       // last step completed [-]
  std::uint32_t final_step{}; // [-]
  double sim_time_s{};        // [s]
  std::string detail;         // the fault, when state is fault
};

// One row of the fleet table; "-" where nothing is known yet.
struct FleetRow {
  std::string vehicle_id;
  std::string mode;                 // "INACTIVE", "SVOM", "IFOM", "-" before the first order
  std::string formation;            // "F1 2/3" (formation, place from the front / size), "-" alone
  std::string destination;          // station id of the order's destination, "-" none
  std::string track;                // track id, on a two-track line's main track with its piece
  std::optional<double> position_m; // front chainage [m]
  std::string station;              // the station whose platform the front stands at, "-"
  std::optional<double> speed_mps;  // [m/s]
  std::optional<double> load_kg;    // mass_kg minus the vehicle's empty mass [kg]
  std::string lap;                  // laps completed, "-" before the first state
  std::optional<double> sim_time_s; // of the state shown [s]
};

// How the run stands, from the participants' statuses.
struct RunState {
  enum class Kind { running, finished, fault };
  Kind kind{Kind::running};
  std::string detail; // fault: "<participant>: <detail>"
};

class FleetView {
public:
  // `scenario`: the run's (its vehicles, their empty masses, the line's stations); kept
  // by reference, it must outlive the view.
  // `event_lines`: how many of the latest events render() shows.
  explicit FleetView(const config::Scenario &scenario, std::size_t event_lines = 8);

  // The latest sample of each kind is kept; an older one (a lower step, revision,
  // time) than the one held is ignored. Samples of vehicles not in the scenario and
  // the ATS's marker instance "*" are ignored.
  void on_state(const VehicleReading &reading);
  void on_order(const ats::OperationOrder &order);
  void on_capacity(const ats::CapacityRecord &record);
  void on_event(const EventLine &event);
  void on_status(const ParticipantStatus &status);

  // The scenario's vehicles no state has come from yet, in scenario order.
  std::vector<std::string> unseen_vehicles() const;
  // What a complete snapshot still lacks, in scenario order: "<id> state" and "<id> order"
  // per vehicle, and with supervision "capacity" (the ATS's first judgment). Empty when
  // every row and the capacity table can be filled.
  std::vector<std::string> missing() const;
  // Finished when every participant of the run (oc, ats, plant.<id> and vobc.<id> of
  // each vehicle) reported FINISHED; fault as soon as one reported FAULT.
  RunState run_state() const;

  // The table, in scenario order.
  std::vector<FleetRow> rows() const;
  // The latest events, oldest first (by simulated time, then source and sequence).
  const std::vector<EventLine> &latest_events() const { return events_; }
  // The snapshot as text: a header (run, simulated time, participants finished), the
  // fleet table, Kp/Kc per direction and the latest events.
  std::string render() const;

private:
  const config::Scenario &scenario_;
  LineGeometry geometry_;
  std::size_t event_lines_;
  std::map<std::string, VehicleReading> states_;           // by vehicle id
  std::map<std::string, ats::OperationOrder> orders_;      // by vehicle id
  std::map<ats::Direction, ats::CapacityRecord> capacity_; // by direction
  std::vector<EventLine> events_;                          // the latest, sorted
  std::map<std::string, ParticipantStatus> statuses_;      // by participant
};

// The participants of a run of `scenario`: "oc", "ats", then "plant.<id>" and
// "vobc.<id>" of every vehicle (the names the launcher gives them).
std::vector<std::string> run_participants(const config::Scenario &scenario);

} // namespace ifom::monitor
