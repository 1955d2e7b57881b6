// The report's fault section (docs/design.md, "Faults"): the processes that died while
// the run went on (<run>/faults.csv, the launcher's), the plants' fail-safe records
// (<run>/vehicles/<id>.fail_safe.csv) and what every vehicle did after the first fault:
// its speed then, when it braked and stood, and its smallest gap to the vehicle ahead
// against L_safe; and the ATS's orders from the fault on (operation/orders.csv: a failed
// vehicle out of service, its formation cut).
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/json.hpp"
#include "ifom/report/operation.hpp"
#include "ifom/report/time_series.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ifom::report {

struct ProcessFaultRow { // one line of faults.csv
  std::string process;
  int exit_status{};
  std::string what;     // the launcher's reading of the status
  double wall_time_s{}; // after the launcher's start [s]
};

struct FailSafeRow { // one plant's <id>.fail_safe.csv
  std::string vehicle_id;
  std::string failed_process;
  double commands_lost_from_s{};   // first step without a command [s]
  double emergency_brake_from_s{}; // its own emergency brake from [s]
};

struct VehicleAfterFault {
  std::string vehicle_id;
  double speed_at_fault_mps{};
  std::optional<double>
      emergency_brake_from_s; // first step with the emergency brake at or after the fault
  std::optional<double> standing_from_s; // from then on at 0 m/s to the end
  double front_at_end_m{};               // running chainage [m]
  std::string ahead_id;                  // the vehicle ahead at the fault; empty: none
  std::optional<double> smallest_gap_m;  // to it, at or after the fault [m]
  std::optional<double> smallest_gap_time_s;
};

struct FaultSection {
  std::vector<ProcessFaultRow> processes;
  std::vector<config::InjectedFault> injected; // the scenario's
  std::vector<FailSafeRow> fail_safe;
  double fault_time_s{};                   // the first fault in simulated time [s]
  double l_safe_m{};                       // the scenario controller's safety_margin_m [m]
  std::vector<VehicleAfterFault> vehicles; // scenario order
  std::vector<OrderRow> ats_orders;        // effective at or after the fault, in order
};

// None when the run had no fault (no faults.csv, no fail-safe record). `series`: the
// vehicles' records in scenario order with running positions. Throws InputError for a
// malformed file.
std::optional<FaultSection> read_fault_section(const std::filesystem::path &run_dir,
                                               const config::Scenario &scenario,
                                               const std::vector<TimeSeries> &series);

std::string fault_markdown(const FaultSection &section);
json::Json fault_json(const FaultSection &section);

} // namespace ifom::report
