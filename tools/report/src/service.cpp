#include "ifom/report/service.hpp"

#include "ifom/common/constants.hpp"
#include "ifom/common/line_pieces.hpp"
#include "ifom/common/operation_records.hpp"
#include "ifom/common/vehicle_records.hpp"
#include "records.hpp"
#include "text.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace ifom::report {
namespace {

constexpr double kDiagramStep_s = 1.0;      // one row a second in the diagram's data files
constexpr double kDiagramAxisStep_m = 10.0; // the line sampled for the diagram's axis [m]
constexpr const char *kNotRecorded = "not recorded in this run";

constexpr int kFlowDecimals = 1;
constexpr int kDistanceDecimals = kLengthDecimals;

std::string direction_name(int direction) {
  return direction < 0 ? "down" : "up";
}

// The latest order of vehicle_id effective at or before time_s (the highest revision of
// those at the latest time); nullptr if none.
const OrderRow *order_at(const std::vector<OrderRow> &orders, const std::string &vehicle_id,
                         double time_s) {
  const OrderRow *out = nullptr;
  for (const auto &o : orders) {
    if (o.vehicle_id == vehicle_id && o.effective_time_s <= time_s &&
        (out == nullptr || o.effective_time_s > out->effective_time_s ||
         (o.effective_time_s == out->effective_time_s && o.revision > out->revision))) {
      out = &o;
    }
  }
  return out;
}

// The formation and place of vehicle_id at time_s: empty id when it is in none.
struct Membership {
  std::string formation_id;
  int position{};
  bool operator==(const Membership &) const = default;
};
Membership membership_at(const std::vector<OrderRow> &orders,
                         const std::vector<config::Formation> &formations,
                         const std::string &vehicle_id, double time_s) {
  if (const OrderRow *o = order_at(orders, vehicle_id, time_s)) {
    return o->mode == "ifom" ? Membership{o->formation_id, o->position} : Membership{};
  }
  for (const auto &f : formations) {
    const auto it = std::find(f.members.begin(), f.members.end(), vehicle_id);
    if (it != f.members.end()) {
      return {f.id, static_cast<int>(it - f.members.begin())};
    }
  }
  return {};
}

std::string cell(const std::optional<double> &value, int decimals, const std::string &missing) {
  return value ? fixed(*value, decimals) : missing;
}

double energy_kWh(double joules) {
  return joules / kJoulesPerKilowattHour;
}

// The record's value of `name` at the last row at or before time_s (the first row before
// the record starts).
double value_at(const TimeSeries &series, std::string_view name, double time_s) {
  const auto &time = series.column(column::time);
  const auto &values = series.column(name);
  const auto it = std::upper_bound(time.begin(), time.end(), time_s);
  const auto k = it == time.begin() ? 0 : static_cast<std::size_t>(it - time.begin()) - 1;
  return values.at(k);
}

double total_battery_J(const ServiceReport &service) {
  double sum = 0.0;
  for (const auto &e : service.energy) {
    sum += e.battery_drawn_J;
  }
  return sum;
}

double total_distance_m(const ServiceReport &service) {
  double sum = 0.0;
  for (const auto &e : service.energy) {
    sum += e.distance_m;
  }
  return sum;
}

// Per station platform the stops' sums (stops.csv).
struct StopSums {
  int stops{};
  double boarded{}, alighted{}, left_behind{}, dwell_s{};
};
std::vector<std::pair<std::pair<std::string, std::string>, StopSums>>
stop_sums(const std::vector<StopRow> &stops) {
  std::vector<std::pair<std::pair<std::string, std::string>, StopSums>> out;
  std::set<std::pair<std::string, double>> unit_stops; // a unit's stop counts once
  for (const auto &s : stops) {
    const auto key = std::make_pair(s.station_id, s.direction);
    auto it =
        std::find_if(out.begin(), out.end(), [&key](const auto &e) { return e.first == key; });
    if (it == out.end()) {
      out.push_back({key, {}});
      it = out.end() - 1;
    }
    if (unit_stops.insert({s.unit_id + "@" + s.station_id, s.time_s}).second) {
      ++it->second.stops;
      it->second.dwell_s += s.dwell_s;
    }
    it->second.boarded += s.boarded;
    it->second.alighted += s.alighted;
    it->second.left_behind += s.left_behind;
  }
  return out;
}

double sum_of(const std::vector<StopRow> &stops, double StopRow::*field) {
  double sum = 0.0;
  for (const auto &s : stops) {
    sum += s.*field;
  }
  return sum;
}

// The rows of an optional record (none if the file is absent), each made by
// make(fields, num) with num(k) the number in field k.
template <typename Row, typename Make>
std::optional<std::vector<Row>> read_optional(const std::filesystem::path &path,
                                              const std::vector<std::string_view> &columns,
                                              const Make &make) {
  if (!std::filesystem::exists(path)) {
    return std::nullopt;
  }
  const std::string file = path.string();
  std::vector<Row> out;
  for (const auto &[n, f] : read_records(path, columns)) {
    const auto num = [&f = f, &file, n = n](std::size_t k) { return record_number(f[k], file, n); };
    out.push_back(make(f, num));
  }
  return out;
}

} // namespace

