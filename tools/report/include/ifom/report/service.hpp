// The day's service in a run's report (issue 15): capacity against demand per
// direction, headway regularity per station platform, vehicle-km and energy, the mode
// decisions in brief, every formation that existed with its Table 1 over its time, the
// passengers (operation/stops.csv and platforms.csv, the ATS's passenger model) and the
// time-distance diagram. Computed from the recordings (vehicles/<ID>.csv, operation/*.csv)
// and the scenario only; pure apart from the file reading and writing.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/json.hpp"
#include "ifom/report/operation.hpp"
#include "ifom/report/report.hpp"
#include "ifom/report/time_series.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ifom::report {

// A unit whose front stands within this distance of a station's stopping point when it
// starts stands at that station: 10 x the 0.5 m stopping accuracy, well under a vehicle's
// length, so a unit held behind another one at the platform is not taken for a stop [m].
inline constexpr double kAtStationTolerance_m = 5.0;

// Whether the run has a service: a scenario vehicle with service_until_s, or the ATS's
// operation/stops.csv in the run folder.
bool has_service(const config::Scenario &scenario, const std::filesystem::path &run_dir);

// Whether vehicle_id follows another member of a formation at time_s (a formation counts
// as one unit, its leader): by the latest of its orders effective at or before time_s
// (mode ifom, position > 0); before its first order (or without orders) by the scenario's
// formations (not the first member).
bool follows_at(const std::vector<OrderRow> &orders,
                const std::vector<config::Formation> &formations, const std::string &vehicle_id,
                double time_s);

// A unit leaving a station's stopping point (standstill there, then v > the standstill
// threshold).
struct Departure {
  double time_s{}; // first row moving [s]
  std::string vehicle_id;
};

// The regularity of the departures from one station platform (a station of the line:
// on a two-track line A-up, ..., A-down).
struct HeadwayRow {
  std::string station_id;
  std::string direction;              // up (+1) or down (-1), station_direction
  std::vector<Departure> departures;  // in time order
  std::optional<double> mean_s;       // mean headway, none with fewer than 2 departures [s]
  std::optional<double> cv;           // population std / mean [-], none as mean_s
  std::optional<double> min_s, max_s; // shortest and longest headway [s]
};

// One row per station of the line, in the line's order. series: the vehicles' records
// with running chainages, in the order of ids.
std::vector<HeadwayRow> headway_rows(const config::Line &line, const std::vector<std::string> &ids,
                                     const std::vector<TimeSeries> &series,
                                     const std::vector<OrderRow> &orders,
                                     const std::vector<config::Formation> &formations);

// Capacity against demand of one direction over the judgments (capacity.csv): each row's
// values hold until the direction's next row (the last one's until the run's end).
struct CapacitySummary {
  std::string direction;
  double covered_s{};                    // from the first judgment to the end [s]
  double mean_capacity_pph{};            // time mean [passengers/h]
  std::optional<double> mean_demand_pph; // time mean while a forecast was in force
  double forecast_s{};                   // time with a forecast in force [s]
  double short_s{};                      // time with capacity < demand [s]
};
std::vector<CapacitySummary> capacity_summary(const OperationRecord &record, double end_s);

// A formation as it existed between two orders: its id, members front to back (by the
// orders' positions) and its time span [from_s, to_s] (to_s: the next order that changed
// it, or the end of the records). Membership at a time: each vehicle's latest order
// effective then (mode ifom), before its first order the scenario's formations.
struct FormationSpell {
  std::string id;
  std::vector<std::string> members;
  double from_s{};
  double to_s{};
  std::vector<IndexRow> table_1; // Table 1 over [from_s, to_s] (filled by the run report)
};
std::vector<FormationSpell> formation_spells(const std::vector<OrderRow> &orders,
                                             const std::vector<config::Formation> &formations,
                                             const std::vector<std::string> &ids, double start_s,
                                             double end_s);

// One row of operation/stops.csv (records::kStopColumns).
struct StopRow {
  double time_s{};
  std::string vehicle_id;
  std::string unit_id;
  std::string station_id;
  std::string direction;
  double alighted{}, boarded{}, on_board{}, load_kg{}, dwell_s{}, held_s{}, early_s{};
  double waiting_after{}, left_behind{};
};
// One row of operation/platforms.csv (records::kPlatformColumns).
struct PlatformRow {
  std::string station_id;
  std::string direction;
  double arrived{}, boarded{}, alighted{}, left_behind{}, waiting_end{};
  double mean_wait_s{}, p95_wait_s{};
};
// The run folder's records; none if the file is absent (not recorded in this run).
// Throws InputError naming the file and line on a malformed record.
std::optional<std::vector<StopRow>> read_stops(const std::filesystem::path &run_dir);
std::optional<std::vector<PlatformRow>> read_platforms(const std::filesystem::path &run_dir);

// Passenger-km: per vehicle its stops in time order; the passengers on board after each
// stop x the distance its front runs from there to its next stop (after the last one: to
// the end of its record), from its record's running chainage at the stops' times.
// series in the order of ids; a stop of a vehicle not in ids is bad input [passenger-km].
double passenger_km(const std::vector<StopRow> &stops, const std::vector<std::string> &ids,
                    const std::vector<TimeSeries> &series);

// The section's inputs gathered by the run report.
struct ServiceReport {
  std::vector<CapacitySummary> capacity; // empty: no capacity.csv
  std::vector<DecisionRow> decisions;
  bool operation_recorded{false}; // capacity.csv and decisions.csv present
  std::vector<HeadwayRow> headways;
  std::vector<std::string> vehicle_ids;
  std::vector<EnergySummary> energy; // per vehicle, in the order of vehicle_ids
  std::vector<FormationSpell> formations;
  std::optional<std::vector<StopRow>> stops;
  std::optional<std::vector<PlatformRow>> platforms;
  std::optional<double> passenger_km; // with stops
  std::string capacity_picture;       // relative to the run folder, empty if not drawn
  std::string diagram_picture;        // likewise
};

std::string service_markdown(const ServiceReport &service);
json::Json service_json(const ServiceReport &service);

// The time-distance diagram: writes time_distance_<ID>.dat (time_s distance_m: the
// front's distance from the line's start, the UP track's chainage x) per vehicle and
// time_distance.gp into plots_dir; returns the script's name. On a two-track line UP and DOWN map
// to x (a unit going up rises, one going down falls) and a turning loop to a hump beyond its
// terminal: the distance run into the loop, up to half its length, then back (physical_chainage_m);
// the stations are horizontal lines with their names. One row a second of the records.
std::string write_time_distance_plot(const std::filesystem::path &plots_dir,
                                     const config::Line &line, const std::vector<std::string> &ids,
                                     const std::vector<TimeSeries> &series);
// The diagram's distance of main track chainage p_m (see above) [m].
double diagram_distance_m(const config::Line &line, double p_m);

} // namespace ifom::report
