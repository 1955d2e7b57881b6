#include "ifom/common/scenario_loader.hpp"

#include "ifom/common/line_pieces.hpp"
#include "load_v2v_channel.hpp"
#include "loader_common.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace ifom::config {

namespace fs = std::filesystem;
using detail::Bounds;
using detail::contains_id;
using detail::MapReader;
using detail::non_negative;
using detail::number_text;
using detail::positive;
using detail::read_id;
using detail::referenced_file;

namespace {

// ------------------------------------------------------------------ scenario vehicles

constexpr const char *profile_words[] = {"speed_curve", "ato"};

DrivingProfile read_profile(const MapReader &r) {
  return r.choice("profile", {profile_words[0], profile_words[1]}) == 0
             ? DrivingProfile::speed_curve
             : DrivingProfile::ato;
}

std::string profile_name(DrivingProfile profile) {
  return profile_words[profile == DrivingProfile::speed_curve ? 0 : 1];
}

const Station *station_named(const Line &line, const std::string &id) {
  const auto it = std::find_if(line.stations.begin(), line.stations.end(),
                               [&id](const Station &st) { return st.id == id; });
  return it == line.stations.end() ? nullptr : &*it;
}

// The formations: unique ids, members that are scenario vehicles, each vehicle in at
// most one formation and named once, 2..max_formation_size members.
std::vector<Formation> read_formations(const std::vector<MapReader> &items,
                                       const std::vector<std::string> &vehicle_ids,
                                       const ControllerParams &controller) {
  std::vector<Formation> formations;
  std::map<std::string, std::string> formation_of; // vehicle id -> formation id
  for (const auto &r : items) {
    Formation f;
    f.id = read_id(r, "id");
    if (contains_id(formations, f.id)) {
      r.fail("id", "duplicate formation id '" + f.id + "'");
    }
    f.members = r.strings("members");
    const auto size = static_cast<int>(f.members.size());
    if (size < 2 || size > controller.max_formation_size) {
      r.fail("members", "a formation has 2 to " + std::to_string(controller.max_formation_size) +
                            " vehicles (max_formation_size of " + controller.source_file +
                            "), got " + std::to_string(size));
    }
    for (std::size_t k = 0; k < f.members.size(); ++k) {
      const std::string key = "members[" + std::to_string(k) + "]";
      const std::string &id = f.members[k];
      if (std::find(vehicle_ids.begin(), vehicle_ids.end(), id) == vehicle_ids.end()) {
        r.fail(key, "unknown vehicle '" + id + "' (not in vehicles)");
      }
      const auto k_offset = static_cast<std::ptrdiff_t>(k);
      if (std::find(f.members.begin(), f.members.begin() + k_offset, id) !=
          f.members.begin() + k_offset) {
        r.fail(key, "vehicle '" + id + "' is named twice");
      }
      if (const auto other = formation_of.find(id); other != formation_of.end()) {
        r.fail(key, "vehicle '" + id + "' is already a member of formation '" + other->second +
                        "' (a vehicle is in at most one formation)");
      }
    }
    for (const auto &id : f.members) {
      formation_of[id] = f.id;
    }
    formations.push_back(std::move(f));
  }
  return formations;
}

// The parameter files the vehicles name, each loaded once.
struct VehicleFiles {
  std::map<fs::path, VehicleParams> vehicles;
  std::map<fs::path, ControllerParams> controllers;
};

// A vehicle's own fields: its vehicle file, its own controller file if it names one,
// load and emergency stop.
ScenarioVehicle read_vehicle(const MapReader &r, const std::string &id, const Scenario &s,
                             VehicleFiles &files) {
  ScenarioVehicle v;
  v.id = id;
  const fs::path vehicle_path = referenced_file(r, "vehicle");
  auto cached = files.vehicles.find(vehicle_path);
  if (cached == files.vehicles.end()) {
    cached = files.vehicles.emplace(vehicle_path, load_vehicle_params(vehicle_path)).first;
  }
  v.params = cached->second;
  if (r.has("controller")) {
    const fs::path controller_path = referenced_file(r, "controller");
    auto controller = files.controllers.find(controller_path);
    if (controller == files.controllers.end()) {
      controller =
          files.controllers.emplace(controller_path, load_controller_params(controller_path)).first;
    }
    v.controller = controller->second;
  }
  // The line's two wheel lines run under the vehicle's running tyres.
  const double tyre_spacing_m = 2.0 * v.params.multibody.running_tyre_half_spacing_m;
  constexpr double spacing_tolerance_m = 1e-9;
  if (std::abs(tyre_spacing_m - s.line.running_surface.wheel_line_spacing_m) >
      spacing_tolerance_m) {
    r.fail("vehicle", "its running tyres are " + number_text(tyre_spacing_m) +
                          " m apart (2 x running_tyre_half_spacing_m of " + v.params.source_file +
                          "), the wheel lines of " + s.line.source_file + " " +
                          number_text(s.line.running_surface.wheel_line_spacing_m) +
                          " m (running_surface.wheel_line_spacing_m)");
  }
  // The vehicle may run the line's tightest curve.
  const auto tightest =
      std::min_element(s.line.curves.begin(), s.line.curves.end(),
                       [](const Curve &a, const Curve &b) { return a.radius_m < b.radius_m; });
  if (tightest != s.line.curves.end() && tightest->radius_m < v.params.min_curve_radius_m) {
    r.fail("vehicle", "its min_curve_radius_m " + number_text(v.params.min_curve_radius_m) +
                          " m (" + v.params.source_file + ") is more than the radius " +
                          number_text(tightest->radius_m) + " m of the curve at " +
                          number_text(tightest->start_m) + "-" + number_text(tightest->end_m) +
                          " m of " + s.line.source_file);
  }
  v.load_kg = r.number("load_kg", non_negative);
  if (v.load_kg > v.params.max_payload_kg) {
    r.fail("load_kg", "must be <= " + number_text(v.params.max_payload_kg) +
                          " (max_payload_kg of " + v.params.source_file + "), got " +
                          number_text(v.load_kg));
  }
  if (r.has("emergency_stop_at_s")) {
    v.emergency_stop_at_s =
        r.number("emergency_stop_at_s", Bounds{0.0, s.duration_s, false, false});
  }
  if (r.has("service_until_s")) {
    if (!s.supervision) {
      r.fail("service_until_s", "needs the scenario's supervision parameters: the ATS "
                                "dispatches a vehicle in service");
    }
    v.service_until_s = r.number("service_until_s", Bounds{0.0, s.duration_s, false, false});
  }
  return v;
}

// The key that parks a vehicle: parked_at (a stabling point) or parked_at_m.
std::string parked_key(const MapReader &r) {
  return r.has("parked_at") ? "parked_at" : "parked_at_m";
}

// A vehicle parked (INACTIVE) at the start: it stands with its front at parked_at_m on
// the main track, or at the stopping point of stabling point parked_at on its side
// track, until the ATS dispatches it; it has no journey of its own.
void read_parked(const MapReader &r, const Scenario &s, const Formation *formation,
                 ScenarioVehicle &v) {
  const std::string key = parked_key(r);
  if (key == "parked_at" && r.has("parked_at_m")) {
    r.fail("parked_at_m", "not allowed together with parked_at: give a stabling point "
                          "(parked_at) or a chainage on the main track (parked_at_m), not both");
  }
  if (formation != nullptr) {
    r.fail(key, "a member of formation '" + formation->id + "' cannot be parked");
  }
  for (const char *journey_key :
       {"start_station", "start_m", "destination_station", "departure_time_s", "profile",
        "speed_curve", "emergency_stop_at_s", "service_until_s"}) {
    if (r.has(journey_key)) {
      r.fail(journey_key,
             "not allowed for a parked vehicle (" + key + "): the ATS gives its journey");
    }
  }
  v.parked = true;
  if (key == "parked_at_m") {
    v.initial_track_id = s.line.main_track_id;
    v.initial_position_m =
        r.number("parked_at_m", Bounds{v.params.length_m, s.line.length_m, false, false});
    return;
  }
  const std::string id = r.string("parked_at");
  const StablingPoint *point = s.line.stabling_point(id);
  if (point == nullptr) {
    r.fail("parked_at", "unknown stabling point '" + id + "' (not in stabling_points of " +
                            s.line.source_file + ")");
  }
  const Track *track = s.line.track(point->track_id);
  const double rear_m = point->stopping_point_m - v.params.length_m;
  if (rear_m < track->start_m) {
    r.fail("parked_at", "vehicle '" + v.id + "' (" + number_text(v.params.length_m) +
                            " m) does not fit at stabling point '" + id +
                            "': its rear would be at " + number_text(rear_m) +
                            " m, before the start " + number_text(track->start_m) + " m of track " +
                            track->id);
  }
  v.initial_track_id = point->track_id;
  v.initial_position_m = point->stopping_point_m;
}

// The gap between two vehicles standing on one track, from the rear of the one ahead
// to the front of the one behind; < 0 where they overlap. On a two-track line's main
// track (a circuit of length_m) also across the join of LOOP-A and UP [m].
double start_gap_m(const ScenarioVehicle &a, const ScenarioVehicle &b, const Line &line) {
  const auto gap = [&](double shift_m) {
    return std::max(a.initial_position_m - a.params.length_m - (b.initial_position_m + shift_m),
                    b.initial_position_m + shift_m - b.params.length_m - a.initial_position_m);
  };
  double gap_m = gap(0.0);
  if (!line.pieces.empty() && a.initial_track_id == line.main_track_id) {
    gap_m = std::min({gap_m, gap(line.length_m), gap(-line.length_m)});
  }
  return gap_m;
}

// No two vehicles stand on the same stretch of the same track at the start, nor closer
// than L_safe (the larger safety_margin_m of their controllers, Eq. 9 at standstill);
// vehicles on different
// tracks (a depot's stabling points beside the main track) do not meet. The later
// vehicle of the file is the one reported.
void check_start_spacing(const std::vector<MapReader> &items,
                         const std::vector<ScenarioVehicle> &vehicles, const Scenario &s) {
  for (std::size_t j = 0; j < vehicles.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const ScenarioVehicle &a = vehicles[j];
      const ScenarioVehicle &b = vehicles[i];
      if (a.initial_track_id != b.initial_track_id) {
        continue;
      }
      const double l_safe_m =
          std::max(s.controller_of(a).safety_margin_m, s.controller_of(b).safety_margin_m);
      const double gap_m = start_gap_m(a, b, s.line);
      if (gap_m >= l_safe_m) {
        continue;
      }
      const std::string other =
          "vehicle '" + b.id + "' (" + number_text(b.initial_position_m - b.params.length_m) +
          " to " + number_text(b.initial_position_m) + " m on " + a.initial_track_id + ")";
      const std::string key = a.parked                  ? parked_key(items[j])
                              : items[j].has("start_m") ? "start_m"
                                                        : "start_station";
      if (gap_m < 0.0) {
        items[j].fail(key, "vehicle '" + a.id + "' would stand on " + other);
      }
      items[j].fail(key, "vehicle '" + a.id + "' would stand " + number_text(gap_m) + " m from " +
                             other + ", closer than L_safe (safety_margin_m " +
                             number_text(l_safe_m) + " m of the controllers)");
    }
  }
}

