// The operation-level part of a run's report: the capacity the ATS offered against the
// forecast demand per direction over time, the vehicles in service and in formations,
// and every mode decision with its reason. Read from the ATS's records
// <run>/operation/capacity.csv and decisions.csv (ats/README.md); pure apart from the
// file reading and writing.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/csv.hpp"
#include "ifom/common/json.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ifom::report {

struct CapacityRow {
  double time_s{};
  std::string direction;            // up / down
  std::optional<double> kp;         // none: no forecast in force [-]
  double kc{};                      // [-]
  double kq{};                      // [-]
  int vehicles_in_service{};        // [-]
  int formations{};                 // [-]
  double capacity_pph{};            // offered [passengers/h]
  std::optional<double> demand_pph; // forecast [passengers/h]
};

struct DecisionRow {
  double time_s{};
  std::string direction;
  std::string decision;    // keep, add, withdraw, hold, no_forecast
  int vehicle_change{};    // [-]
  std::string carried_out; // vehicles actually added/withdrawn, "no", or empty (nothing to do)
  std::string reason;
};

// One operation order the ATS published (operation/orders.csv).
struct OrderRow {
  double effective_time_s{}; // [s]
  std::string vehicle_id;
  int revision{};
  std::string mode; // inactive, svom, ifom
  std::string formation_id;
  int position{};
  std::string vehicle_ahead_id;
  std::string destination;
};

// The orders of the run folder; empty when it has none (no supervision). Throws
// InputError naming the file and line on a malformed record.
std::vector<OrderRow> read_orders(const std::filesystem::path &run_dir);

// When a formation of the scenario stopped being one: the first effective time of an
// order that takes a member out of IFOM behind the member ahead of it (members front to
// back), with that member's id; none while it stays coupled (members joining behind its
// rear do not end it).
struct Decoupling {
  double time_s{};
  std::string vehicle_id;
};
std::optional<Decoupling> decoupled_at(const std::vector<OrderRow> &orders,
                                       const std::vector<std::string> &members);

// The place a vehicle's final stop is judged at, among the destinations of its orders
// and the scenario's `destination_station`: the one whose stopping point (a station's
// or a stabling point's; on a circuit in the lap nearest the front) lies nearest the
// final front, so that a unit in service that stands at a station its next order leads
// away from is judged where it stands. None if none of them is a known place.
struct JudgedStop {
  std::string destination;
  double stopping_point_m{}; // as the line file gives it [m]
  double near_front_m{};     // the same place as a running chainage near the final front [m]
};
std::optional<JudgedStop> judged_stop(const std::vector<OrderRow> &orders,
                                      const config::ScenarioVehicle &vehicle,
                                      const config::Line &line, double final_front_m);

struct OperationRecord {
  std::vector<CapacityRow> capacity;
  std::vector<DecisionRow> decisions;
};

// The ATS's records of the run folder; none if the run has none (no supervision).
// Throws InputError naming the file and line on a malformed record.
std::optional<OperationRecord> read_operation(const std::filesystem::path &run_dir);

// Per direction: the rows where Kp, Kc or the fleet changed (the first and last rows
// always), for the table of capacity against demand.
std::vector<CapacityRow> capacity_changes(const OperationRecord &record);

// Longest time a direction spent with |Kp - Kc| > Kq and the time of its end [s]
// (0 if never); a measure of how fast capacity followed demand.
struct Mismatch {
  std::string direction;
  double longest_s{};
  double total_s{};
};
std::vector<Mismatch> mismatches(const OperationRecord &record);

// The report's section (Markdown) and its JSON object.
std::string operation_markdown(const OperationRecord &record, const std::string &picture);
json::Json operation_json(const OperationRecord &record);

// The picture of capacity against demand: writes operation_<direction>.dat and
// capacity_demand.gp into plots_dir; returns the script's file name.
std::string write_operation_plot(const std::filesystem::path &plots_dir,
                                 const OperationRecord &record);

} // namespace ifom::report
