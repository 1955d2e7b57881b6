#include "ifom/report/report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace ifom::report {

namespace {

constexpr double kJoulesPerKilowattHour = 3.6e6;
constexpr double kMetresPerKilometre = 1000.0;

// Decimals by kind of quantity.
constexpr int kTimeDecimals = 3;
constexpr int kLengthDecimals = 3;
constexpr int kSpeedDecimals = 3;
constexpr int kAccelerationDecimals = 3;
constexpr int kJerkDecimals = 3;
constexpr int kEnergyDecimals = 4;
constexpr int kRatioDecimals = 4;
constexpr int kCountDecimals = 0;
constexpr int kSettingDecimals = 3;

const char *verdict_text(Verdict v) {
  switch (v) {
  case Verdict::pass:
    return "pass";
  case Verdict::fail:
    return "FAIL";
  case Verdict::not_available:
    return "n/a";
  case Verdict::info:
    break;
  }
  return "-";
}

std::string limit_text(const IndexRow &row) {
  const std::string value = fixed(row.limit, row.decimals);
  switch (row.limit_kind) {
  case LimitKind::at_most:
    return "<= " + value;
  case LimitKind::at_least:
    return ">= " + value;
  case LimitKind::magnitude_at_most:
    return "+/- " + value;
  case LimitKind::none:
    break;
  }
  return "-";
}

std::string where_text(const IndexRow &row) {
  std::string out;
  if (row.at_time_s) {
    out += "t = " + fixed(*row.at_time_s, kTimeDecimals) + " s";
  }
  if (row.at_position_m) {
    out += (out.empty() ? "" : ", ") + std::string("x = ") +
           fixed(*row.at_position_m, kLengthDecimals) + " m";
  }
  return out;
}

std::string json_string(const std::string &text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
    case '"':
      out += "\\\"";
      break;
    case '\\':
      out += "\\\\";
      break;
    case '\n':
      out += "\\n";
      break;
    case '\t':
      out += "\\t";
      break;
    default:
      if (static_cast<unsigned char>(c) < 0x20) {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
        out += escaped;
      } else {
        out += c;
      }
    }
  }
  return out + "\"";
}

std::string json_number(const std::optional<double> &value, int decimals) {
  return value ? fixed(*value, decimals) : "null";
}

std::string markdown_cell(const std::string &text) {
  std::string out;
  for (const char c : text) {
    out += (c == '|') ? std::string("\\|") : std::string(1, c);
  }
  return out;
}

IndexRow row(std::string key, std::string name, std::optional<double> result, LimitKind kind,
             double limit, std::string unit, int decimals) {
  IndexRow r;
  r.key = std::move(key);
  r.name = std::move(name);
  r.result = result;
  r.limit_kind = kind;
  r.limit = limit;
  r.unit = std::move(unit);
  r.decimals = decimals;
  return r;
}

} // namespace

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string out = text;
  if (out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos) {
    out.erase(0, 1);
  }
  return out;
}

Verdict judge(const IndexRow &row) {
  if (row.limit_kind == LimitKind::none) {
    return Verdict::info;
  }
  if (!row.result) {
    return Verdict::not_available;
  }
  const double value = *row.result;
  switch (row.limit_kind) {
  case LimitKind::at_most:
    return value <= row.limit ? Verdict::pass : Verdict::fail;
  case LimitKind::at_least:
    return value >= row.limit ? Verdict::pass : Verdict::fail;
  case LimitKind::magnitude_at_most:
    return std::abs(value) <= row.limit ? Verdict::pass : Verdict::fail;
  case LimitKind::none:
    break;
  }
  return Verdict::info;
}

