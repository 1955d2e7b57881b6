#include "ifom/common/scenario_loader.hpp"

#include "ifom/common/csv.hpp"
#include "loader_common.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace ifom::config {

namespace fs = std::filesystem;
using detail::number_text;

// The columns of a speed-curve file (docs/configuration.md).
const std::vector<std::string_view> kSpeedCurveColumns{"time_s", "speed_mps"};

SpeedCurve load_speed_curve(const fs::path &csv_file) {
  const std::string file = detail::display(csv_file);
  std::error_code ec;
  if (!fs::is_regular_file(csv_file, ec)) {
    throw ConfigError(file, "", "cannot open file (missing or not a regular file)");
  }
  const auto trim = [](std::string s) {
    const auto not_space = [](unsigned char ch) { return !std::isspace(ch); };
    s.erase(s.begin(), std::find_if(s.begin(), s.end(), not_space));
    s.erase(std::find_if(s.rbegin(), s.rend(), not_space).base(), s.end());
    return s;
  };
  const auto parse = [&](const std::string &text, const std::string &field) {
    const std::string t = trim(text);
    double value{};
    const auto [end, err] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (t.empty() || err != std::errc{} || end != t.data() + t.size()) {
      throw ConfigError(file, field, "expected a number, got '" + t + "'");
    }
    if (!std::isfinite(value)) {
      throw ConfigError(file, field, "must be a finite number, got '" + t + "'");
    }
    return value;
  };

  std::vector<csv::Row> rows;
  try {
    rows = csv::read(csv_file, kSpeedCurveColumns);
  } catch (const csv::Error &error) {
    throw ConfigError(file, error.line() > 0 ? "line " + std::to_string(error.line()) : "",
                      error.message());
  }
  SpeedCurve curve;
  curve.source_file = file;
  for (const csv::Row &row : rows) {
    const std::string where = "line " + std::to_string(row.line);
    const double t = parse(row.fields[0], where + ", time_s");
    const double v = parse(row.fields[1], where + ", speed_mps");
    if (curve.time_s.empty() && t != 0.0) {
      throw ConfigError(file, where + ", time_s",
                        "the curve must start at time 0 (the departure), got " + number_text(t));
    }
    if (!curve.time_s.empty() && t <= curve.time_s.back()) {
      throw ConfigError(file, where + ", time_s",
                        "times must be strictly increasing: " + number_text(t) + " after " +
                            number_text(curve.time_s.back()));
    }
    if (v < 0.0) {
      throw ConfigError(file, where + ", speed_mps", "must be >= 0, got " + number_text(v));
    }
    curve.time_s.push_back(t);
    curve.speed_mps.push_back(v);
  }
  if (curve.time_s.size() < 2) {
    throw ConfigError(file, "",
                      "a speed curve needs at least two samples, got " +
                          std::to_string(curve.time_s.size()));
  }
  return curve;
}

} // namespace ifom::config