bool has_service(const config::Scenario &scenario, const std::filesystem::path &run_dir) {
  return std::any_of(scenario.vehicles.begin(), scenario.vehicles.end(),
                     [](const config::ScenarioVehicle &v) { return v.service_until_s; }) ||
         std::filesystem::exists(run_dir / "operation" / "stops.csv");
}

bool follows_at(const std::vector<OrderRow> &orders,
                const std::vector<config::Formation> &formations, const std::string &vehicle_id,
                double time_s) {
  const Membership m = membership_at(orders, formations, vehicle_id, time_s);
  return !m.formation_id.empty() && m.position > 0;
}

std::vector<HeadwayRow> headway_rows(const config::Line &line, const std::vector<std::string> &ids,
                                     const std::vector<TimeSeries> &series,
                                     const std::vector<OrderRow> &orders,
                                     const std::vector<config::Formation> &formations) {
  std::vector<HeadwayRow> out;
  for (const auto &st : line.stations) {
    out.push_back({st.id, direction_name(station_direction(line, st)), {}, {}, {}, {}, {}});
  }
  for (std::size_t v = 0; v < ids.size(); ++v) {
    const auto &time = series[v].finite_column(column::time);
    const auto &speed = series[v].finite_column(column::speed);
    const auto &position = series[v].finite_column(column::position);
    for (std::size_t i = 1; i < time.size(); ++i) {
      if (!(speed[i - 1] <= kStandstillSpeed_mps && speed[i] > kStandstillSpeed_mps) ||
          follows_at(orders, formations, ids[v], time[i])) {
        continue;
      }
      for (std::size_t s = 0; s < line.stations.size(); ++s) {
        if (std::abs(distance_ahead_m(line, line.stations[s].stopping_point_m, position[i - 1])) <=
            kAtStationTolerance_m) {
          out[s].departures.push_back({time[i], ids[v]});
        }
      }
    }
  }
  for (auto &row : out) {
    auto &d = row.departures;
    std::sort(d.begin(), d.end(), [](const Departure &a, const Departure &b) {
      return a.time_s < b.time_s || (a.time_s == b.time_s && a.vehicle_id < b.vehicle_id);
    });
    if (d.size() < 2) {
      continue;
    }
    std::vector<double> h;
    for (std::size_t k = 1; k < d.size(); ++k) {
      h.push_back(d[k].time_s - d[k - 1].time_s);
    }
    double sum = 0.0;
    for (const double x : h) {
      sum += x;
    }
    const double mean = sum / static_cast<double>(h.size());
    double squares = 0.0;
    for (const double x : h) {
      squares += (x - mean) * (x - mean);
    }
    row.mean_s = mean;
    if (mean > 0.0) {
      row.cv = std::sqrt(squares / static_cast<double>(h.size())) / mean;
    }
    row.min_s = *std::min_element(h.begin(), h.end());
    row.max_s = *std::max_element(h.begin(), h.end());
  }
  return out;
}

