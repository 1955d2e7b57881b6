#include "ifom/report/operation.hpp"

#include "ifom/common/csv.hpp"
#include "ifom/common/line_pieces.hpp"
#include "ifom/common/operation_records.hpp"
#include "ifom/report/time_series.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace ifom::report {
namespace {

double number(const std::string &text, const std::string &file, int line) {
  double value{};
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    throw InputError(file, "line " + std::to_string(line) + ": '" + text + "' is not a number");
  }
  return value;
}

std::optional<double> optional_number(const std::string &text, const std::string &file, int line) {
  return text.empty() ? std::nullopt : std::optional<double>(number(text, file, line));
}

std::string text(double value, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

// A Markdown table cell: "|" would end it.
std::string table_cell(const std::string &s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

std::vector<std::string> directions(const OperationRecord &record) {
  std::vector<std::string> out;
  for (const auto &row : record.capacity) {
    if (std::find(out.begin(), out.end(), row.direction) == out.end()) {
      out.push_back(row.direction);
    }
  }
  return out;
}

} // namespace

std::vector<csv::Row> read_records(const std::filesystem::path &path,
                                   const std::vector<std::string_view> &columns) {
  try {
    return csv::read(path, columns);
  } catch (const csv::Error &error) {
    throw InputError(error.file(), error.where_and_what());
  }
}

std::vector<OrderRow> read_orders(const std::filesystem::path &run_dir) {
  const auto path = run_dir / "operation" / "orders.csv";
  std::vector<OrderRow> out;
  if (!std::filesystem::exists(path)) {
    return out;
  }
  const std::string file = path.string();
  for (const auto &[line, f] : read_records(path, records::kOrderColumns)) {
    out.push_back({number(f[0], file, line), f[1], static_cast<int>(number(f[2], file, line)), f[3],
                   f[4], static_cast<int>(number(f[5], file, line)), f[6], f[7]});
  }
  return out;
}

std::optional<JudgedStop> judged_stop(const std::vector<OrderRow> &orders,
                                      const config::ScenarioVehicle &vehicle,
                                      const config::Line &line, double final_front_m) {
  std::vector<std::string> destinations{vehicle.destination_station};
  for (const auto &o : orders) {
    if (o.vehicle_id == vehicle.id) {
      destinations.push_back(o.destination);
    }
  }
  std::optional<JudgedStop> best;
  const auto consider = [&](const std::string &id, double point_m) {
    if (std::find(destinations.begin(), destinations.end(), id) == destinations.end()) {
      return;
    }
    const double near_m = running_chainage_near_m(line, final_front_m, point_m);
    if (!best || std::abs(near_m - final_front_m) < std::abs(best->near_front_m - final_front_m)) {
      best = JudgedStop{id, point_m, near_m};
    }
  };
  for (const auto &st : line.stations) {
    consider(st.id, st.stopping_point_m);
  }
  for (const auto &p : line.stabling_points) {
    consider(p.id, p.stopping_point_m);
  }
  return best;
}

std::optional<Decoupling> decoupled_at(const std::vector<OrderRow> &orders,
                                       const std::vector<std::string> &members) {
  std::optional<Decoupling> first;
  for (std::size_t k = 1; k < members.size(); ++k) {
    for (const auto &o : orders) {
      if (o.vehicle_id == members[k] &&
          (o.mode != "ifom" || o.vehicle_ahead_id != members[k - 1]) &&
          (!first || o.effective_time_s < first->time_s)) {
        first = Decoupling{o.effective_time_s, o.vehicle_id};
      }
    }
  }
  return first;
}

std::optional<OperationRecord> read_operation(const std::filesystem::path &run_dir) {
  const auto capacity = run_dir / "operation" / "capacity.csv";
  const auto decisions = run_dir / "operation" / "decisions.csv";
  if (!std::filesystem::exists(capacity) || !std::filesystem::exists(decisions)) {
    return std::nullopt;
  }
  OperationRecord record;
  const std::string cfile = capacity.string();
  for (const auto &[n, f] : read_records(capacity, records::kCapacityColumns)) {
    CapacityRow row;
    row.time_s = number(f[0], cfile, n);
    row.direction = f[1];
    row.kp = optional_number(f[2], cfile, n);
    row.kc = number(f[3], cfile, n);
    row.kq = number(f[4], cfile, n);
    row.vehicles_in_service = static_cast<int>(number(f[5], cfile, n));
    row.formations = static_cast<int>(number(f[6], cfile, n));
    row.capacity_pph = number(f[7], cfile, n);
    row.demand_pph = optional_number(f[8], cfile, n);
    record.capacity.push_back(row);
  }
  const std::string dfile = decisions.string();
  for (const auto &[n, f] : read_records(decisions, records::kDecisionColumns)) {
    DecisionRow row;
    row.time_s = number(f[0], dfile, n);
    row.direction = f[1];
    row.decision = f[2];
    row.vehicle_change = static_cast<int>(number(f[3], dfile, n));
    row.carried_out = f[6];
    row.reason = f[7];
    record.decisions.push_back(row);
  }
  return record;
}

std::vector<CapacityRow> capacity_changes(const OperationRecord &record) {
  std::vector<CapacityRow> out;
  for (const auto &direction : directions(record)) {
    const CapacityRow *previous = nullptr;
    const CapacityRow *last = nullptr;
    for (const auto &row : record.capacity) {
      if (row.direction != direction) {
        continue;
      }
      last = &row;
      if (previous == nullptr || row.kp != previous->kp || row.kc != previous->kc ||
          row.vehicles_in_service != previous->vehicles_in_service ||
          row.formations != previous->formations) {
        out.push_back(row);
        previous = &row;
      }
    }
    if (last != nullptr && last != previous) {
      out.push_back(*last);
    }
  }
  return out;
}

std::vector<Mismatch> mismatches(const OperationRecord &record) {
  std::vector<Mismatch> out;
  for (const auto &direction : directions(record)) {
    Mismatch m{direction, 0.0, 0.0};
    bool was_off = false;
    double since_s = 0.0; // start of the current mismatch, while was_off [s]
    const CapacityRow *previous = nullptr;
    for (const auto &row : record.capacity) {
      if (row.direction != direction) {
        continue;
      }
      if (previous != nullptr && was_off) {
        m.total_s += row.time_s - previous->time_s;
      }
      const bool off = row.kp && std::abs(*row.kp - row.kc) > row.kq;
      if (off && !was_off) {
        since_s = row.time_s;
      } else if (!off && was_off) {
        m.longest_s = std::max(m.longest_s, row.time_s - since_s);
      }
      was_off = off;
      previous = &row;
    }
    if (was_off && previous != nullptr) {
      m.longest_s = std::max(m.longest_s, previous->time_s - since_s);
    }
    out.push_back(m);
  }
  return out;
}

std::string operation_markdown(const OperationRecord &record, const std::string &picture) {
  std::ostringstream md;
  md << "## Operation: capacity against demand\n\n"
     << "From the ATS's records (`operation/capacity.csv`, `operation/decisions.csv`): Kc = "
        "vehicles in service x one vehicle's capacity per hour / C_ref, Kp = forecast flow / "
        "C_ref; the ATS adjusts when |Kp - Kc| > Kq (ats/README.md). Rows where something "
        "changed:\n\n"
     << "| t [s] | direction | Kp | Kc | Kq | demand [pax/h] | capacity [pax/h] | in service | "
        "formations |\n|---:|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto &row : capacity_changes(record)) {
    md << "| " << text(row.time_s, 2) << " | " << row.direction << " | "
       << (row.kp ? text(*row.kp, 3) : "-") << " | " << text(row.kc, 3) << " | " << text(row.kq, 3)
       << " | " << (row.demand_pph ? text(*row.demand_pph, 0) : "-") << " | "
       << text(row.capacity_pph, 0) << " | " << row.vehicles_in_service << " | " << row.formations
       << " |\n";
  }
  md << "\n| direction | longest time with \\|Kp - Kc\\| > Kq [s] | total [s] |\n"
        "|---|---:|---:|\n";
  for (const auto &m : mismatches(record)) {
    md << "| " << m.direction << " | " << text(m.longest_s, 1) << " | " << text(m.total_s, 1)
       << " |\n";
  }
  md << "\nMode decisions (every adjustment and every change of outcome):\n\n"
        "| t [s] | direction | decision | vehicles | carried out | reason |\n"
        "|---:|---|---|---:|---:|---|\n";
  for (const auto &d : record.decisions) {
    md << "| " << text(d.time_s, 2) << " | " << d.direction << " | " << d.decision << " | "
       << d.vehicle_change << " | " << (d.carried_out.empty() ? "-" : d.carried_out) << " | "
       << table_cell(d.reason) << " |\n";
  }
  if (!picture.empty()) {
    md << "\n![capacity against demand](" << picture << ")\n";
  }
  md << "\n";
  return md.str();
}