// The journey of a vehicle that drives on its own (alone or leading a formation):
// stations, departure, profile and speed curve, each checked against the line.
// The journey starts at a station's stopping point (start_station) or at a chainage of
// the main track (start_m, the front, in [length, line length]), never both.
void read_journey(const MapReader &r, const Scenario &s, ScenarioVehicle &v) {
  std::string start_text;
  if (r.has("start_m")) {
    if (r.has("start_station")) {
      r.fail("start_m", "not allowed together with start_station: give a station "
                        "(start_station) or a chainage on the main track (start_m), not both");
    }
    v.initial_position_m =
        r.number("start_m", Bounds{v.params.length_m, s.line.length_m, false, false});
    start_text = "start chainage " + number_text(v.initial_position_m) + " m";
  } else {
    v.start_station = r.string("start_station");
    const Station *start = station_named(s.line, v.start_station);
    if (start == nullptr) {
      r.fail("start_station",
             "unknown station '" + v.start_station + "' (not in " + s.line.source_file + ")");
    }
    v.initial_position_m = start->stopping_point_m;
    start_text = "start station '" + v.start_station + "'";
  }
  v.destination_station = r.string("destination_station");
  const Station *destination = station_named(s.line, v.destination_station);
  if (destination == nullptr) {
    r.fail("destination_station",
           "unknown station '" + v.destination_station + "' (not in " + s.line.source_file + ")");
  }
  // On a circuit every other station lies ahead, within a lap.
  if (distance_ahead_m(s.line, v.initial_position_m, destination->stopping_point_m, 0.0) <= 0.0) {
    r.fail("destination_station", "station '" + v.destination_station + "' is not ahead of " +
                                      start_text + " in the running direction");
  }
  v.departure_time_s = r.number("departure_time_s", non_negative);
  if (v.departure_time_s >= s.duration_s) {
    r.fail("departure_time_s", "must be < duration_s (" + number_text(s.duration_s) + "), got " +
                                   number_text(v.departure_time_s));
  }
  v.profile = read_profile(r);
  if (v.profile == DrivingProfile::speed_curve) {
    v.speed_curve = load_speed_curve(referenced_file(r, "speed_curve"));
    const auto fastest =
        std::max_element(v.speed_curve.speed_mps.begin(), v.speed_curve.speed_mps.end());
    if (*fastest > v.params.max_speed_mps) {
      const auto i = static_cast<std::size_t>(fastest - v.speed_curve.speed_mps.begin());
      r.fail("speed_curve", "speed " + number_text(*fastest) + " m/s at time " +
                                number_text(v.speed_curve.time_s[i]) +
                                " s exceeds the vehicle's max_speed_mps " +
                                number_text(v.params.max_speed_mps));
    }
    double covered_m = 0.0; // the curve's integral, trapezoidal like its interpolation
    const SpeedCurve &c = v.speed_curve;
    for (std::size_t i = 1; i < c.time_s.size(); ++i) {
      covered_m += 0.5 * (c.speed_mps[i - 1] + c.speed_mps[i]) * (c.time_s[i] - c.time_s[i - 1]);
    }
    const double needed_m =
        distance_ahead_m(s.line, v.initial_position_m, destination->stopping_point_m, 0.0);
    if (covered_m < needed_m) {
      r.fail("speed_curve", "the curve covers " + number_text(covered_m) + " m, less than the " +
                                number_text(needed_m) + " m from " +
                                (v.start_station.empty() ? start_text : v.start_station) + " to " +
                                v.destination_station +
                                " (it must run beyond the stopping point; the station braking "
                                "curve cuts it)");
    }
  } else if (r.has("speed_curve")) {
    r.fail("speed_curve", "only allowed with profile speed_curve (profile is ato)");
  }
}