std::vector<IndexRow> index_rows(const VehicleMetrics &m) {
  std::vector<IndexRow> rows;
  const auto add = [&rows](IndexRow r, std::string missing = {}) -> IndexRow & {
    r.missing_text = std::move(missing);
    rows.push_back(std::move(r));
    return rows.back();
  };
  add(row("departure_time", "departure time (first v > 0.01 m/s)", m.departure_time_s,
          LimitKind::none, 0.0, "s", kTimeDecimals),
      "never departed");
  add(row("arrival_time", "arrival time (stopped for good)", m.arrival_time_s, LimitKind::none, 0.0,
          "s", kTimeDecimals),
      "not reached");
  add(row("travel_time", "travel time", m.travel_time_s, LimitKind::none, 0.0, "s", kTimeDecimals),
      "not reached");
  add(row("final_position", "final front position", m.final_position_m, LimitKind::none, 0.0, "m",
          kLengthDecimals));
  add(row("stopping_error",
          "stopping error at " + m.destination_station + " (" +
              fixed(m.stopping_point_m, kLengthDecimals) + " m), + = overrun",
          m.stopping_error_m, LimitKind::magnitude_at_most, kStoppingAccuracy_m, "m",
          kLengthDecimals),
      "did not stop for good");
  auto &fastest = add(row("max_speed", "maximum speed (design speed as limit)", m.max_speed_mps,
                          LimitKind::at_most, m.design_speed_mps, "m/s", kSpeedDecimals));
  fastest.at_time_s = m.max_speed_time_s;
  fastest.at_position_m = m.max_speed_position_m;
  auto &margin = add(row("min_speed_margin",
                         "smallest margin to the permitted speed over the length (at v = " +
                             fixed(m.min_margin_speed_mps, kSpeedDecimals) + ", limit = " +
                             fixed(m.min_margin_permitted_mps, kSpeedDecimals) + " m/s)",
                         m.min_speed_margin_mps, LimitKind::at_least, 0.0, "m/s", kSpeedDecimals));
  margin.at_time_s = m.min_margin_time_s;
  margin.at_position_m = m.min_margin_position_m;
  add(row("max_overspeed", "maximum overspeed", std::max(0.0, -m.min_speed_margin_mps),
          LimitKind::at_most, 0.0, "m/s", kSpeedDecimals));
  auto &accel =
      add(row("max_acceleration", "maximum acceleration (a_tmax, Eq. 26)", m.max_acceleration_mps2,
              LimitKind::at_most, m.comfort_acceleration_mps2, "m/s^2", kAccelerationDecimals));
  accel.at_time_s = m.max_acceleration_time_s;
  auto &decel =
      add(row("max_deceleration", "maximum deceleration (a_bmax, Eq. 26)", m.max_deceleration_mps2,
              LimitKind::at_most, m.comfort_deceleration_mps2, "m/s^2", kAccelerationDecimals));
  decel.at_time_s = m.max_deceleration_time_s;
  auto &jerk = add(row("max_jerk",
                       "J: maximum |da/dt| (moving average " +
                           fixed(m.jerk_window_s, kSettingDecimals) + " s, Eq. 12)",
                       m.jerk.max_abs_mps3, LimitKind::at_most, kComfortJerkLimit_mps3, "m/s^3",
                       kJerkDecimals));
  jerk.at_time_s = m.jerk.time_of_max_s;
  add(row("jerk_integral", "integral of |da/dt| dt (Eq. 12 as written)", m.jerk.integral_abs_mps2,
          LimitKind::none, 0.0, "m/s^2", kJerkDecimals));
  add(row("emergency_brake_count", "emergency brake applications",
          static_cast<double>(m.emergency.count), LimitKind::at_most, 0.0, "-", kCountDecimals));
  add(row("emergency_brake_first_time", "first emergency brake application",
          m.emergency.first_time_s, LimitKind::none, 0.0, "s", kTimeDecimals),
      "none");
  add(row("battery_energy_drawn", "net energy drawn from the battery",
          m.energy.battery_drawn_J / kJoulesPerKilowattHour, LimitKind::none, 0.0, "kWh",
          kEnergyDecimals));
  add(row("regenerated_energy", "energy regenerated by the electric brake",
          m.energy.regenerated_J / kJoulesPerKilowattHour, LimitKind::none, 0.0, "kWh",
          kEnergyDecimals));
  add(row("traction_energy", "traction energy at the wheel",
          m.energy.traction_J / kJoulesPerKilowattHour, LimitKind::none, 0.0, "kWh",
          kEnergyDecimals));
  std::optional<double> per_km;
  if (m.energy.battery_drawn_J_per_m) {
    per_km = *m.energy.battery_drawn_J_per_m * kMetresPerKilometre / kJoulesPerKilowattHour;
  }
  add(row("battery_energy_per_km",
          "net battery energy per km (over " + fixed(m.energy.distance_m, kLengthDecimals) + " m)",
          per_km, LimitKind::none, 0.0, "kWh/km", kEnergyDecimals),
      "did not move");
  add(row("battery_soc_end",
          "battery SOC at the end (start " + fixed(m.energy.soc_start, kRatioDecimals) + ")",
          m.energy.soc_end, LimitKind::none, 0.0, "-", kRatioDecimals));
  return rows;
}