json::Json operation_json(const OperationRecord &record) {
  json::Json js;
  js["capacity_changes"] = json::Json::array();
  for (const auto &row : capacity_changes(record)) {
    js["capacity_changes"].push_back({{"time_s", json::fixed(row.time_s, 2)},
                                      {"direction", row.direction},
                                      {"kp", json::fixed(row.kp, 6)},
                                      {"kc", json::fixed(row.kc, 6)},
                                      {"kq", json::fixed(row.kq, 6)},
                                      {"vehicles_in_service", row.vehicles_in_service},
                                      {"formations", row.formations},
                                      {"capacity_pph", json::fixed(row.capacity_pph, 1)},
                                      {"demand_pph", json::fixed(row.demand_pph, 1)}});
  }
  js["decisions"] = json::Json::array();
  for (const auto &d : record.decisions) {
    js["decisions"].push_back({{"time_s", json::fixed(d.time_s, 2)},
                               {"direction", d.direction},
                               {"decision", d.decision},
                               {"vehicle_change", d.vehicle_change},
                               {"carried_out", d.carried_out},
                               {"reason", d.reason}});
  }
  return js;
}

std::string write_operation_plot(const std::filesystem::path &plots_dir,
                                 const OperationRecord &record) {
  const auto dirs = directions(record);
  for (const auto &direction : dirs) {
    std::ofstream out(plots_dir / ("operation_" + direction + ".dat"));
    out << "# time_s capacity_pph demand_pph vehicles_in_service formations\n";
    for (const auto &row : record.capacity) {
      if (row.direction == direction) {
        out << row.time_s << ' ' << row.capacity_pph << ' '
            << (row.demand_pph ? text(*row.demand_pph, 1) : "NaN") << ' ' << row.vehicles_in_service
            << ' ' << row.formations << '\n';
      }
    }
  }
  const std::string script = "capacity_demand.gp";
  std::ofstream gp(plots_dir / script);
  gp << "set terminal pngcairo size 1000,600\nset output 'capacity_demand.png'\n"
        "set title 'Capacity offered against forecast demand'\n"
        "set xlabel 'time [s]'\nset ylabel 'passengers per hour'\n"
        "set y2label 'vehicles in service'\nset y2tics\nset ytics nomirror\n"
        "set yrange [0:*]\nset y2range [0:*]\n"
        "set key outside right\nset grid\nplot ";
  bool first = true;
  for (const auto &direction : dirs) {
    const std::string file = "'operation_" + direction + ".dat'";
    gp << (first ? "" : ", \\\n     ") << file << " using 1:2 with steps lw 2 title 'capacity "
       << direction << "', " << file << " using 1:3 with steps dt 2 lw 2 title 'demand "
       << direction << "', " << file << " using 1:4 axes x1y2 with steps lw 1 title 'vehicles "
       << direction << "'";
    first = false;
  }
  gp << "\n";
  return script;
}

} // namespace ifom::report
