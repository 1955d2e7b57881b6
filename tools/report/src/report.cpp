#include "ifom/report/report.hpp"

#include "ifom/common/json.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace ifom::report {

namespace {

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
  case LimitKind::less_than:
    return "< " + value;
  case LimitKind::greater_than:
    return "> " + value;
  case LimitKind::none:
    break;
  }
  return "-";
}

const char *limit_kind_name(LimitKind kind) {
  switch (kind) {
  case LimitKind::at_most:
    return "at_most";
  case LimitKind::at_least:
    return "at_least";
  case LimitKind::magnitude_at_most:
    return "magnitude_at_most";
  case LimitKind::less_than:
    return "less_than";
  case LimitKind::greater_than:
    return "greater_than";
  case LimitKind::none:
    break;
  }
  return "none";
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
  if (!row.phase.empty()) {
    out += (out.empty() ? "" : ", ") + row.phase;
  }
  return out;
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

json::Json json_index(const IndexRow &r, bool with_phase) {
  const Verdict verdict = judge(r);
  json::Json out;
  out["result"] = json::fixed(r.result, r.decimals);
  out["limit"] =
      r.limit_kind == LimitKind::none ? json::Json(nullptr) : json::fixed(r.limit, r.decimals);
  out["limit_kind"] = limit_kind_name(r.limit_kind);
  out["pass"] = verdict == Verdict::pass   ? json::Json(true)
                : verdict == Verdict::fail ? json::Json(false)
                                           : json::Json(nullptr);
  out["unit"] = r.unit;
  out["at_time_s"] = json::fixed(r.at_time_s, kTimeDecimals);
  out["at_position_m"] = json::fixed(r.at_position_m, kLengthDecimals);
  if (with_phase) {
    out["phase"] = r.phase.empty() ? json::Json(nullptr) : json::Json(r.phase);
  }
  return out;
}

void markdown_table(std::ostringstream &md, const std::vector<IndexRow> &rows) {
  md << "| evaluation index | result | limit | pass/fail | unit | where |\n";
  md << "|---|---:|---:|---|---|---|\n";
  for (const auto &r : rows) {
    md << "| " << markdown_cell(r.name) << " | "
       << (r.result ? fixed(*r.result, r.decimals) : markdown_cell(r.missing_text)) << " | "
       << limit_text(r) << " | " << verdict_text(judge(r)) << " | " << r.unit << " | "
       << where_text(r) << " |\n";
  }
}

namespace {

// "12" for the pair of places 1 and 2 as the paper writes it; "9,10" once a place
// needs two digits.
std::string pair_label(std::size_t front, std::size_t rear) {
  const std::string a = std::to_string(front);
  const std::string b = std::to_string(rear);
  return (a.size() > 1 || b.size() > 1) ? a + "," + b : a + b;
}

std::string pair_key(std::size_t front, std::size_t rear) {
  return std::to_string(front) + "_" + std::to_string(rear);
}

IndexRow at(IndexRow r, const PairExtreme &where, bool with_phase) {
  r.at_time_s = where.time_s;
  r.at_position_m = where.rear_position_m;
  if (with_phase) {
    r.phase = phase_name(where.phase);
  }
  return r;
}

} // namespace

std::string fixed(double value, int decimals) {
  return json::fixed_text(value, decimals);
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
  case LimitKind::less_than:
    return value < row.limit ? Verdict::pass : Verdict::fail;
  case LimitKind::greater_than:
    return value > row.limit ? Verdict::pass : Verdict::fail;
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
  if (m.parked_at_start) {
    add(row("stopping_error",
            "stopping error (its journeys came from the ATS during the run: parked at the start, "
            "or joined to another formation)",
            std::nullopt, LimitKind::magnitude_at_most, kStoppingAccuracy_m, "m", kLengthDecimals),
        "not judged");
  } else {
    add(row("stopping_error",
            "stopping error at " + m.destination_station + " (" +
                fixed(m.stopping_point_m, kLengthDecimals) + " m" +
                (m.stop_offset_m > 0.0
                     ? ", " + fixed(m.stop_offset_m, kLengthDecimals) +
                           " m behind its stopping point: the members ahead and d_stop each"
                     : std::string()) +
                "), + = overrun",
            m.stopping_error_m, LimitKind::magnitude_at_most, kStoppingAccuracy_m, "m",
            kLengthDecimals),
        "did not stop for good");
  }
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
  const std::string no_multibody = "not computed (the record has no multibody columns)";
  auto &overturning =
      add(row("max_overturning", "D: maximum overturning coefficient (Eq. 11, larger bogie)",
              m.overturning ? std::optional<double>(m.overturning->max) : std::nullopt,
              LimitKind::at_most, kOverturningLimit, "-", kRatioDecimals),
          no_multibody);
  if (m.overturning) {
    overturning.at_time_s = m.overturning->time_s;
    overturning.at_position_m = m.overturning->position_m;
  }
  const auto ride = [&m](double RideComfort::*field) {
    return m.ride ? std::optional<double>((*m.ride).*field) : std::nullopt;
  };
  add(row("ride_lateral", "ride: a_wy, car body lateral, W_d r.m.s. (ISO 2631-1)",
          ride(&RideComfort::lateral_mps2), LimitKind::none, 0.0, "m/s^2", kAccelerationDecimals),
      no_multibody);
  add(row("ride_vertical", "ride: a_wz, car body vertical, W_k r.m.s. (ISO 2631-1)",
          ride(&RideComfort::vertical_mps2), LimitKind::none, 0.0, "m/s^2", kAccelerationDecimals),
      no_multibody);
  add(row("ride_longitudinal", "ride: a_wx, longitudinal, W_d r.m.s. (ISO 2631-1)",
          ride(&RideComfort::longitudinal_mps2), LimitKind::none, 0.0, "m/s^2",
          kAccelerationDecimals),
      no_multibody);
  add(row("ride_total",
          "ride: vibration total value a_v (ISO 2631-1, k = 1)" +
              (m.ride ? ": " + m.ride->reaction : std::string()),
          ride(&RideComfort::total_mps2), LimitKind::none, 0.0, "m/s^2", kAccelerationDecimals),
      no_multibody);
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

std::vector<IndexRow> table1_rows(const RunReport &report) {
  std::vector<IndexRow> rows;
  const auto add = [&rows](IndexRow r, std::string missing = {}) -> IndexRow & {
    r.missing_text = std::move(missing);
    rows.push_back(std::move(r));
    return rows.back();
  };
  // The vehicles in formation order, formation after formation (scenario order
  // without a formation), and the pairs numbered the same way.
  std::vector<const VehicleMetrics *> vehicles;
  struct NumberedPair {
    const PairMetrics *pair;
    std::size_t front; // 1-based number in Table 1
    std::size_t rear;
    bool first; // the first pair of its formation
  };
  std::vector<NumberedPair> pairs;
  for (const auto &f : report.formations) {
    for (const auto &id : f.order) {
      for (const auto &m : report.vehicles) {
        if (m.vehicle_id == id) {
          vehicles.push_back(&m);
        }
      }
    }
  }
  if (report.formations.empty()) {
    for (const auto &m : report.vehicles) {
      vehicles.push_back(&m);
    }
  }
  std::size_t offset = 0; // vehicles of the formations before this one
  for (const auto &f : report.formations) {
    for (std::size_t q = 0; q < f.pairs.size(); ++q) {
      const PairMetrics &p = f.pairs[q];
      pairs.push_back({&p, offset + p.front_number, offset + p.rear_number, q == 0});
    }
    offset += f.order.size();
  }
  const auto ids = [](const PairMetrics &p) {
    return " (" + p.front_id + " -> " + p.rear_id + ")";
  };

  for (const auto &n : pairs) {
    const PairMetrics &p = *n.pair;
    const std::string ij = pair_label(n.front, n.rear);
    const std::string key = pair_key(n.front, n.rear);
    add(at(row("k_v" + key + "_max_pos",
               "K_v" + ij + "max+: largest v_j - v_i (Eq. 2-3, < L_safe/t_free)" + ids(p),
               p.speed_difference_max.value, LimitKind::less_than, p.limits.positive_mps, "m/s",
               kSpeedDecimals),
           p.speed_difference_max, true));
    add(at(row("k_v" + key + "_max_neg",
               "K_v" + ij + "max-: smallest v_j - v_i (Eq. 5-6, > -v_max/(n-1))" + ids(p),
               p.speed_difference_min.value, LimitKind::greater_than, p.limits.negative_mps, "m/s",
               kSpeedDecimals),
           p.speed_difference_min, true));
  }
  for (const auto &n : pairs) {
    const PairMetrics &p = *n.pair;
    const std::string ij = pair_label(n.front, n.rear);
    const std::string key = pair_key(n.front, n.rear);
    add(at(row("d_v" + key + "_margin",
               "D_v" + ij + " - D_vmin" + ij + ", smallest (Eq. 9-10; D_v = " +
                   fixed(p.gap_at_smallest_margin_m, kLengthDecimals) +
                   ", D_vmin = " + fixed(p.minimum_safe_at_smallest_margin_m, kLengthDecimals) +
                   " m there)" + ids(p),
               p.smallest_margin.value, LimitKind::greater_than, 0.0, "m", kLengthDecimals),
           p.smallest_margin, true));
    add(at(row("d_v" + key + "_min", "D_v" + ij + " min, gap (<= 0: collision)" + ids(p),
               p.gap_min.value, LimitKind::greater_than, 0.0, "m", kLengthDecimals),
           p.gap_min, true));
    add(at(row("d_v" + key + "_max", "D_v" + ij + " max, gap" + ids(p), p.gap_max.value,
               LimitKind::none, 0.0, "m", kLengthDecimals),
           p.gap_max, true));
  }
  for (std::size_t k = 0; k < vehicles.size(); ++k) {
    const VehicleMetrics &m = *vehicles[k];
    const std::string n = std::to_string(k + 1);
    const std::optional<double> value =
        m.overturning ? std::optional<double>(m.overturning->max) : std::nullopt;
    auto &d = add(
        row("d_" + n + "_overturning",
            "D_" + n + ": maximum overturning coefficient (Eq. 11, larger bogie), " + m.vehicle_id,
            value, LimitKind::at_most, kOverturningLimit, "-", kRatioDecimals),
        "not computed (the record has no multibody columns)");
    if (m.overturning) {
      d.at_time_s = m.overturning->time_s;
      d.at_position_m = m.overturning->position_m;
    }
  }
  for (std::size_t k = 0; k < vehicles.size(); ++k) {
    const VehicleMetrics &m = *vehicles[k];
    const std::string n = std::to_string(k + 1);
    add(row("r_" + n + "_ride",
            "R_" + n + ": ride comfort, ISO 2631-1 vibration total value a_v" +
                (m.ride ? " (" + m.ride->reaction + ")" : std::string()) + ", " + m.vehicle_id,
            m.ride ? std::optional<double>(m.ride->total_mps2) : std::nullopt, LimitKind::none, 0.0,
            "m/s^2", kAccelerationDecimals),
        "not computed (the record has no multibody columns)");
  }
  for (std::size_t k = 0; k < vehicles.size(); ++k) {
    const VehicleMetrics &m = *vehicles[k];
    const std::string n = std::to_string(k + 1);
    auto &jerk = add(row("j_v" + n, "J_v" + n + ": maximum |da/dt| (Eq. 12), " + m.vehicle_id,
                         m.jerk.max_abs_mps3, LimitKind::at_most, kComfortJerkLimit_mps3, "m/s^3",
                         kJerkDecimals));
    jerk.at_time_s = m.jerk.time_of_max_s;
  }
  for (std::size_t k = 0; k < vehicles.size(); ++k) {
    const VehicleMetrics &m = *vehicles[k];
    const std::string n = std::to_string(k + 1);
    auto &accel = add(row("a_v" + n + "_max",
                          "a_v" + n + ": maximum acceleration (Eq. 26, a_tmax), " + m.vehicle_id,
                          m.max_acceleration_mps2, LimitKind::at_most, m.comfort_acceleration_mps2,
                          "m/s^2", kAccelerationDecimals));
    accel.at_time_s = m.max_acceleration_time_s;
    auto &decel = add(row("b_v" + n + "_max",
                          "b_v" + n + ": maximum deceleration (Eq. 26, a_bmax), " + m.vehicle_id,
                          m.max_deceleration_mps2, LimitKind::at_most, m.comfort_deceleration_mps2,
                          "m/s^2", kAccelerationDecimals));
    decel.at_time_s = m.max_deceleration_time_s;
  }
  for (const auto &n : pairs) {
    const PairMetrics &p = *n.pair;
    const std::string ij = pair_label(n.front, n.rear);
    const std::string key = pair_key(n.front, n.rear);
    auto &tk =
        add(row("t_k" + key,
                "t_k" + ij + ": convergence time after the leader's departure (Eq. 25)" + ids(p),
                p.convergence_after_departure_s, LimitKind::none, 0.0, "s", kTimeDecimals),
            "not converged");
    tk.at_time_s = p.convergence_time_s;
  }
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const NumberedPair &n = pairs[q];
    const PairMetrics &p = *n.pair;
    const std::string ij = pair_label(n.front, n.rear);
    const std::string key = pair_key(n.front, n.rear);
    add(at(row("e_" + key + "_max",
               "max |e_" + ij + "|, spacing error D_v - d_ij (Eq. 24) from the departure" + ids(p),
               p.max_abs_spacing_error.value, LimitKind::none, 0.0, "m", kLengthDecimals),
           p.max_abs_spacing_error, true));
    if (!n.first) {
      const std::string hi = pair_label(pairs[q - 1].front, pairs[q - 1].rear);
      add(row("e_" + key + "_ratio",
              "string stability: max |e_" + ij + "| / max |e_" + hi +
                  "| (< 1: errors shrink towards the rear)",
              p.error_ratio_to_front_pair, LimitKind::none, 0.0, "-", kRatioDecimals),
          "max |e_" + hi + "| = 0");
    }
  }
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
        "only (tools/report/README.md, docs/evaluation.md)\n\n";
  md << "## Formation\n\n";
  if (report.formations.empty()) {
    md << "no formation in this run\n\n";
  }
  for (const auto &f : report.formations) {
    md << "Order, front to back (" << report.formation_source << "): ";
    for (std::size_t v = 0; v < f.order.size(); ++v) {
      md << (v == 0 ? "" : ", ") << f.order[v];
    }
    md << ". " << f.common_rows << " common instants, t = " << fixed(f.first_time_s, kTimeDecimals)
       << " to " << fixed(f.last_time_s, kTimeDecimals) << " s.\n\n";
    md << "- K_vij = v_j - v_i (i front, j rear; + = the rear closes in); limits K_vijmax+ < "
          "L_safe / t_free,j and K_vijmax- > -v_max / (n - 1) with L_safe = "
       << fixed(f.safety_margin_m, kLengthDecimals)
       << " m, t_free,j the rear vehicle's emergency brake idle time, v_max = "
       << fixed(f.max_speed_mps, kSpeedDecimals)
       << " m/s (largest design speed in the formation), n = " << f.max_formation_size << "\n";
    md << "- D_vij = x_i - L_i - x_j (front vehicle's rear to rear vehicle's front); D_vminij "
          "by Eq. 9 with each vehicle's speed, idle time, emergency deceleration and recorded "
          "grade, a_ground = g * grade (+ uphill, helps braking), g = "
       << fixed(f.gravity_mps2, kSettingDecimals)
       << " m/s^2; pass if D_v > D_vmin at every instant\n";
    md << "- phases from the leader " << f.order.front() << ": starting if a > "
       << fixed(kPhaseAcceleration_mps2, kSettingDecimals) << " m/s^2, braking if a < -"
       << fixed(kPhaseAcceleration_mps2, kSettingDecimals) << " m/s^2, else standstill if v < "
       << fixed(kStandstillSpeed_mps, kSettingDecimals) << " m/s, else cruising; departure "
       << (f.leader_departure_s ? "t = " + fixed(*f.leader_departure_s, kTimeDecimals) + " s"
                                : std::string("none"))
       << ", final braking from "
       << (f.braking_start_s ? "t = " + fixed(*f.braking_start_s, kTimeDecimals) + " s"
                             : std::string("none (not in the record)"))
       << "\n";
    md << "- Eq. 25: e_ij = D_vij - d_ij, d_ij = d_stop + v_j t_s = "
       << fixed(f.standstill_distance_m, kLengthDecimals) << " m + v_j * "
       << fixed(f.time_gap_s, kTimeDecimals)
       << " s; t_k = first instant from the leader's departure after which |e_ij| <= "
       << fixed(kConvergenceSpacingTolerance_m, kSettingDecimals)
       << " m and |v_i - v_j| <= " << fixed(kConvergenceSpeedTolerance_mps, kSettingDecimals)
       << " m/s hold until the final braking starts (or the record ends)\n";
    md << "- \"where\" of a pair's index: the time, the rear vehicle's front position and the "
          "phase\n\n";
  }
  md << "## Evaluation index system (Table 1)\n\n";
  if (report.formations.empty()) {
    md << "No formation: the pair indices (K_vij, D_vij, t_k, string stability) do not apply; "
          "the vehicles are numbered in scenario order.\n\n";
  } else if (report.formations.size() > 1) {
    md << "Vehicles are numbered formation after formation, in the order above.\n\n";
  }
  markdown_table(md, table1_rows(report));
  md << "\n";
  for (const auto &m : report.vehicles) {
    md << "## Vehicle " << m.vehicle_id << "\n\n";
    md << m.rows << " recorded steps over " << fixed(m.duration_s, kTimeDecimals) << " s.\n\n";
    markdown_table(md, index_rows(m));
    md << "\n";
  }
  md << report.operation_markdown;
  md << report.service_markdown;
  md << report.fault_markdown;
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
  json::Json js;
  js["scenario"] = {{"name", report.scenario_name}, {"description", report.scenario_description}};
  js["run_status"] = report.run_status;
  js["settings"] = {{"period_s", json::fixed(report.period_s, kSettingDecimals)},
                    {"standstill_speed_mps", json::fixed(kStandstillSpeed_mps, kSettingDecimals)},
                    {"jerk_filter", "centred moving average"},
                    {"jerk_window_s", json::fixed(report.jerk_window_s, kSettingDecimals)}};
  js["formations"] = json::Json::array();
  for (const FormationMetrics &f : report.formations) {
    json::Json formation;
    formation["order"] = f.order;
    formation["source"] = report.formation_source;
    formation["v_max_mps"] = json::fixed(f.max_speed_mps, kSpeedDecimals);
    formation["max_formation_size"] = f.max_formation_size;
    formation["safety_margin_m"] = json::fixed(f.safety_margin_m, kLengthDecimals);
    formation["standstill_distance_m"] = json::fixed(f.standstill_distance_m, kLengthDecimals);
    formation["time_gap_s"] = json::fixed(f.time_gap_s, kTimeDecimals);
    formation["gravity_mps2"] = json::fixed(f.gravity_mps2, kSettingDecimals);
    formation["phase_acceleration_mps2"] = json::fixed(kPhaseAcceleration_mps2, kSettingDecimals);
    formation["convergence_spacing_tolerance_m"] =
        json::fixed(kConvergenceSpacingTolerance_m, kSettingDecimals);
    formation["convergence_speed_tolerance_mps"] =
        json::fixed(kConvergenceSpeedTolerance_mps, kSettingDecimals);
    formation["common_rows"] = f.common_rows;
    formation["first_time_s"] = json::fixed(f.first_time_s, kTimeDecimals);
    formation["last_time_s"] = json::fixed(f.last_time_s, kTimeDecimals);
    formation["leader_departure_s"] = json::fixed(f.leader_departure_s, kTimeDecimals);
    formation["braking_start_s"] = json::fixed(f.braking_start_s, kTimeDecimals);
    formation["pairs"] = json::Json::array();
    for (const PairMetrics &p : f.pairs) {
      formation["pairs"].push_back(
          {{"front", p.front_id},
           {"rear", p.rear_id},
           {"k_positive_limit_mps", json::fixed(p.limits.positive_mps, kSpeedDecimals)},
           {"k_negative_limit_mps", json::fixed(p.limits.negative_mps, kSpeedDecimals)}});
    }
    js["formations"].push_back(std::move(formation));
  }
  js["table_1"] = json::Json::object();
  for (const IndexRow &r : table1_rows(report)) {
    js["table_1"][r.key] = json_index(r, true);
  }
  js["vehicles"] = json::Json::array();
  for (const VehicleMetrics &m : report.vehicles) {
    json::Json vehicle;
    vehicle["id"] = m.vehicle_id;
    vehicle["rows"] = m.rows;
    vehicle["duration_s"] = json::fixed(m.duration_s, kTimeDecimals);
    vehicle["destination_station"] = m.destination_station;
    vehicle["indices"] = json::Json::object();
    for (const IndexRow &r : index_rows(m)) {
      vehicle["indices"][r.key] = json_index(r, false);
    }
    js["vehicles"].push_back(std::move(vehicle));
  }
  js["pictures"] = json::Json::array();
  for (const Picture &picture : report.pictures) {
    js["pictures"].push_back(picture.file);
  }
  if (!report.operation_json.is_null()) {
    js["operation"] = report.operation_json;
  }
  if (!report.service_json.is_null()) {
    js["service"] = report.service_json;
  }
  if (!report.fault_json.is_null()) {
    js["faults"] = report.fault_json;
  }
  js["notes"] = report.notes;
  // The layout: small containers of scalars on one line (an index, a pair, a formation's
  // order, the pictures) and the operation record, the rest one member per line.
  const auto one_line = [](const std::string &key, const json::Json &value, int depth) {
    if (depth == 1) {
      return key == "pictures" || key == "operation";
    }
    return json::is_leaf(value);
  };
  return json::dump(js, one_line) + "\n";
}

} // namespace ifom::report