// A follower's journey is its leader's: each key may be omitted and, if given, must
// hold the leader's value. It drives no profile of its own, so it has no speed curve.
void take_leaders_journey(const MapReader &r, const Formation &formation,
                          const ScenarioVehicle &leader, ScenarioVehicle &v) {
  const auto check = [&](const std::string &key, bool equal, const std::string &leaders,
                         const std::string &got) {
    if (!equal) {
      r.fail(key, "must equal the leader's " + leaders + ", got " + got + ": " + v.id +
                      " follows " + leader.id + " in formation " + formation.id +
                      " and takes its journey (omit the key or give the leader's value)");
    }
  };
  if (r.has("start_station")) {
    const std::string got = r.string("start_station");
    check("start_station", got == leader.start_station, "'" + leader.start_station + "'",
          "'" + got + "'");
  }
  if (r.has("destination_station")) {
    const std::string got = r.string("destination_station");
    check("destination_station", got == leader.destination_station,
          "'" + leader.destination_station + "'", "'" + got + "'");
  }
  if (r.has("departure_time_s")) {
    const double got = r.number("departure_time_s");
    check("departure_time_s", got == leader.departure_time_s, number_text(leader.departure_time_s),
          number_text(got));
  }
  if (r.has("profile")) {
    const DrivingProfile got = read_profile(r);
    check("profile", got == leader.profile, profile_name(leader.profile), profile_name(got));
  }
  if (r.has("start_m")) {
    r.fail("start_m", "not allowed for a formation follower (" + v.id + " follows " + leader.id +
                          " in formation " + formation.id + " and stands behind the member ahead)");
  }
  if (r.has("service_until_s")) {
    r.fail("service_until_s", "not allowed for a formation follower (" + v.id + " follows " +
                                  leader.id + " in formation " + formation.id +
                                  "; a formation is in service through its leader)");
  }
  if (r.has("speed_curve")) {
    r.fail("speed_curve", "not allowed for a formation follower (" + v.id + " follows " +
                              leader.id + " in formation " + formation.id +
                              "; only the leader drives the profile)");
  }
  v.start_station = leader.start_station;
  v.destination_station = leader.destination_station;
  v.departure_time_s = leader.departure_time_s;
  v.profile = leader.profile;
}

