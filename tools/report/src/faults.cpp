#include "ifom/report/faults.hpp"

#include "ifom/common/csv.hpp"
#include "ifom/common/vehicle_records.hpp"
#include "ifom/report/operation.hpp"
#include "ifom/report/report.hpp"
#include "records.hpp"

#include <algorithm>
#include <sstream>

namespace ifom::report {
namespace {

// The scenario's name of a fault's kind (docs/configuration.md, `faults[].kind`).
const char *kind_text(config::FaultKind kind) {
  switch (kind) {
  case config::FaultKind::crash:
    return "crash";
  case config::FaultKind::hang:
    return "hang";
  case config::FaultKind::stall:
    return "stall";
  }
  return "?";
}

namespace column = records::column;

// <run>/faults.csv as launch_scripts/run_scenario.sh writes it (record_fault).
const std::vector<std::string_view> kProcessFaultColumns{"process", "exit_status", "what",
                                                         "wall_time_s"};

// The first row at or after time_s (rows() when none).
std::size_t row_at(const TimeSeries &series, double time_s) {
  const auto &time = series.column(column::time);
  return static_cast<std::size_t>(std::lower_bound(time.begin(), time.end(), time_s) -
                                  time.begin());
}

VehicleAfterFault after_fault(const config::Scenario &scenario,
                              const std::vector<TimeSeries> &series, std::size_t v,
                              double fault_s) {
  VehicleAfterFault out;
  out.vehicle_id = scenario.vehicles[v].id;
  const TimeSeries &own = series[v];
  const auto &time = own.column(column::time);
  const auto &position = own.column(column::position);
  const auto &speed = own.column(column::speed);
  const auto &brake = own.column(column::emergency_brake);
  const std::size_t from = row_at(own, fault_s);
  if (from >= own.rows()) {
    return out;
  }
  out.speed_at_fault_mps = speed[from];
  out.front_at_end_m = position.back();
  for (std::size_t k = from; k < own.rows(); ++k) {
    if (brake[k] != 0.0) {
      out.emergency_brake_from_s = time[k];
      break;
    }
  }
  std::size_t standing = own.rows();
  while (standing > from && speed[standing - 1] <= 0.0) {
    --standing;
  }
  if (standing < own.rows()) {
    out.standing_from_s = time[standing];
  }
  // The vehicle ahead at the fault: the nearest front beyond the own one.
  std::optional<std::size_t> ahead;
  for (std::size_t w = 0; w < series.size(); ++w) {
    const std::size_t at = row_at(series[w], fault_s);
    if (w == v || at >= series[w].rows()) {
      continue;
    }
    const double front_m = series[w].column(column::position)[at];
    if (front_m > position[from] &&
        (!ahead ||
         front_m < series[*ahead].column(column::position)[row_at(series[*ahead], fault_s)])) {
      ahead = w;
    }
  }
  if (!ahead) {
    return out;
  }
  out.ahead_id = scenario.vehicles[*ahead].id;
  const double ahead_length_m = scenario.vehicles[*ahead].params.length_m;
  const TimeSeries &other = series[*ahead];
  const auto &other_time = other.column(column::time);
  const auto &other_position = other.column(column::position);
  for (std::size_t k = from, j = row_at(other, fault_s); k < own.rows() && j < other.rows(); ++k) {
    while (j < other.rows() && other_time[j] < time[k]) {
      ++j;
    }
    if (j == other.rows() || other_time[j] != time[k]) {
      continue; // the pair is judged at shared instants only
    }
    const double gap_m = other_position[j] - ahead_length_m - position[k];
    if (!out.smallest_gap_m || gap_m < *out.smallest_gap_m) {
      out.smallest_gap_m = gap_m;
      out.smallest_gap_time_s = time[k];
    }
  }
  return out;
}

std::string or_dash(const std::optional<double> &value, int decimals) {
  return value ? fixed(*value, decimals) : "-";
}

} // namespace

std::optional<FaultSection> read_fault_section(const std::filesystem::path &run_dir,
                                               const config::Scenario &scenario,
                                               const std::vector<TimeSeries> &series) {
  FaultSection section;
  section.injected = scenario.faults;
  section.l_safe_m = scenario.controller.safety_margin_m;
  const auto faults_csv = run_dir / "faults.csv";
  if (std::filesystem::exists(faults_csv)) {
    for (const auto &row : read_records(faults_csv, kProcessFaultColumns)) {
      section.processes.push_back(
          {row.fields[0],
           static_cast<int>(record_number(row.fields[1], faults_csv.string(), row.line)),
           row.fields[2], record_number(row.fields[3], faults_csv.string(), row.line)});
    }
  }
  for (const auto &vehicle : scenario.vehicles) {
    const auto file = run_dir / "vehicles" / (vehicle.id + std::string(records::kFailSafeSuffix));
    if (!std::filesystem::exists(file)) {
      continue;
    }
    for (const auto &row : read_records(file, records::kFailSafeColumns)) {
      section.fail_safe.push_back({row.fields[0], row.fields[1],
                                   record_number(row.fields[3], file.string(), row.line),
                                   record_number(row.fields[5], file.string(), row.line)});
    }
  }
  if (section.processes.empty() && section.fail_safe.empty()) {
    return std::nullopt;
  }
  // When in simulated time: the plants' records (where a VOBC's commands stopped); a
  // run without one (a fault no plant saw) has the scenario's injected time, if any.
  std::optional<double> first_s;
  for (const auto &f : section.fail_safe) {
    first_s = std::min(first_s.value_or(f.commands_lost_from_s), f.commands_lost_from_s);
  }
  if (!first_s && !section.injected.empty()) {
    first_s = section.injected.front().at_s;
  }
  section.fault_time_s = first_s.value_or(0.0);
  for (std::size_t v = 0; v < series.size(); ++v) {
    section.vehicles.push_back(after_fault(scenario, series, v, section.fault_time_s));
  }
  for (const OrderRow &order : read_orders(run_dir)) {
    if (order.effective_time_s >= section.fault_time_s) {
      section.ats_orders.push_back(order);
    }
  }
  return section;
}

std::string fault_markdown(const FaultSection &section) {
  std::ostringstream md;
  md << "## Faults\n\n";
  md << "Processes that died while the run went on (the launcher's `faults.csv`; "
        "docs/design.md, \"Faults\"):\n\n";
  md << "| process | exit status | what | wall time after the start [s] |\n|---|---|---|---|\n";
  for (const auto &p : section.processes) {
    md << "| " << p.process << " | " << p.exit_status << " | " << p.what << " | "
       << fixed(p.wall_time_s, 0) << " |\n";
  }
  md << "\n";
  for (const auto &f : section.injected) {
    md << "Injected by the scenario: " << f.process << " " << kind_text(f.kind)
       << " at t = " << fixed(f.at_s, kTimeDecimals) << " s (step " << f.step << ").\n";
  }
  for (const auto &f : section.fail_safe) {
    md << "Plant of " << f.vehicle_id << ": no command from " << f.failed_process
       << " from t = " << fixed(f.commands_lost_from_s, kTimeDecimals)
       << " s, the last command held, its own emergency brake from t = "
       << fixed(f.emergency_brake_from_s, kTimeDecimals) << " s (command_deadline_s).\n";
  }
  md << "\nAfter the first fault (t = " << fixed(section.fault_time_s, kTimeDecimals)
     << " s), L_safe = " << fixed(section.l_safe_m, kLengthDecimals) << " m:\n\n";
  md << "| vehicle | speed at the fault [m/s] | emergency brake from [s] | standing from [s] | "
        "front at the end [m] | vehicle ahead | smallest gap to it [m] | at [s] | gap >= "
        "L_safe |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto &v : section.vehicles) {
    md << "| " << v.vehicle_id << " | " << fixed(v.speed_at_fault_mps, kSpeedDecimals) << " | "
       << or_dash(v.emergency_brake_from_s, kTimeDecimals) << " | "
       << or_dash(v.standing_from_s, kTimeDecimals) << " | "
       << fixed(v.front_at_end_m, kLengthDecimals) << " | "
       << (v.ahead_id.empty() ? "-" : v.ahead_id) << " | "
       << or_dash(v.smallest_gap_m, kLengthDecimals) << " | "
       << or_dash(v.smallest_gap_time_s, kTimeDecimals) << " | "
       << (v.smallest_gap_m ? (*v.smallest_gap_m >= section.l_safe_m ? "yes" : "**no**") : "-")
       << " |\n";
  }
  md << "\nWhat the ATS ordered from the fault on (`operation/orders.csv`; a failed vehicle "
        "leaves service, its formation is cut at it):";
  if (section.ats_orders.empty()) {
    md << " nothing.\n";
  } else {
    md << "\n\n| effective from [s] | vehicle | revision | mode | formation | place | vehicle "
          "ahead | destination |\n|---|---|---|---|---|---|---|---|\n";
    for (const OrderRow &o : section.ats_orders) {
      md << "| " << fixed(o.effective_time_s, kTimeDecimals) << " | " << o.vehicle_id << " | "
         << o.revision << " | " << o.mode << " | "
         << (o.formation_id.empty() ? "-" : o.formation_id) << " | " << o.position << " | "
         << (o.vehicle_ahead_id.empty() ? "-" : o.vehicle_ahead_id) << " | " << o.destination
         << " |\n";
    }
  }
  md << "\nTable 1 of a formation with a failed member covers the time before the fault "
        "(as after a split).\n\n";
  return md.str();
}

