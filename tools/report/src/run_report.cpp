#include "ifom/report/run_report.hpp"

#include "ifom/common/line_geometry.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/report/faults.hpp"
#include "ifom/report/operation.hpp"
#include "ifom/report/plots.hpp"
#include "ifom/report/report.hpp"
#include "ifom/report/service.hpp"
#include "text.hpp"

#include <algorithm>
#include <deque>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ifom::report {

namespace {

constexpr const char *kStatusFile = "status.txt";
constexpr const char *kCompletedStatus = "completed";
constexpr const char *kGnuplot = "gnuplot";
constexpr const char *kFormationOption = "--formation";
constexpr const char *kScenarioSource = "scenario";

std::string read_status(const std::filesystem::path &run_dir) {
  std::ifstream in(run_dir / kStatusFile);
  std::string line;
  if (!in || !std::getline(in, line) || line.empty()) {
    return "unknown (no status.txt in the run folder)";
  }
  return line;
}

void write_text(const std::filesystem::path &file, const std::string &text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) {
    throw std::runtime_error(file.string() + ": cannot write the file");
  }
}

// Draws every picture; returns the pictures made and adds a note for each failure.
std::vector<Picture> draw_pictures(const std::filesystem::path &run_dir,
                                   const std::vector<std::string> &vehicle_ids,
                                   const std::vector<FormationMetrics> &formations,
                                   bool with_multibody, std::vector<std::string> &notes) {
  const std::filesystem::path plots_dir = run_dir / "plots";
  std::vector<Picture> pictures;
  const std::filesystem::path gnuplot = find_on_path(kGnuplot);
  if (gnuplot.empty()) {
    notes.push_back("pictures: not drawn, gnuplot is not installed (not found on PATH); the "
                    "data files and scripts are in plots/, run `gnuplot <name>.gp` there");
  }
  std::vector<PairPlot> pairs;
  std::vector<SpeedDifferenceLimits> limits;
  for (const auto &formation : formations) { // every pair in the same pictures
    for (const auto &p : formation.pairs) {
      pairs.push_back(pair_plot(p));
      limits.push_back(p.limits);
    }
  }
  for (const auto &spec : plot_specs(!formations.empty(), with_multibody)) {
    const std::string script = spec.name + ".gp";
    write_text(plots_dir / script,
               plot_script(spec, vehicle_ids, pairs, limits, kComfortJerkLimit_mps3));
    if (gnuplot.empty()) {
      continue;
    }
    std::filesystem::remove(plots_dir / (spec.name + ".png"));
    const int status = run_gnuplot(gnuplot, plots_dir, script);
    if (status == 0 && std::filesystem::exists(plots_dir / (spec.name + ".png"))) {
      pictures.push_back({"plots/" + spec.name + ".png", spec.title});
    } else {
      notes.push_back("picture " + spec.name + ".png: gnuplot failed with status " +
                      std::to_string(status) + " (see plots/gnuplot.log)");
    }
  }
  return pictures;
}

// Removes what an earlier report of the same run folder may have left that this one
// does not write: the pair data files and the per-pair pictures (a report without a
// formation after one with it, or another formation order).
void remove_stale_pair_files(const std::filesystem::path &plots_dir, bool with_formation) {
  std::vector<std::filesystem::path> stale;
  for (const auto &entry : std::filesystem::directory_iterator(plots_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("pair_", 0) == 0 && entry.path().extension() == ".dat") {
      stale.push_back(entry.path());
    }
  }
  if (!with_formation) {
    for (const auto &spec : plot_specs(true)) {
      if (spec.per_pair) {
        stale.push_back(plots_dir / (spec.name + ".gp"));
        stale.push_back(plots_dir / (spec.name + ".png"));
      }
    }
  }
  for (const auto &file : stale) {
    std::filesystem::remove(file);
  }
}