// Fails unless `seconds` (the parameter `field` of `file`) is a whole multiple, at least
// one, of `unit_s` (`unit_name`).
void check_whole_multiple(const std::string &file, const std::string &field, double seconds,
                          double unit_s, const std::string &unit_name) {
  const double multiple = seconds / unit_s;
  constexpr double multiple_tolerance = 1e-9;
  if (std::round(multiple) < 1.0 ||
      std::abs(multiple - std::round(multiple)) > multiple_tolerance * std::max(1.0, multiple)) {
    throw ConfigError(file, field,
                      "must be a whole multiple of " + unit_name + " (" + number_text(unit_s) +
                          " s), got " + number_text(seconds) + " s");
  }
}

// The plan's fleet is the scenario's, and a full vehicle is within every vehicle's payload.
void check_service_fleet(const MapReader &root, const ServicePlan &plan, const Scenario &s) {
  const int fleet = plan.up.fleet_at_start + plan.down.fleet_at_start;
  if (fleet > static_cast<int>(s.vehicles.size())) {
    root.fail("service_plan", "the plan puts " + std::to_string(fleet) +
                                  " vehicles in service at the start (fleet_at_start up and "
                                  "down of " +
                                  plan.source_file + "), more than the scenario's " +
                                  std::to_string(s.vehicles.size()));
  }
  const double full_kg = plan.params.capacity_pax() * plan.params.mass_per_passenger_kg;
  for (const auto &v : s.vehicles) {
    if (full_kg > v.params.max_payload_kg) {
      root.fail("service_plan", "a full vehicle of " + plan.source_file +
                                    ", (seated_pax + standing_pax) x mass_per_passenger_kg = " +
                                    number_text(full_kg) + " kg, exceeds max_payload_kg " +
                                    number_text(v.params.max_payload_kg) + " of vehicle '" + v.id +
                                    "' (" + v.params.source_file + ")");
    }
  }
}