json::Json fault_json(const FaultSection &section) {
  json::Json out;
  out["processes"] = json::Json::array();
  for (const auto &p : section.processes) {
    out["processes"].push_back({{"process", p.process},
                                {"exit_status", p.exit_status},
                                {"what", p.what},
                                {"wall_time_s", json::fixed(p.wall_time_s, 0)}});
  }
  out["injected"] = json::Json::array();
  for (const auto &f : section.injected) {
    out["injected"].push_back({{"process", f.process},
                               {"kind", kind_text(f.kind)},
                               {"at_s", json::fixed(f.at_s, kTimeDecimals)}});
  }
  out["fail_safe"] = json::Json::array();
  for (const auto &f : section.fail_safe) {
    out["fail_safe"].push_back(
        {{"vehicle_id", f.vehicle_id},
         {"failed_process", f.failed_process},
         {"commands_lost_from_s", json::fixed(f.commands_lost_from_s, kTimeDecimals)},
         {"emergency_brake_from_s", json::fixed(f.emergency_brake_from_s, kTimeDecimals)}});
  }
  out["fault_time_s"] = json::fixed(section.fault_time_s, kTimeDecimals);
  out["ats_orders"] = json::Json::array();
  for (const OrderRow &o : section.ats_orders) {
    out["ats_orders"].push_back(
        {{"effective_time_s", json::fixed(o.effective_time_s, kTimeDecimals)},
         {"vehicle_id", o.vehicle_id},
         {"revision", o.revision},
         {"mode", o.mode},
         {"formation_id", o.formation_id},
         {"position", o.position},
         {"vehicle_ahead_id", o.vehicle_ahead_id},
         {"destination", o.destination}});
  }
  out["l_safe_m"] = json::fixed(section.l_safe_m, kLengthDecimals);
  out["vehicles"] = json::Json::array();
  for (const auto &v : section.vehicles) {
    out["vehicles"].push_back(
        {{"vehicle_id", v.vehicle_id},
         {"speed_at_fault_mps", json::fixed(v.speed_at_fault_mps, kSpeedDecimals)},
         {"emergency_brake_from_s", json::fixed(v.emergency_brake_from_s, kTimeDecimals)},
         {"standing_from_s", json::fixed(v.standing_from_s, kTimeDecimals)},
         {"front_at_end_m", json::fixed(v.front_at_end_m, kLengthDecimals)},
         {"ahead_id", v.ahead_id},
         {"smallest_gap_m", json::fixed(v.smallest_gap_m, kLengthDecimals)},
         {"smallest_gap_time_s", json::fixed(v.smallest_gap_time_s, kTimeDecimals)}});
  }
  return out;
}

} // namespace ifom::report