// The members of each formation (vehicle ids, front to back). Every id must be a
// scenario vehicle, in at most one formation; each formation needs two.
std::vector<std::vector<FormationMember>>
formation_members(const std::vector<std::vector<std::string>> &formations,
                  const config::Scenario &scenario, const std::vector<TimeSeries> &series) {
  std::string known;
  for (const auto &v : scenario.vehicles) {
    known += (known.empty() ? "" : ", ") + v.id;
  }
  std::vector<std::vector<FormationMember>> out;
  std::vector<std::string> named;
  for (const auto &ids : formations) {
    std::vector<FormationMember> members;
    for (const auto &id : ids) {
      const auto it = std::find_if(scenario.vehicles.begin(), scenario.vehicles.end(),
                                   [&id](const config::ScenarioVehicle &v) { return v.id == id; });
      if (it == scenario.vehicles.end()) {
        throw InputError(kFormationOption,
                         "vehicle '" + id + "' is not in the scenario (" + known + ")");
      }
      if (std::find(named.begin(), named.end(), id) != named.end()) {
        throw InputError(kFormationOption, "vehicle '" + id + "' is named twice");
      }
      named.push_back(id);
      const auto v = static_cast<std::size_t>(it - scenario.vehicles.begin());
      members.push_back({&scenario.vehicles[v], &series[v]});
    }
    if (members.size() < 2) {
      throw InputError(kFormationOption, "a formation needs at least two vehicles");
    }
    out.push_back(std::move(members));
  }
  return out;
}

// A vehicle the ATS sent elsewhere (orders.csv): alone at the end, its stop is judged at
// the nearest of its orders' destinations (judged_stop: a stabling point, say, or the
// station a unit in service stands at); ended in a formation it was not in at the
// start, not judged (a vehicle parked at the start is never judged).
void judge_stop_of_last_order(VehicleMetrics &m, const std::vector<OrderRow> &orders,
                              const config::ScenarioVehicle &vehicle, const config::Line &line) {
  const OrderRow *last = nullptr;
  for (const auto &o : orders) {
    if (o.vehicle_id == vehicle.id && (last == nullptr || o.revision > last->revision)) {
      last = &o;
    }
  }
  if (last == nullptr || vehicle.parked || last->destination == vehicle.destination_station) {
    return;
  }
  const std::optional<JudgedStop> stop = judged_stop(orders, vehicle, line, m.final_position_m);
  if (last->mode == "ifom" || !stop) {
    m.parked_at_start = true; // "not judged": its journey came from the ATS
    m.stopping_error_m.reset();
    return;
  }
  m.destination_station = stop->destination;
  m.stop_offset_m = 0.0;
  m.stopping_point_m = stop->stopping_point_m;
  if (m.arrival_time_s) {
    m.stopping_error_m = stopping_error_m(m.final_position_m, stop->near_front_m);
  }
}

// The record with its front positions as running chainages (on a circuit position_m +
// lap x length: across the wrap they run on, so gaps, distances and plots difference
// them as on any line); the record itself on other lines.
TimeSeries with_running_positions(TimeSeries series, const config::Line &line) {
  if (!is_circuit(line) || !series.has_column(column::lap)) {
    return series;
  }
  const auto &lap = series.column(column::lap);
  std::vector<std::vector<double>> columns;
  for (const auto &name : series.names()) {
    columns.push_back(series.column(name));
    if (name == column::position) {
      for (std::size_t k = 0; k < lap.size(); ++k) {
        columns.back()[k] += lap[k] * line.length_m;
      }
    }
  }
  return TimeSeries(series.source(), series.names(), std::move(columns));
}

// The rows of a record with from_s <= t < to_s (all columns).
TimeSeries rows_between(const TimeSeries &series, double from_s, double to_s) {
  const auto &time = series.column(column::time);
  const auto first = std::lower_bound(time.begin(), time.end(), from_s) - time.begin();
  const auto last = std::lower_bound(time.begin(), time.end(), to_s) - time.begin();
  std::vector<std::vector<double>> columns;
  for (const auto &name : series.names()) {
    const auto &values = series.column(name);
    columns.emplace_back(values.begin() + first, values.begin() + last);
  }
  return TimeSeries(series.source(), series.names(), std::move(columns));
}

// The member of `formation` whose VOBC failed (a fail-safe record or the launcher's
// faults.csv), if any.
std::optional<std::string> failed_member(const std::optional<FaultSection> &fault,
                                         const std::vector<std::string> &formation) {
  if (!fault) {
    return std::nullopt;
  }
  for (const auto &id : formation) {
    const bool failed =
        std::any_of(fault->fail_safe.begin(), fault->fail_safe.end(),
                    [&id](const FailSafeRow &f) { return f.vehicle_id == id; }) ||
        std::any_of(fault->processes.begin(), fault->processes.end(),
                    [&id](const ProcessFaultRow &p) { return p.process == "vobc." + id; });
    if (failed) {
      return id;
    }
  }
  return std::nullopt;
}