std::vector<CapacitySummary> capacity_summary(const OperationRecord &record, double end_s) {
  std::vector<CapacitySummary> out;
  std::vector<std::string> directions;
  for (const auto &row : record.capacity) {
    if (std::find(directions.begin(), directions.end(), row.direction) == directions.end()) {
      directions.push_back(row.direction);
    }
  }
  for (const auto &direction : directions) {
    std::vector<const CapacityRow *> rows;
    for (const auto &row : record.capacity) {
      if (row.direction == direction) {
        rows.push_back(&row);
      }
    }
    CapacitySummary s{direction, 0.0, 0.0, std::nullopt, 0.0, 0.0};
    double capacity_area = 0.0; // [passengers]
    double demand_area = 0.0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const double until_s = k + 1 < rows.size() ? rows[k + 1]->time_s : end_s;
      const double span_s = std::max(0.0, until_s - rows[k]->time_s);
      s.covered_s += span_s;
      capacity_area += rows[k]->capacity_pph * span_s;
      if (rows[k]->demand_pph) {
        s.forecast_s += span_s;
        demand_area += *rows[k]->demand_pph * span_s;
        if (rows[k]->capacity_pph < *rows[k]->demand_pph) {
          s.short_s += span_s;
        }
      }
    }
    if (s.covered_s > 0.0) {
      s.mean_capacity_pph = capacity_area / s.covered_s;
    }
    if (s.forecast_s > 0.0) {
      s.mean_demand_pph = demand_area / s.forecast_s;
    }
    out.push_back(s);
  }
  return out;
}