// The scenario's injected faults (docs/configuration.md, "Scenario file"): each at a
// whole step after step 0 and before the end, of the ATS, the OC or a vehicle's VOBC or
// plant, one per process (a plant's ends the run: docs/design.md, "Faults"; the ATS's
// and the OC's at their first cycle at or after it).
std::vector<InjectedFault> read_faults(const MapReader &root, const Scenario &s) {
  std::vector<InjectedFault> faults;
  for (const auto &r : root.maps("faults", {"at_s", "process", "kind"}, false)) {
    InjectedFault fault;
    fault.at_s = r.number("at_s", Bounds{0.0, s.duration_s, true, true});
    check_whole_multiple(r.file(), r.field("at_s"), fault.at_s, s.period_s,
                         "period_s of " + s.source_file);
    fault.step = static_cast<std::uint32_t>(std::llround(fault.at_s / s.period_s));
    fault.process = r.string("process");
    std::string id;
    for (const std::string prefix : {"vobc.", "plant."}) {
      if (fault.process.rfind(prefix, 0) == 0) {
        id = fault.process.substr(prefix.size());
      }
    }
    if (fault.process != "oc" && fault.process != "ats" &&
        std::none_of(s.vehicles.begin(), s.vehicles.end(),
                     [&id](const ScenarioVehicle &v) { return v.id == id; })) {
      r.fail("process", "must be ats, oc, or vobc.<id> or plant.<id> of a vehicle of the "
                        "scenario, got '" +
                            fault.process +
                            "' (a VOBC's death the others survive, the ATS and the OC are "
                            "restarted, a plant's ends the run)");
    }
    for (const auto &other : faults) {
      if (other.process == fault.process) {
        r.fail("process", "a second fault of " + fault.process + ": a process fails once");
      }
    }
    fault.kind = static_cast<FaultKind>(r.choice("kind", {"crash", "hang", "stall"}));
    faults.push_back(fault);
  }
  std::sort(faults.begin(), faults.end(),
            [](const InjectedFault &a, const InjectedFault &b) { return a.step < b.step; });
  return faults;
}

} // namespace