// Table 1 of one formation over the time it existed: the members' records cut to
// [from_s, to_s) (to the end when it lasted to the end), their vehicle and formation
// indices computed on the cut records as for a whole run; empty if a member has no row
// in that time.
std::vector<IndexRow> spell_table_1(const FormationSpell &spell, const config::Scenario &scenario,
                                    const LineGeometry &line, const std::vector<TimeSeries> &series,
                                    double end_s, double jerk_window_s) {
  std::deque<TimeSeries> cut;
  RunReport part;
  std::vector<FormationMember> members;
  const double to_s = spell.to_s >= end_s ? std::numeric_limits<double>::infinity() : spell.to_s;
  for (const auto &id : spell.members) {
    const auto it = std::find_if(scenario.vehicles.begin(), scenario.vehicles.end(),
                                 [&id](const config::ScenarioVehicle &v) { return v.id == id; });
    if (it == scenario.vehicles.end()) {
      return {};
    }
    const auto v = static_cast<std::size_t>(it - scenario.vehicles.begin());
    cut.push_back(rows_between(series[v], spell.from_s, to_s));
    if (cut.back().rows() < 2) {
      return {};
    }
    part.vehicles.push_back(compute_vehicle_metrics(cut.back(), *it, scenario.controller_of(*it),
                                                    line, jerk_window_s,
                                                    scenario.stop_offset_m(id)));
    members.push_back({&*it, &cut.back()});
  }
  part.formations.push_back(
      compute_formation_metrics(members, scenario.controller, scenario.environment));
  return table1_rows(part);
}

// The service section's content: headways, energy, formations with their Table 1,
// passengers, and the time-distance diagram (drawn into plots/).
ServiceReport service_report(const std::filesystem::path &run_dir, const config::Scenario &scenario,
                             const LineGeometry &line, const std::vector<TimeSeries> &series,
                             const RunReport &report, const std::vector<OrderRow> &orders,
                             const std::optional<OperationRecord> &operation,
                             std::vector<std::string> &notes) {
  ServiceReport service;
  double start_s = std::numeric_limits<double>::infinity();
  double end_s = -std::numeric_limits<double>::infinity();
  for (const auto &s : series) {
    const auto &time = s.column(column::time);
    if (!time.empty()) {
      start_s = std::min(start_s, time.front());
      end_s = std::max(end_s, time.back());
    }
  }
  for (std::size_t v = 0; v < series.size(); ++v) {
    service.vehicle_ids.push_back(scenario.vehicles[v].id);
    service.energy.push_back(report.vehicles[v].energy);
  }
  service.operation_recorded = operation.has_value();
  if (operation) {
    service.capacity = capacity_summary(*operation, end_s);
    service.decisions = operation->decisions;
  }
  service.headways =
      headway_rows(scenario.line, service.vehicle_ids, series, orders, scenario.formations);
  service.formations =
      formation_spells(orders, scenario.formations, service.vehicle_ids, start_s, end_s);
  for (auto &spell : service.formations) {
    spell.table_1 = spell_table_1(spell, scenario, line, series, end_s, report.jerk_window_s);
  }
  service.stops = read_stops(run_dir);
  service.platforms = read_platforms(run_dir);
  if (service.stops) {
    service.passenger_km = passenger_km(*service.stops, service.vehicle_ids, series);
  }
  const std::filesystem::path plots_dir = run_dir / "plots";
  const std::string script =
      write_time_distance_plot(plots_dir, scenario.line, service.vehicle_ids, series);
  const std::filesystem::path gnuplot = find_on_path(kGnuplot);
  std::filesystem::remove(plots_dir / "time_distance.png");
  if (!gnuplot.empty() && run_gnuplot(gnuplot, plots_dir, script) == 0 &&
      std::filesystem::exists(plots_dir / "time_distance.png")) {
    service.diagram_picture = "plots/time_distance.png";
  } else if (!gnuplot.empty()) {
    notes.push_back("picture time_distance.png: gnuplot failed (see plots/gnuplot.log)");
  }
  return service;
}

} // namespace