std::string markdown_report(const RunReport &report) {
  std::ostringstream md;
  md << "# Run report: " << report.scenario_name << "\n\n";
  if (!report.scenario_description.empty()) {
    md << report.scenario_description << "\n\n";
  }
  md << "- run status: " << report.run_status << "\n";
  md << "- control period: " << fixed(report.period_s, kSettingDecimals) << " s\n";
  md << "- vehicles: " << report.vehicles.size() << "\n";
  md << "- every index is computed from the recorded vehicles/<ID>.csv and the scenario "
        "only (tools/report/README.md)\n\n";
  for (const auto &m : report.vehicles) {
    md << "## Vehicle " << m.vehicle_id << "\n\n";
    md << m.rows << " recorded steps over " << fixed(m.duration_s, kTimeDecimals) << " s.\n\n";
    md << "| evaluation index | result | limit | pass/fail | unit | where |\n";
    md << "|---|---:|---:|---|---|---|\n";
    for (const auto &r : index_rows(m)) {
      md << "| " << markdown_cell(r.name) << " | "
         << (r.result ? fixed(*r.result, r.decimals) : markdown_cell(r.missing_text)) << " | "
         << limit_text(r) << " | " << verdict_text(judge(r)) << " | " << r.unit << " | "
         << where_text(r) << " |\n";
    }
    md << "\n";
  }
  if (!report.pictures.empty()) {
    md << "## Pictures\n\n";
    for (const auto &p : report.pictures) {
      md << "### " << p.title << "\n\n![" << p.title << "](" << p.file << ")\n\n";
    }
  }
  md << "## Notes\n\n";
  for (const auto &note : report.notes) {
    md << "- " << note << "\n";
  }
  return md.str();
}

std::string json_report(const RunReport &report) {
  std::ostringstream js;
  js << "{\n";
  js << "  \"scenario\": {\n";
  js << "    \"name\": " << json_string(report.scenario_name) << ",\n";
  js << "    \"description\": " << json_string(report.scenario_description) << "\n";
  js << "  },\n";
  js << "  \"run_status\": " << json_string(report.run_status) << ",\n";
  js << "  \"settings\": {\n";
  js << "    \"period_s\": " << fixed(report.period_s, kSettingDecimals) << ",\n";
  js << "    \"standstill_speed_mps\": " << fixed(kStandstillSpeed_mps, kSettingDecimals) << ",\n";
  js << "    \"jerk_filter\": \"centred moving average\",\n";
  js << "    \"jerk_window_s\": " << fixed(report.jerk_window_s, kSettingDecimals) << "\n";
  js << "  },\n";
  js << "  \"vehicles\": [";
  for (std::size_t v = 0; v < report.vehicles.size(); ++v) {
    const auto &m = report.vehicles[v];
    js << (v == 0 ? "\n" : ",\n");
    js << "    {\n";
    js << "      \"id\": " << json_string(m.vehicle_id) << ",\n";
    js << "      \"rows\": " << m.rows << ",\n";
    js << "      \"duration_s\": " << fixed(m.duration_s, kTimeDecimals) << ",\n";
    js << "      \"destination_station\": " << json_string(m.destination_station) << ",\n";
    js << "      \"indices\": {";
    const auto rows = index_rows(m);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto &r = rows[i];
      const Verdict verdict = judge(r);
      js << (i == 0 ? "\n" : ",\n");
      js << "        " << json_string(r.key)
         << ": {\"result\": " << json_number(r.result, r.decimals) << ", \"limit\": "
         << (r.limit_kind == LimitKind::none ? "null" : fixed(r.limit, r.decimals))
         << ", \"limit_kind\": "
         << json_string(r.limit_kind == LimitKind::at_most             ? "at_most"
                        : r.limit_kind == LimitKind::at_least          ? "at_least"
                        : r.limit_kind == LimitKind::magnitude_at_most ? "magnitude_at_most"
                                                                       : "none")
         << ", \"pass\": "
         << (verdict == Verdict::pass   ? "true"
             : verdict == Verdict::fail ? "false"
                                        : "null")
         << ", \"unit\": " << json_string(r.unit)
         << ", \"at_time_s\": " << json_number(r.at_time_s, kTimeDecimals)
         << ", \"at_position_m\": " << json_number(r.at_position_m, kLengthDecimals) << "}";
    }
    js << "\n      }\n    }";
  }
  js << (report.vehicles.empty() ? "],\n" : "\n  ],\n");
  js << "  \"pictures\": [";
  for (std::size_t p = 0; p < report.pictures.size(); ++p) {
    js << (p == 0 ? "" : ", ") << json_string(report.pictures[p].file);
  }
  js << "],\n";
  js << "  \"notes\": [";
  for (std::size_t n = 0; n < report.notes.size(); ++n) {
    js << (n == 0 ? "\n" : ",\n") << "    " << json_string(report.notes[n]);
  }
  js << (report.notes.empty() ? "]\n" : "\n  ]\n");
  js << "}\n";
  return js.str();
}

} // namespace ifom::report