Scenario load_scenario(const fs::path &scenario_file) {
  const std::string file = detail::display(scenario_file);
  const MapReader root(detail::parse_file(scenario_file), file, "",
                       {"name", "description", "period_s", "duration_s", "seed", "environment",
                        "integration", "line", "controller", "supervision", "service_plan",
                        "vehicles", "formations", "day_forecast", "faults", "v2v_channel"});
  Scenario s;
  s.source_file = file;
  s.name = read_id(root, "name");
  s.description = root.string("description");
  s.period_s = root.number("period_s", positive);
  s.duration_s = root.number("duration_s", positive);
  if (s.duration_s > kMaxDuration_s) {
    root.fail("duration_s", "must be at most " + number_text(kMaxDuration_s) +
                                " s (one operating day, the longest run), got " +
                                number_text(s.duration_s));
  }
  const double periods = s.duration_s / s.period_s;
  const double whole = std::round(periods);
  constexpr double multiple_tolerance = 1e-9;
  if (whole < 1.0 || std::abs(periods - whole) > multiple_tolerance * std::max(1.0, periods)) {
    root.fail("duration_s", "must be a whole multiple of period_s (" + number_text(s.period_s) +
                                "), got " + number_text(s.duration_s) + " = " +
                                number_text(periods) + " periods");
  }
  if (whole > static_cast<double>(std::numeric_limits<std::uint32_t>::max())) {
    root.fail("duration_s", "too many periods for a 32-bit step counter: " + number_text(whole));
  }
  s.seed = static_cast<std::uint32_t>(
      root.integer("seed", 0, std::numeric_limits<std::uint32_t>::max()));

  const MapReader env =
      root.map("environment", {"gravity_mps2", "air_density_kgpm3", "wind_speed_mps", "surface"});
  s.environment.gravity_mps2 = env.number("gravity_mps2", positive);
  s.environment.air_density_kgpm3 = env.number("air_density_kgpm3", positive);
  s.environment.wind_speed_mps = env.number("wind_speed_mps");
  if (env.has("surface")) {
    s.environment.surface = static_cast<SurfaceCondition>(env.choice("surface", {"dry", "wet"}));
  }

  if (root.has("integration")) {
    const MapReader integration =
        root.map("integration", {"longitudinal_tolerance_scale", "multibody_max_substep_s"});
    s.integration.longitudinal_tolerance_scale = integration.number_or(
        "longitudinal_tolerance_scale", s.integration.longitudinal_tolerance_scale,
        Bounds{0.0, 1.0, true, false});
    s.integration.multibody_max_substep_s =
        integration.number_or("multibody_max_substep_s", s.integration.multibody_max_substep_s,
                              Bounds{0.0, s.period_s, true, false});
  }

  s.line = load_line(referenced_file(root, "line"));
  s.controller = load_controller_params(referenced_file(root, "controller"));
  if (root.has("supervision")) {
    s.supervision = load_supervision_params(referenced_file(root, "supervision"));
    const SupervisionParams &p = *s.supervision;
    check_whole_multiple(p.source_file, "ats_cycle_s", p.ats_cycle_s, s.period_s,
                         "period_s of " + file);
    check_whole_multiple(p.source_file, "evaluation_interval_s", p.evaluation_interval_s,
                         p.ats_cycle_s, "ats_cycle_s");
  }
  check_whole_multiple(s.line.source_file, "interlocking_cycle_s", s.line.interlocking_cycle_s,
                       s.period_s, "period_s of " + file);
  if (s.supervision) {
    // The ATS reads the states of the OC's cycle steps only (docs/design.md, "Time").
    check_whole_multiple(s.supervision->source_file, "ats_cycle_s", s.supervision->ats_cycle_s,
                         s.line.interlocking_cycle_s,
                         "interlocking_cycle_s of " + s.line.source_file);
  }

  const auto items =
      root.maps("vehicles",
                {"id", "vehicle", "controller", "load_kg", "start_station", "start_m",
                 "destination_station", "departure_time_s", "profile", "speed_curve",
                 "emergency_stop_at_s", "parked_at_m", "parked_at", "service_until_s"},
                true);
  if (items.empty()) {
    root.fail("vehicles", "a scenario needs at least one vehicle");
  }
  std::vector<std::string> ids;
  for (const auto &r : items) {
    const std::string id = read_id(r, "id");
    if (std::find(ids.begin(), ids.end(), id) != ids.end()) {
      r.fail("id", "duplicate vehicle id '" + id + "'");
    }
    ids.push_back(id);
  }
  const auto formation_items = root.maps("formations", {"id", "members"}, false);
  s.formations = read_formations(formation_items, ids, s.controller);
  const auto index_of = [&ids](const std::string &id) {
    return static_cast<std::size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin());
  };

  // The vehicles with a journey of their own (alone or leading) first, then each
  // formation's followers front to back: a follower takes its leader's journey and
  // stands behind the member ahead.
  VehicleFiles vehicle_files;
  std::vector<ScenarioVehicle> vehicles(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Formation *formation = s.formation_of(ids[i]);
    if (items[i].has("parked_at_m") || items[i].has("parked_at")) {
      vehicles[i] = read_vehicle(items[i], ids[i], s, vehicle_files);
      read_parked(items[i], s, formation, vehicles[i]);
    } else if (formation == nullptr || formation->members.front() == ids[i]) {
      vehicles[i] = read_vehicle(items[i], ids[i], s, vehicle_files);
      read_journey(items[i], s, vehicles[i]);
    }
  }
  for (std::size_t q = 0; q < s.formations.size(); ++q) {
    const Formation &formation = s.formations[q];
    const ScenarioVehicle &leader = vehicles[index_of(formation.members.front())];
    for (std::size_t k = 1; k < formation.members.size(); ++k) {
      const std::size_t i = index_of(formation.members[k]);
      ScenarioVehicle &v = vehicles[i];
      v = read_vehicle(items[i], ids[i], s, vehicle_files);
      take_leaders_journey(items[i], formation, leader, v);
      const ScenarioVehicle &ahead = vehicles[index_of(formation.members[k - 1])];
      const double standstill_m = s.controller_of(v).standstill_distance_m;
      v.initial_position_m = ahead.initial_position_m - ahead.params.length_m - standstill_m;
      const double rear_m = v.initial_position_m - v.params.length_m;
      if (rear_m < 0.0) {
        formation_items[q].fail(
            "members[" + std::to_string(k) + "]",
            "vehicle '" + v.id + "' would start with its rear at " + number_text(rear_m) +
                " m, before chainage 0 (its front " + number_text(v.initial_position_m) +
                " m is standstill_distance_m " + number_text(standstill_m) +
                " m behind the rear of " + ahead.id + "): the formation does not fit behind " +
                (leader.start_station.empty() ? leader.id : leader.start_station));
      }
    }
  }
  for (auto &v : vehicles) {
    if (v.initial_track_id.empty()) {
      v.initial_track_id = s.line.main_track_id;
    }
  }
  check_start_spacing(items, vehicles, s);
  for (const auto &v : vehicles) {
    check_whole_multiple(v.params.source_file, "command_deadline_s", v.params.command_deadline_s,
                         s.period_s, "period_s of " + file);
  }
  // A member whose VOBC dies brakes after command_deadline_s; the member behind notices
  // the silent V2V after its v2v_timeout_s and must not brake later (docs/design.md,
  // "Faults"; Eq. 9 assumes both brake together).
  for (const auto &formation : s.formations) {
    for (std::size_t k = 1; k < formation.members.size(); ++k) {
      const ScenarioVehicle &ahead = vehicles[index_of(formation.members[k - 1])];
      const ScenarioVehicle &behind = vehicles[index_of(formation.members[k])];
      const double timeout_s = s.controller_of(behind).v2v_timeout_s;
      if (ahead.params.command_deadline_s < timeout_s) {
        throw ConfigError(ahead.params.source_file, "command_deadline_s",
                          "must be at least v2v_timeout_s " + number_text(timeout_s) +
                              " s of the controller of " + behind.id + ", the member behind " +
                              ahead.id + " in formation " + formation.id + ", got " +
                              number_text(ahead.params.command_deadline_s) + " s");
      }
    }
  }
  s.vehicles = std::move(vehicles);
  s.faults = read_faults(root, s);
  if (root.has("v2v_channel")) {
    s.v2v_channel = detail::read_v2v_channel(root, s); // load_v2v_channel.cpp
  }
  if (root.has("service_plan")) {
    s.service_plan = load_service_plan(referenced_file(root, "service_plan"), s.line);
    check_service_fleet(root, *s.service_plan, s);
  }
  if (root.has("day_forecast")) {
    s.day_forecast_file = referenced_file(root, "day_forecast").string(); // parsed by the ATS
  }
  return s;
}

} // namespace ifom::config
