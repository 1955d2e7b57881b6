// The run report: the evaluation index system of the paper's Table 1 (formation
// pairs first, then per vehicle) and the per-vehicle indices, as table rows (index,
// result, limit, verdict, unit), written as Markdown and as JSON. Both are built
// from the same rows with the same fixed precision, so two identical runs give
// byte-identical files.
#pragma once

#include "ifom/common/json.hpp"
#include "ifom/report/formation.hpp"
#include "ifom/report/metrics.hpp"

#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace ifom::report {

inline constexpr double kJoulesPerKilowattHour = 3.6e6;
inline constexpr double kMetresPerKilometre = 1000.0;

// Decimals by kind of quantity, in report.md and report.json.
inline constexpr int kTimeDecimals = 3;
inline constexpr int kLengthDecimals = 3;
inline constexpr int kSpeedDecimals = 3;
inline constexpr int kAccelerationDecimals = 3;
inline constexpr int kJerkDecimals = 3;
inline constexpr int kEnergyDecimals = 4;
inline constexpr int kRatioDecimals = 4;
inline constexpr int kCountDecimals = 0;
inline constexpr int kSettingDecimals = 3;

enum class LimitKind {
  none,              // reported for information
  at_most,           // pass if result <= limit
  at_least,          // pass if result >= limit
  magnitude_at_most, // pass if |result| <= limit
  less_than,         // pass if result < limit (the paper's strict bounds, Eq. 3)
  greater_than       // pass if result > limit (Eq. 5-6, Eq. 10)
};

// Overturning coefficient limit of the paper (Section 3.3, Eq. 11) [-].
inline constexpr double kOverturningLimit = 0.8;

enum class Verdict { info, pass, fail, not_available };

struct IndexRow {
  std::string key;              // JSON key, snake_case
  std::string name;             // Markdown name
  std::optional<double> result; // none: could not be computed (see missing_text)
  std::string missing_text;     // e.g. "not reached"
  LimitKind limit_kind{LimitKind::none};
  double limit{};
  std::string unit;
  int decimals{};
  std::optional<double> at_time_s;     // where the result is reached [s]
  std::optional<double> at_position_m; // [m]
  std::string phase;                   // formation phase there (Table 1 rows), or empty
};

Verdict judge(const IndexRow &row);

// The rows of one vehicle, in report order.
std::vector<IndexRow> index_rows(const VehicleMetrics &metrics);

struct RunReport;
// The rows of Table 1: per pair K_vijmax+ and K_vijmax- (Eq. 2-6), then per pair the
// smallest D_v - D_vmin (Eq. 9-10), D_v min and max, then per vehicle the overturning
// coefficient (not computed), J (Eq. 12) and the Eq. 26 bounds, then per pair t_k
// (Eq. 25), max |e_ij| and the string-stability ratio. Vehicles are numbered by their
// place in the formation (1 = leader), counting on over the formations in order (the
// second's leader follows the first's last member), or in scenario order when there
// is none.
std::vector<IndexRow> table1_rows(const RunReport &report);

// One index as a JSON object (without its key); Table 1 rows also carry the phase.
json::Json json_index(const IndexRow &row, bool with_phase);
// Rows as a Markdown table: index, result, limit, pass/fail, unit, where.
void markdown_table(std::ostringstream &md, const std::vector<IndexRow> &rows);

// Fixed-point text with `decimals` digits; never "-0.000".
std::string fixed(double value, int decimals);

struct Picture {
  std::string file; // relative to the run folder, e.g. "plots/speed_time.png"
  std::string title;
};

struct RunReport {
  std::string scenario_name;
  std::string scenario_description;
  std::string run_status;
  double period_s{};
  double jerk_window_s{};
  std::vector<VehicleMetrics> vehicles;     // scenario order
  std::vector<FormationMetrics> formations; // each front to back; empty: no formation
  std::string formation_source;             // where they came from: "--formation", "scenario"
  std::vector<Picture> pictures;
  std::vector<std::string> notes;
  // The operation section (operation.hpp), Markdown and its JSON object; empty (null)
  // when the run has no ATS records (no supervision).
  std::string operation_markdown;
  json::Json operation_json;
  // The service section (service.hpp), likewise; empty (null) when the run has no
  // service.
  std::string service_markdown;
  json::Json service_json;
  // The fault section (faults.hpp), Markdown and JSON; empty (null) without a fault.
  std::string fault_markdown;
  json::Json fault_json;
};

std::string markdown_report(const RunReport &report);
std::string json_report(const RunReport &report);

} // namespace ifom::report
