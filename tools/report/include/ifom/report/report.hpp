// The run report: the per-vehicle indices as table rows (index, result, limit,
// verdict, unit, in the style of the paper's Table 1), written as Markdown and as
// JSON. Both are built from the same rows with the same fixed precision, so two
// identical runs give byte-identical files.
#pragma once

#include "ifom/report/metrics.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ifom::report {

enum class LimitKind {
  none,             // reported for information
  at_most,          // pass if result <= limit
  at_least,         // pass if result >= limit
  magnitude_at_most // pass if |result| <= limit
};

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
};

Verdict judge(const IndexRow &row);

// The rows of one vehicle, in report order.
std::vector<IndexRow> index_rows(const VehicleMetrics &metrics);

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
  std::vector<VehicleMetrics> vehicles;
  std::vector<Picture> pictures;
  std::vector<std::string> notes;
};

std::string markdown_report(const RunReport &report);
std::string json_report(const RunReport &report);

} // namespace ifom::report