ReportFiles make_report(const ReportOptions &options) {
  const std::filesystem::path &run_dir = options.run_dir;
  if (!std::filesystem::is_directory(run_dir)) {
    throw InputError(run_dir.string(), "not a run folder (no such directory)");
  }
  if (!(options.jerk_window_s >= 0.0)) {
    throw InputError(run_dir.string(), "the jerk window must be >= 0 s");
  }
  const config::Scenario scenario = config::load_scenario(options.scenario_file);
  const LineGeometry line(scenario.line);

  RunReport report;
  report.scenario_name = scenario.name;
  report.scenario_description = scenario.description;
  report.run_status = read_status(run_dir);
  report.period_s = scenario.period_s;
  report.jerk_window_s = options.jerk_window_s;

  const std::vector<OrderRow> orders = read_orders(run_dir);
  std::vector<TimeSeries> series;
  std::vector<std::string> vehicle_ids;
  for (const auto &vehicle : scenario.vehicles) {
    const std::filesystem::path csv = run_dir / "vehicles" / (vehicle.id + ".csv");
    if (!std::filesystem::exists(csv)) {
      throw InputError(csv.string(), "missing: no recorded series for vehicle " + vehicle.id);
    }
    series.push_back(with_running_positions(TimeSeries::read_csv(csv), scenario.line));
    report.vehicles.push_back(
        compute_vehicle_metrics(series.back(), vehicle, scenario.controller_of(vehicle), line,
                                options.jerk_window_s, scenario.stop_offset_m(vehicle.id)));
    judge_stop_of_last_order(report.vehicles.back(), orders, vehicle, scenario.line);
    vehicle_ids.push_back(vehicle.id);
  }

  std::vector<std::vector<std::string>> formations = options.formations;
  report.formation_source = kFormationOption;
  if (formations.empty()) {
    for (const auto &f : scenario.formations) {
      formations.push_back(f.members);
    }
    report.formation_source = kScenarioSource;
  }
  auto &notes = report.notes;
  // A formation is evaluated while it stays one: the ATS may split it (orders.csv).
  std::deque<TimeSeries> until_split; // the members' records up to the split
  auto all_members = formation_members(formations, scenario, series);
  const auto fault = read_fault_section(run_dir, scenario, series);
  for (std::size_t f = 0; f < formations.size(); ++f) {
    auto &members = all_members[f];
    auto split = decoupled_at(orders, formations[f]);
    std::string reason = "left it (an ATS order, operation/orders.csv)";
    if (const auto failed = failed_member(fault, formations[f]);
        failed && (!split || fault->fault_time_s < split->time_s)) {
      split = Decoupling{fault->fault_time_s, *failed};
      reason = "failed (the report's fault section)";
    }
    if (split) {
      for (auto &member : members) {
        until_split.push_back(
            rows_between(*member.series, -std::numeric_limits<double>::infinity(), split->time_s));
        member.series = &until_split.back();
      }
      std::ostringstream note;
      note << "formation (" << join_ids(formations[f]) << "): its indices cover t < "
           << split->time_s << " s; then " << split->vehicle_id << " " << reason
           << " and it was no longer one formation";
      notes.push_back(note.str());
    }
    report.formations.push_back(
        compute_formation_metrics(members, scenario.controller, scenario.environment));
  }

  if (fault) {
    report.fault_markdown = fault_markdown(*fault);
    report.fault_json = fault_json(*fault);
  }
  if (report.run_status.rfind(kCompletedStatus, 0) != 0) { // "completed with faults: ..." too
    notes.push_back("the run did not complete (status: " + report.run_status +
                    "): the indices cover the recorded part only");
  }
  const bool multibody = std::all_of(report.vehicles.begin(), report.vehicles.end(),
                                     [](const VehicleMetrics &m) { return m.overturning; });
  if (multibody) {
    notes.push_back("overturning coefficient D (Eq. 11, limit 0.8): from the plant's 12-DOF "
                    "multibody model, D = (P2 - P1) / (P2 + P1) of each bogie's running tyres "
                    "(P2 the load-increase side), the larger of the two bogies; the record "
                    "samples it every step (docs/equations.md, \"Multibody model\")");
    notes.push_back("ride comfort: ISO 2631-1 frequency-weighted r.m.s. over the whole record "
                    "(W_d lateral and longitudinal, W_k vertical, car body at its centre of "
                    "gravity), vibration total value a_v with k = 1 and the standard's comfort "
                    "reactions (Annex C); the quasi-static curving acceleration lies mostly "
                    "below the 0.4 Hz band limit");
  } else {
    notes.push_back("overturning coefficient D (Eq. 11, limit 0.8) and ride comfort: not "
                    "computed (the recorded series carries no multibody columns); no picture of "
                    "Fig. 10");
  }
  if (!report.formations.empty()) {
    notes.push_back("formation indices (Eq. 2-10, 24-25, string stability): formulas and "
                    "readings of the paper in docs/evaluation.md");
  }
  for (const auto &f : report.formations) {
    const std::string name = "formation led by " + f.order.front();
    if (f.rows_not_common > 0) {
      notes.push_back(name + ": the members' records share " + std::to_string(f.common_rows) +
                      " instants (" + std::to_string(f.rows_not_common) +
                      " rows of some member are at other times); the pair indices cover the "
                      "shared instants only");
    }
    if (!f.braking_start_s) {
      notes.push_back(name + ": the record holds no final braking of the leader; t_k is "
                             "judged up to the end of the record");
    }
  }
  if (report.formations.empty()) {
    notes.push_back("no formation in this run: the pair indices K_vij, D_vij, t_k and the "
                    "string stability do not apply");
  }
  notes.push_back("jerk: the recorded acceleration is smoothed by a centred moving average "
                  "over " +
                  fixed(options.jerk_window_s, kSettingDecimals) +
                  " s, then differenced between steps; the 0.75 m/s^3 limit applies to the "
                  "maximum |da/dt|");
  notes.push_back("Eq. 12 as written (integral of |da/dt| dt) has the unit m/s^2 and is the "
                  "total variation of the smoothed acceleration; it has no limit of its own");
  notes.push_back("stopping accuracy +/- " + fixed(kStoppingAccuracy_m, kSettingDecimals) +
                  " m: a common metro ATO requirement, not given by the paper");
  notes.push_back("permitted speed: the most restrictive limit over [front - length, front] "
                  "from the line file, computed independently of the VOBC");
  for (const auto &m : report.vehicles) {
    if (m.emergency.count > 0) {
      notes.push_back(m.vehicle_id + ": the emergency brake acted (first at t = " +
                      fixed(*m.emergency.first_time_s, kSettingDecimals) +
                      " s); its deceleration and jerk are in that vehicle's maxima");
    }
    if (!m.arrival_time_s) {
      notes.push_back(m.vehicle_id + ": did not come to a final stop within the record; no "
                                     "stopping error");
    }
  }

  const std::filesystem::path plots_dir = run_dir / "plots";
  std::filesystem::create_directories(plots_dir);
  for (std::size_t v = 0; v < series.size(); ++v) {
    write_plot_data(plots_dir, series[v], report.vehicles[v]);
  }
  remove_stale_pair_files(plots_dir, !report.formations.empty());
  for (const auto &f : report.formations) {
    for (const auto &p : f.pairs) {
      write_pair_plot_data(plots_dir, p);
    }
  }
  report.pictures = draw_pictures(run_dir, vehicle_ids, report.formations, multibody, notes);
  const auto operation = read_operation(run_dir);
  std::string capacity_picture;
  if (operation) {
    const std::string script = write_operation_plot(plots_dir, *operation);
    const std::filesystem::path gnuplot = find_on_path(kGnuplot);
    if (!gnuplot.empty() && run_gnuplot(gnuplot, plots_dir, script) == 0) {
      capacity_picture = "plots/capacity_demand.png";
    } else if (!gnuplot.empty()) {
      notes.push_back("picture capacity_demand.png: gnuplot failed (see plots/gnuplot.log)");
    }
    report.operation_markdown = operation_markdown(*operation, capacity_picture);
    report.operation_json = operation_json(*operation);
  }
  if (has_service(scenario, run_dir)) {
    ServiceReport service =
        service_report(run_dir, scenario, line, series, report, orders, operation, notes);
    service.capacity_picture = capacity_picture;
    report.service_markdown = service_markdown(service);
    report.service_json = service_json(service);
  }

  ReportFiles files;
  files.markdown = run_dir / "report.md";
  files.json = run_dir / "report.json";
  files.pictures_drawn =
      report.pictures.size() == plot_specs(!report.formations.empty(), multibody).size();
  write_text(files.markdown, markdown_report(report));
  write_text(files.json, json_report(report));
  return files;
}

} // namespace ifom::report