std::vector<FormationSpell> formation_spells(const std::vector<OrderRow> &orders,
                                             const std::vector<config::Formation> &formations,
                                             const std::vector<std::string> &ids, double start_s,
                                             double end_s) {
  std::vector<std::string> vehicles = ids;
  for (const auto &o : orders) {
    if (std::find(vehicles.begin(), vehicles.end(), o.vehicle_id) == vehicles.end()) {
      vehicles.push_back(o.vehicle_id);
    }
  }
  std::vector<double> times{start_s};
  for (const auto &o : orders) {
    if (o.effective_time_s > start_s && o.effective_time_s < end_s) {
      times.push_back(o.effective_time_s);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());

  // The members of every formation at a time, front to back.
  const auto members_at = [&](double t) {
    std::map<std::string, std::vector<std::pair<int, std::string>>> by_id;
    for (const auto &v : vehicles) {
      const Membership m = membership_at(orders, formations, v, t);
      if (!m.formation_id.empty()) {
        by_id[m.formation_id].push_back({m.position, v});
      }
    }
    std::map<std::string, std::vector<std::string>> out;
    for (auto &[id, places] : by_id) {
      std::sort(places.begin(), places.end());
      for (const auto &place : places) {
        out[id].push_back(place.second);
      }
    }
    return out;
  };

  std::vector<FormationSpell> out;
  std::map<std::string, std::size_t> open; // formation id -> its spell in out
  for (const double t : times) {
    const auto now = members_at(t);
    for (auto it = open.begin(); it != open.end();) {
      const auto found = now.find(it->first);
      if (found == now.end() || found->second != out[it->second].members) {
        out[it->second].to_s = t;
        it = open.erase(it);
      } else {
        ++it;
      }
    }
    for (const auto &[id, members] : now) {
      if (members.size() >= 2 && open.count(id) == 0) {
        open[id] = out.size();
        out.push_back({id, members, t, end_s, {}});
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const FormationSpell &a, const FormationSpell &b) {
    return a.from_s < b.from_s;
  });
  return out;
}

std::optional<std::vector<StopRow>> read_stops(const std::filesystem::path &run_dir) {
  return read_optional<StopRow>(run_dir / "operation" / "stops.csv", records::kStopColumns,
                                [](const std::vector<std::string> &f, const auto &num) {
                                  return StopRow{num(0),  f[1],    f[2],    f[3],   f[4],
                                                 num(5),  num(6),  num(7),  num(8), num(9),
                                                 num(10), num(11), num(12), num(13)};
                                });
}

std::optional<std::vector<PlatformRow>> read_platforms(const std::filesystem::path &run_dir) {
  return read_optional<PlatformRow>(
      run_dir / "operation" / "platforms.csv", records::kPlatformColumns,
      [](const std::vector<std::string> &f, const auto &num) {
        return PlatformRow{f[0], f[1], num(2), num(3), num(4), num(5), num(6), num(7), num(8)};
      });
}

double passenger_km(const std::vector<StopRow> &stops, const std::vector<std::string> &ids,
                    const std::vector<TimeSeries> &series) {
  for (const auto &s : stops) {
    if (std::find(ids.begin(), ids.end(), s.vehicle_id) == ids.end()) {
      throw InputError("operation/stops.csv",
                       "vehicle '" + s.vehicle_id + "' is not a vehicle of the scenario");
    }
  }
  double sum_m = 0.0; // [passenger-m]
  for (std::size_t v = 0; v < ids.size(); ++v) {
    std::vector<const StopRow *> own;
    for (const auto &s : stops) {
      if (s.vehicle_id == ids[v]) {
        own.push_back(&s);
      }
    }
    std::stable_sort(own.begin(), own.end(),
                     [](const StopRow *a, const StopRow *b) { return a->time_s < b->time_s; });
    const double end_m = series[v].column(column::position).back();
    for (std::size_t k = 0; k < own.size(); ++k) {
      const double from_m = value_at(series[v], column::position, own[k]->time_s);
      const double to_m =
          k + 1 < own.size() ? value_at(series[v], column::position, own[k + 1]->time_s) : end_m;
      sum_m += own[k]->on_board * (to_m - from_m);
    }
  }
  return sum_m / kMetresPerKilometre;
}

std::string service_markdown(const ServiceReport &service) {
  std::ostringstream md;
  md << "## Service\n\n"
        "The day's service from the recordings (vehicles/<ID>.csv, operation/*.csv; "
        "docs/evaluation.md, \"The day's service\").\n\n";

  md << "### Capacity against demand\n\n";
  if (!service.operation_recorded) {
    md << "capacity.csv: " << kNotRecorded << "\n\n";
  } else {
    md << "Time means over the ATS's judgments (each holds until the next); the changes are "
          "listed in the Operation section.\n\n"
          "| direction | judged [s] | mean capacity [pax/h] | mean demand [pax/h] | forecast in "
          "force [s] | capacity < demand [s] |\n|---|---:|---:|---:|---:|---:|\n";
    for (const auto &c : service.capacity) {
      md << "| " << c.direction << " | " << fixed(c.covered_s, kTimeDecimals) << " | "
         << fixed(c.mean_capacity_pph, kFlowDecimals) << " | "
         << cell(c.mean_demand_pph, kFlowDecimals, "no forecast") << " | "
         << fixed(c.forecast_s, kTimeDecimals) << " | " << fixed(c.short_s, kTimeDecimals)
         << " |\n";
    }
    if (!service.capacity_picture.empty()) {
      md << "\n![capacity against demand](" << service.capacity_picture << ")\n";
    }
    md << "\n";
  }

  md << "### Headway regularity\n\n"
        "Departures of units (a formation is one unit, its leader) from each station's "
        "stopping point (front within "
     << fixed(kAtStationTolerance_m, 1)
     << " m when it starts); headway = time between consecutive departures; CV = standard "
        "deviation / mean.\n\n"
        "| station | direction | departures | mean headway [s] | CV [-] | shortest [s] | "
        "longest [s] |\n|---|---|---:|---:|---:|---:|---:|\n";
  for (const auto &h : service.headways) {
    const std::string missing = "fewer than 2 departures";
    md << "| " << h.station_id << " | " << h.direction << " | " << h.departures.size() << " | "
       << cell(h.mean_s, kTimeDecimals, missing) << " | " << cell(h.cv, kRatioDecimals, "-")
       << " | " << cell(h.min_s, kTimeDecimals, "-") << " | " << cell(h.max_s, kTimeDecimals, "-")
       << " |\n";
  }

  md << "\n### Vehicle-km and energy\n\n"
        "Distance = last minus first front running chainage; battery energy = net drawn from "
        "the battery (traction with motor and transmission losses and auxiliaries, net of "
        "the regenerated energy returned to it); traction at the wheel and regenerated "
        "energy for comparison.\n\n"
        "| vehicle | distance [km] | net battery energy [kWh] | per vehicle-km [kWh/km] | "
        "traction at the wheel [kWh] | regenerated [kWh] |\n"
        "|---|---:|---:|---:|---:|---:|\n";
  for (std::size_t v = 0; v < service.vehicle_ids.size(); ++v) {
    const EnergySummary &e = service.energy[v];
    const double km = e.distance_m / kMetresPerKilometre;
    md << "| " << service.vehicle_ids[v] << " | " << fixed(km, kDistanceDecimals) << " | "
       << fixed(energy_kWh(e.battery_drawn_J), kEnergyDecimals) << " | "
       << (km > 0.0 ? fixed(energy_kWh(e.battery_drawn_J) / km, kEnergyDecimals) : "-") << " | "
       << fixed(energy_kWh(e.traction_J), kEnergyDecimals) << " | "
       << fixed(energy_kWh(e.regenerated_J), kEnergyDecimals) << " |\n";
  }
  const double total_km = total_distance_m(service) / kMetresPerKilometre;
  md << "| all | " << fixed(total_km, kDistanceDecimals) << " | "
     << fixed(energy_kWh(total_battery_J(service)), kEnergyDecimals) << " | "
     << (total_km > 0.0 ? fixed(energy_kWh(total_battery_J(service)) / total_km, kEnergyDecimals)
                        : "-")
     << " | | |\n\n";

  md << "### Mode decisions\n\n";
  if (!service.operation_recorded) {
    md << "decisions.csv: " << kNotRecorded << "\n\n";
  } else if (service.decisions.empty()) {
    md << "none\n\n";
  } else {
    md << "| t [s] | direction | decision | vehicles | carried out |\n|---:|---|---|---:|---|\n";
    for (const auto &d : service.decisions) {
      md << "| " << fixed(d.time_s, 2) << " | " << d.direction << " | " << d.decision << " | "
         << d.vehicle_change << " | " << (d.carried_out.empty() ? "-" : d.carried_out) << " |\n";
    }
    md << "\n(reasons in the Operation section)\n\n";
  }

  md << "### Formations\n\n";
  if (service.formations.empty()) {
    md << "no formation existed in this run\n\n";
  }
  for (const auto &f : service.formations) {
    md << "#### " << f.id << " (" << join_ids(f.members)
       << "), t = " << fixed(f.from_s, kTimeDecimals) << " to " << fixed(f.to_s, kTimeDecimals)
       << " s\n\n";
    if (f.table_1.empty()) {
      md << "Table 1: not computed (the members' records hold no rows in this time)\n\n";
    } else {
      md << "Table 1 over this time (the members' records cut to it; vehicles numbered by "
            "their place):\n\n";
      markdown_table(md, f.table_1);
      md << "\n";
    }
  }

  md << "### Passengers\n\n";
  if (!service.stops) {
    md << "stops (operation/stops.csv): " << kNotRecorded << "\n\n";
  } else {
    const auto &stops = *service.stops;
    md << "From operation/stops.csv (one row per vehicle of a unit at each stop):\n\n"
       << "- carried (boarded): " << fixed(sum_of(stops, &StopRow::boarded), kCountDecimals)
       << " passengers; alighted " << fixed(sum_of(stops, &StopRow::alighted), kCountDecimals)
       << "; left behind (had to wait for a later unit) "
       << fixed(sum_of(stops, &StopRow::left_behind), kCountDecimals) << "\n"
       << "- passenger-km (on board after a stop x the distance its vehicle ran to its next "
          "stop, after the last one to the end of its record): "
       << cell(service.passenger_km, kDistanceDecimals, "-") << "\n"
       << "- net battery energy per passenger-km: "
       << (service.passenger_km && *service.passenger_km > 0.0
               ? fixed(energy_kWh(total_battery_J(service)) / *service.passenger_km,
                       kEnergyDecimals) +
                     " kWh/pkm"
               : std::string("- (no passenger-km)"))
       << "\n\n| station | direction | unit stops | boarded | alighted | left behind | mean "
          "dwell [s] |\n|---|---|---:|---:|---:|---:|---:|\n";
    for (const auto &[key, s] : stop_sums(stops)) {
      md << "| " << key.first << " | " << key.second << " | " << s.stops << " | "
         << fixed(s.boarded, kCountDecimals) << " | " << fixed(s.alighted, kCountDecimals) << " | "
         << fixed(s.left_behind, kCountDecimals) << " | "
         << (s.stops > 0 ? fixed(s.dwell_s / s.stops, kTimeDecimals) : "-") << " |\n";
    }
    md << "\n";
  }
  if (!service.platforms) {
    md << "waits per platform (operation/platforms.csv): " << kNotRecorded << "\n\n";
  } else {
    md << "Per platform at the end of the run (operation/platforms.csv):\n\n"
          "| station | direction | arrived | boarded | alighted | left behind | waiting at the "
          "end | mean wait [s] | p95 wait [s] |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto &p : *service.platforms) {
      md << "| " << p.station_id << " | " << p.direction << " | "
         << fixed(p.arrived, kCountDecimals) << " | " << fixed(p.boarded, kCountDecimals) << " | "
         << fixed(p.alighted, kCountDecimals) << " | " << fixed(p.left_behind, kCountDecimals)
         << " | " << fixed(p.waiting_end, kCountDecimals) << " | "
         << fixed(p.mean_wait_s, kTimeDecimals) << " | " << fixed(p.p95_wait_s, kTimeDecimals)
         << " |\n";
    }
    md << "\n";
  }

  md << "### Time-distance diagram\n\n";
  if (service.diagram_picture.empty()) {
    md << "not drawn (plots/time_distance.gp holds the script; see the notes)\n\n";
  } else {
    md << "Distance of each unit's front from the line's start (A) against time; going up "
          "rises, going down falls, a turning loop is a hump beyond its terminal; stations "
          "as horizontal lines.\n\n![time-distance diagram]("
       << service.diagram_picture << ")\n\n";
  }
  return md.str();
}

json::Json service_json(const ServiceReport &service) {
  json::Json js;
  js["capacity"] = service.operation_recorded ? json::Json::array() : json::Json(kNotRecorded);
  for (const auto &c : service.capacity) {
    js["capacity"].push_back({{"direction", c.direction},
                              {"judged_s", json::fixed(c.covered_s, kTimeDecimals)},
                              {"mean_capacity_pph", json::fixed(c.mean_capacity_pph, 1)},
                              {"mean_demand_pph", json::fixed(c.mean_demand_pph, 1)},
                              {"forecast_s", json::fixed(c.forecast_s, kTimeDecimals)},
                              {"capacity_below_demand_s", json::fixed(c.short_s, kTimeDecimals)}});
  }
  js["headways"] = json::Json::array();
  for (const auto &h : service.headways) {
    js["headways"].push_back({{"station", h.station_id},
                              {"direction", h.direction},
                              {"departures", h.departures.size()},
                              {"mean_s", json::fixed(h.mean_s, kTimeDecimals)},
                              {"cv", json::fixed(h.cv, kRatioDecimals)},
                              {"min_s", json::fixed(h.min_s, kTimeDecimals)},
                              {"max_s", json::fixed(h.max_s, kTimeDecimals)}});
  }
  js["vehicles"] = json::Json::array();
  for (std::size_t v = 0; v < service.vehicle_ids.size(); ++v) {
    const EnergySummary &e = service.energy[v];
    js["vehicles"].push_back(
        {{"id", service.vehicle_ids[v]},
         {"distance_km", json::fixed(e.distance_m / kMetresPerKilometre, kDistanceDecimals)},
         {"battery_net_kWh", json::fixed(energy_kWh(e.battery_drawn_J), kEnergyDecimals)},
         {"traction_wheel_kWh", json::fixed(energy_kWh(e.traction_J), kEnergyDecimals)},
         {"regenerated_kWh", json::fixed(energy_kWh(e.regenerated_J), kEnergyDecimals)}});
  }
  const double total_km = total_distance_m(service) / kMetresPerKilometre;
  const double total_kWh = energy_kWh(total_battery_J(service));
  js["vehicle_km"] = json::fixed(total_km, kDistanceDecimals);
  js["battery_net_kWh"] = json::fixed(total_kWh, kEnergyDecimals);
  js["battery_net_kWh_per_vehicle_km"] = json::fixed(
      total_km > 0.0 ? std::optional<double>(total_kWh / total_km) : std::nullopt, kEnergyDecimals);
  js["decisions"] = service.operation_recorded ? json::Json::array() : json::Json(kNotRecorded);
  for (const auto &d : service.decisions) {
    js["decisions"].push_back({{"time_s", json::fixed(d.time_s, 2)},
                               {"direction", d.direction},
                               {"decision", d.decision},
                               {"vehicle_change", d.vehicle_change},
                               {"carried_out", d.carried_out}});
  }
  js["formations"] = json::Json::array();
  for (const auto &f : service.formations) {
    json::Json table = json::Json::object();
    for (const IndexRow &r : f.table_1) {
      table[r.key] = json_index(r, true);
    }
    js["formations"].push_back({{"id", f.id},
                                {"members", f.members},
                                {"from_s", json::fixed(f.from_s, kTimeDecimals)},
                                {"to_s", json::fixed(f.to_s, kTimeDecimals)},
                                {"table_1", table}});
  }
  json::Json passengers;
  if (!service.stops) {
    passengers["stops"] = kNotRecorded;
  } else {
    const auto &stops = *service.stops;
    passengers["boarded"] = json::fixed(sum_of(stops, &StopRow::boarded), kCountDecimals);
    passengers["alighted"] = json::fixed(sum_of(stops, &StopRow::alighted), kCountDecimals);
    passengers["left_behind"] = json::fixed(sum_of(stops, &StopRow::left_behind), kCountDecimals);
    passengers["passenger_km"] = json::fixed(service.passenger_km, kDistanceDecimals);
    passengers["battery_net_kWh_per_passenger_km"] =
        json::fixed(service.passenger_km && *service.passenger_km > 0.0
                        ? std::optional<double>(total_kWh / *service.passenger_km)
                        : std::nullopt,
                    kEnergyDecimals);
    passengers["stops"] = json::Json::array();
    for (const auto &[key, s] : stop_sums(stops)) {
      passengers["stops"].push_back({{"station", key.first},
                                     {"direction", key.second},
                                     {"unit_stops", s.stops},
                                     {"boarded", json::fixed(s.boarded, kCountDecimals)},
                                     {"alighted", json::fixed(s.alighted, kCountDecimals)},
                                     {"left_behind", json::fixed(s.left_behind, kCountDecimals)}});
    }
  }
  if (!service.platforms) {
    passengers["platforms"] = kNotRecorded;
  } else {
    passengers["platforms"] = json::Json::array();
    for (const auto &p : *service.platforms) {
      passengers["platforms"].push_back(
          {{"station", p.station_id},
           {"direction", p.direction},
           {"arrived", json::fixed(p.arrived, kCountDecimals)},
           {"boarded", json::fixed(p.boarded, kCountDecimals)},
           {"alighted", json::fixed(p.alighted, kCountDecimals)},
           {"left_behind", json::fixed(p.left_behind, kCountDecimals)},
           {"waiting_end", json::fixed(p.waiting_end, kCountDecimals)},
           {"mean_wait_s", json::fixed(p.mean_wait_s, kTimeDecimals)},
           {"p95_wait_s", json::fixed(p.p95_wait_s, kTimeDecimals)}});
    }
  }
  js["passengers"] = passengers;
  js["pictures"] = json::Json::array();
  for (const auto &p : {service.capacity_picture, service.diagram_picture}) {
    if (!p.empty()) {
      js["pictures"].push_back(p);
    }
  }
  return js;
}

double diagram_distance_m(const config::Line &line, double p_m) {
  const double p = circuit_chainage_m(line, p_m);
  const config::TrackPiece *piece = piece_at(line, p);
  if (piece == nullptr || piece->direction != 0) {
    return physical_chainage_m(line, p);
  }
  const double into_m = physical_chainage_m(line, p); // from the loop's start
  const double depth_m = std::min(into_m, (piece->end_m - piece->start_m) - into_m);
  // The piece before the loop: UP ends at the far terminal (x = its end), DOWN at A (x = 0).
  const auto k = static_cast<std::size_t>(piece - line.pieces.data());
  const config::TrackPiece &before = line.pieces[(k + line.pieces.size() - 1) % line.pieces.size()];
  return before.direction > 0 ? before.end_m + depth_m : -depth_m;
}

std::string write_time_distance_plot(const std::filesystem::path &plots_dir,
                                     const config::Line &line, const std::vector<std::string> &ids,
                                     const std::vector<TimeSeries> &series) {
  for (std::size_t v = 0; v < ids.size(); ++v) {
    std::ofstream out(plots_dir / ("time_distance_" + ids[v] + ".dat"));
    out << "# time_s distance_m\n";
    const auto &time = series[v].column(column::time);
    const auto &position = series[v].column(column::position);
    double next_s = time.empty() ? 0.0 : time.front();
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time[i] >= next_s || i + 1 == time.size()) {
        out << fixed(time[i], kTimeDecimals) << ' '
            << fixed(diagram_distance_m(line, position[i]), kDistanceDecimals) << '\n';
        next_s = time[i] + kDiagramStep_s;
      }
    }
  }
  const std::string script = "time_distance.gp";
  std::ofstream gp(plots_dir / script);
  gp << "set terminal pngcairo size 1200,700\nset output 'time_distance.png'\n"
        "set title 'Time-distance diagram (every unit, both directions)'\n"
        "set xlabel 'time [s]'\nset ylabel 'distance from the line start (A) [m]'\n"
        "set key outside right\nset grid xtics\n";
  // The axis covers the whole line, loops included, whether a unit went there or not.
  double low_m = 0.0;
  double high_m = 0.0;
  for (double p_m = 0.0; p_m <= line.length_m; p_m += kDiagramAxisStep_m) {
    low_m = std::min(low_m, diagram_distance_m(line, p_m));
    high_m = std::max(high_m, diagram_distance_m(line, p_m));
  }
  gp << "set yrange [" << fixed(low_m - kDiagramAxisStep_m, kDistanceDecimals) << ":"
     << fixed(high_m + kDiagramAxisStep_m, kDistanceDecimals) << "]\n";
  for (const auto &st : line.stations) {
    const double x = physical_chainage_m(line, st.stopping_point_m);
    const bool down = station_direction(line, st) < 0;
    gp << "set arrow from graph 0, first " << fixed(x, kDistanceDecimals) << " to graph 1, first "
       << fixed(x, kDistanceDecimals) << " nohead lc rgb '" << (down ? "#9999cc" : "#cc9999")
       << "' dt 3\n"
       << "set label '" << st.id << "' at graph " << (down ? "0.99" : "0.01") << ", first "
       << fixed(x, kDistanceDecimals) << (down ? " right" : " left") << " offset 0,"
       << (down ? "-0.6" : "0.6") << " font ',8'\n";
  }
  gp << "plot ";
  for (std::size_t v = 0; v < ids.size(); ++v) {
    gp << (v == 0 ? "" : ", \\\n     ") << "'time_distance_" << ids[v]
       << ".dat' using 1:2 with lines lw 2 title '" << ids[v] << "'";
  }
  gp << "\n";
  return script;
}

} // namespace ifom::report
