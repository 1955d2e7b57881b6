#include "ifom/common/scenario_loader.hpp"

#include "ifom/common/line_geometry.hpp"
#include "ifom/common/line_pieces.hpp"
#include "loader_common.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

namespace ifom::config {

namespace fs = std::filesystem;
using config::TurningLoops;
using detail::Bounds;
using detail::contains_id;
using detail::interval_text;
using detail::kmh_per_mps;
using detail::MapReader;
using detail::non_negative;
using detail::number_text;
using detail::positive;
using detail::read_id;
using detail::read_stretch;
using detail::Stretch;

namespace {

constexpr double max_abs_slope_permille = 100.0; // sanity bound, straddle lines go to ~60
constexpr Bounds superelevation_bounds{0.0, std::numbers::pi / 6.0, false, true};

// ------------------------------------------------------------------ line

void read_stations(const MapReader &root, Line &line) {
  const Station *previous = nullptr;
  const auto items = root.maps(
      "stations", {"id", "name", "stopping_point_m", "platform_length_m", "dwell_s"}, true);
  if (items.empty()) {
    root.fail("stations", "a line needs at least one station");
  }
  for (const auto &r : items) {
    Station s;
    s.id = read_id(r, "id");
    if (contains_id(line.stations, s.id)) {
      r.fail("id", "duplicate station id '" + s.id + "'");
    }
    s.name = r.string_or("name", s.id);
    s.stopping_point_m = r.number("stopping_point_m", positive);
    if (s.stopping_point_m > line.length_m) {
      r.fail("stopping_point_m", "lies outside the line: must be <= " + number_text(line.length_m) +
                                     " (main_track.length_m), got " +
                                     number_text(s.stopping_point_m));
    }
    s.platform_length_m = r.number("platform_length_m", positive);
    if (s.platform_length_m > s.stopping_point_m) {
      r.fail(
          "platform_length_m",
          "platform would start before chainage 0: must be <= " + number_text(s.stopping_point_m) +
              " (stopping_point_m), got " + number_text(s.platform_length_m));
    }
    s.dwell_s = r.number("dwell_s", non_negative);
    if (previous != nullptr &&
        s.stopping_point_m - s.platform_length_m < previous->stopping_point_m) {
      r.fail("stopping_point_m",
             "stations must be sorted by stopping_point_m with platforms that do not overlap: "
             "platform " +
                 interval_text(s.stopping_point_m - s.platform_length_m, s.stopping_point_m) +
                 " begins before the previous station's stopping point " +
                 number_text(previous->stopping_point_m));
    }
    line.stations.push_back(s);
    previous = &line.stations.back();
  }
}

void read_curves(const MapReader &root, Line &line) {
  const auto items = root.maps(
      "curves", {"start_m", "end_m", "radius_m", "superelevation_rad", "transition_m", "direction"},
      false);
  for (const auto &r : items) {
    const Stretch previous = line.curves.empty()
                                 ? Stretch{}
                                 : Stretch{line.curves.back().start_m, line.curves.back().end_m};
    const Stretch s = read_stretch(r, line.length_m, "main_track.length_m",
                                   line.curves.empty() ? nullptr : &previous);
    Curve c;
    c.start_m = s.start_m;
    c.end_m = s.end_m;
    c.radius_m = r.number("radius_m", positive);
    c.superelevation_rad = r.number("superelevation_rad", superelevation_bounds);
    c.transition_m = r.number("transition_m", non_negative);
    const double length_m = c.end_m - c.start_m;
    if (2.0 * c.transition_m > length_m) {
      r.fail("transition_m", "each transition must be at most half the curve: must be <= " +
                                 number_text(length_m / 2.0) + " (curve length " +
                                 number_text(length_m) + " m), got " + number_text(c.transition_m));
    }
    c.direction = r.choice("direction", {"left", "right"}) == 0 ? 1 : -1;
    line.curves.push_back(c);
  }
}

// The next stretch of a list kept in order along the main track (gradients, speed
// limits): read from r and checked against the list's last entry.
template <typename Entry>
Stretch read_next_stretch(const MapReader &r, const Line &line, const std::vector<Entry> &list) {
  if (list.empty()) {
    return read_stretch(r, line.length_m, "main_track.length_m", nullptr);
  }
  const Stretch previous{list.back().start_m, list.back().end_m};
  return read_stretch(r, line.length_m, "main_track.length_m", &previous);
}

void read_gradients(const MapReader &root, Line &line) {
  const auto items = root.maps("gradients", {"start_m", "end_m", "slope_permille"}, false);
  for (const auto &r : items) {
    const Stretch s = read_next_stretch(r, line, line.gradients);
    const double permille = r.number(
        "slope_permille", Bounds{-max_abs_slope_permille, max_abs_slope_permille, false, false});
    line.gradients.push_back({s.start_m, s.end_m, permille / 1000.0});
  }
}

// The vertical curves are centred on the changes of grade and must not overlap: the
// stretch between two changes must hold both half curves (touching is fine).
void check_vertical_curves(const MapReader &root, const Line &line) {
  const std::vector<VerticalCurve> curves = designed_vertical_curves(line);
  for (std::size_t k = 0; k + 1 < curves.size(); ++k) {
    const VerticalCurve &a = curves[k];
    const VerticalCurve &b = curves[k + 1];
    if (a.end_m > b.start_m) {
      root.fail("vertical_curve_radius_m",
                "the vertical curves at the grade changes at " + number_text(a.change_m) +
                    " m and " + number_text(b.change_m) + " m overlap (" +
                    interval_text(a.start_m, a.end_m) + " and " +
                    interval_text(b.start_m, b.end_m) + " with radius " +
                    number_text(line.vertical_curve_radius_m) +
                    " m): make the stretch between them at least " +
                    number_text(a.end_m - a.change_m + b.change_m - b.start_m) +
                    " m long or the radius smaller");
    }
  }
}

void read_vertical_curves(const MapReader &root, Line &line) {
  line.vertical_curve_radius_m = root.number("vertical_curve_radius_m", positive);
  check_vertical_curves(root, line);
}

void read_tunnels(const MapReader &root, Line &line) {
  const auto items = root.maps("tunnels", {"id", "start_m", "end_m"}, false);
  for (const auto &r : items) {
    Tunnel t;
    t.id = read_id(r, "id");
    if (contains_id(line.tunnels, t.id)) {
      r.fail("id", "duplicate tunnel id '" + t.id + "'");
    }
    const Stretch previous = line.tunnels.empty()
                                 ? Stretch{}
                                 : Stretch{line.tunnels.back().start_m, line.tunnels.back().end_m};
    const Stretch s = read_stretch(r, line.length_m, "main_track.length_m",
                                   line.tunnels.empty() ? nullptr : &previous);
    t.start_m = s.start_m;
    t.end_m = s.end_m;
    line.tunnels.push_back(t);
  }
}

// A speed limit's limit_kmh (at most the line speed) in m/s.
double read_limit_mps(const MapReader &r, const std::string &key, const Line &line) {
  const double line_kmh = line.line_speed_limit_mps * kmh_per_mps;
  const double kmh = r.number(key, positive);
  if (kmh > line_kmh + 1e-9) {
    r.fail(key, "a speed limit restricts the line speed: must be <= " + number_text(line_kmh) +
                    " (line_speed_limit_kmh), got " + number_text(kmh));
  }
  return kmh / kmh_per_mps;
}

void read_speed_limits(const MapReader &root, Line &line) {
  const auto items = root.maps("speed_limits", {"start_m", "end_m", "limit_kmh", "reason"}, false);
  for (const auto &r : items) {
    const Stretch s = read_next_stretch(r, line, line.speed_limits);
    (void)r.string_or("reason", "");
    line.speed_limits.push_back({s.start_m, s.end_m, read_limit_mps(r, "limit_kmh", line)});
  }
}

// ------------------------------------------------------------------ two-track lines

// The field a main track chainage is checked against: the file's length, or on a
// two-track line the circuit's.
std::string main_length_field(const Line &line) {
  return line.pieces.empty()
             ? std::string("main_track.length_m")
             : std::string("circuit length 2 x main_track.length_m + 2 x turning_loops.length_m");
}

TurningLoops read_turning_loops(const MapReader &root, const Line &line) {
  const MapReader r = root.map(
      "turning_loops", {"length_m", "radius_m", "superelevation_rad", "transition_m", "limit_kmh"});
  TurningLoops loops;
  loops.length_m = r.number("length_m", positive);
  loops.radius_m = r.number("radius_m", positive);
  loops.superelevation_rad = r.number("superelevation_rad", superelevation_bounds);
  loops.transition_m = r.number("transition_m", non_negative);
  if (2.0 * loops.transition_m > loops.length_m) {
    r.fail("transition_m", "each transition must be at most half the loop: must be <= " +
                               number_text(loops.length_m / 2.0) + " (length_m), got " +
                               number_text(loops.transition_m));
  }
  loops.limit_mps = read_limit_mps(r, "limit_kmh", line);
  return loops;
}

// The turning loops are level and the UP track joins them at x = 0 and x = L: every
// vertical curve of the UP track's gradients (also at a change to the level loop at
// x = L, and a gradient that begins at 0) must lie inside [0, L].
void check_two_track_grades(const MapReader &root, const Line &line, const TurningLoops &loops) {
  if (line.gradients.empty()) {
    return;
  }
  const auto items = root.maps("gradients", {"start_m", "end_m", "slope_permille"}, false);
  Line extended = line; // the level loop continues the UP track beyond L
  extended.length_m = line.length_m + loops.length_m;
  std::vector<VerticalCurve> curves = designed_vertical_curves(extended);
  const Gradient &first = line.gradients.front();
  if (first.start_m == 0.0 && first.slope != 0.0) { // a change at 0, from the level loop
    const double half_m = 0.5 * line.vertical_curve_radius_m * std::abs(first.slope);
    curves.insert(curves.begin(), {0.0, -half_m, half_m, 0.0, first.slope});
  }
  for (const auto &c : curves) {
    if (c.start_m >= 0.0 && c.end_m <= line.length_m) {
      continue;
    }
    std::size_t k = 0;
    std::string key = "start_m";
    for (std::size_t i = 0; i < line.gradients.size(); ++i) {
      if (line.gradients[i].start_m == c.change_m) {
        k = i;
        key = "start_m";
        break;
      }
      if (line.gradients[i].end_m == c.change_m) {
        k = i;
        key = "end_m";
        break;
      }
    }
    items[k].fail(key, "the vertical curve at the grade change at " + number_text(c.change_m) +
                           " m " + interval_text(c.start_m, c.end_m) +
                           " reaches beyond the UP track " + interval_text(0.0, line.length_m) +
                           " into a turning loop (layout two_track: the loops are level): "
                           "keep the change at least " +
                           number_text(c.end_m - c.change_m) + " m from the track's ends");
  }
}

// Speed limits given in circuit chainage (not mirrored), e.g. the switch zones: inside
// the circuit and sorted among themselves. Where one overlaps a limit of the expanded
// line the lower of the two applies (the stretch is split).
void read_circuit_speed_limits(const MapReader &root, Line &line) {
  const auto items =
      root.maps("circuit_speed_limits", {"start_m", "end_m", "limit_kmh", "reason"}, false);
  if (items.empty()) {
    return;
  }
  std::vector<SpeedLimit> all = line.speed_limits;
  const std::size_t expanded = all.size();
  for (const auto &r : items) {
    const Stretch previous =
        all.size() == expanded ? Stretch{} : Stretch{all.back().start_m, all.back().end_m};
    const Stretch s = read_stretch(r, line.length_m, main_length_field(line),
                                   all.size() == expanded ? nullptr : &previous);
    (void)r.string_or("reason", "");
    all.push_back({s.start_m, s.end_m, read_limit_mps(r, "limit_kmh", line)});
  }
  std::vector<double> cuts;
  for (const auto &l : all) {
    cuts.push_back(l.start_m);
    cuts.push_back(l.end_m);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<SpeedLimit> merged; // the lowest limit on every stretch between two cuts
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double mid_m = 0.5 * (cuts[k] + cuts[k + 1]);
    double limit_mps = std::numeric_limits<double>::infinity();
    for (const auto &l : all) {
      if (l.start_m <= mid_m && mid_m < l.end_m) {
        limit_mps = std::min(limit_mps, l.limit_mps);
      }
    }
    if (limit_mps == std::numeric_limits<double>::infinity()) {
      continue;
    }
    const bool continues =
        !merged.empty() && merged.back().end_m == cuts[k] && merged.back().limit_mps == limit_mps;
    if (continues) {
      merged.back().end_m = cuts[k + 1];
    } else {
      merged.push_back({cuts[k], cuts[k + 1], limit_mps});
    }
  }
  line.speed_limits = std::move(merged);
}

void read_switches_and_tracks(const MapReader &root, Line &line) {
  const auto side =
      root.maps("side_tracks", {"id", "kind", "start_m", "length_m", "via_switch"}, false);
  const auto switches = root.maps(
      "switches",
      {"id", "position_m", "length_m", "reverse_track", "initially_reverse", "throw_time_s"},
      false);

  for (const auto &r : switches) {
    Switch sw;
    sw.id = read_id(r, "id");
    if (contains_id(line.switches, sw.id)) {
      r.fail("id", "duplicate switch id '" + sw.id + "'");
    }
    sw.position_m = r.number("position_m", non_negative);
    sw.length_m = r.number("length_m", positive);
    if (sw.position_m + sw.length_m > line.length_m) {
      r.fail("position_m", "switch [" + number_text(sw.position_m) + ", " +
                               number_text(sw.position_m + sw.length_m) +
                               "] lies outside the line (" + main_length_field(line) + " " +
                               number_text(line.length_m) + ")");
    }
    sw.reverse_track = read_id(r, "reverse_track");
    sw.initially_reverse = r.boolean_or("initially_reverse", false);
    if (root.has("routes") && !r.has("throw_time_s")) {
      r.fail("throw_time_s", "missing field (a line with routes needs every switch's throw time)");
    }
    if (r.has("throw_time_s")) {
      sw.throw_time_s = r.param("throw_time_s", positive);
    }
    line.switches.push_back(sw);
  }

  for (const auto &r : side) {
    Track t;
    t.id = read_id(r, "id");
    if (t.id == line.main_track_id || contains_id(line.tracks, t.id)) {
      r.fail("id", "duplicate track id '" + t.id + "'");
    }
    t.kind = r.choice("kind", {"depot", "turnback"}) == 0 ? TrackKind::depot : TrackKind::turnback;
    t.start_m = r.number_or("start_m", 0.0, non_negative);
    t.length_m = r.number("length_m", positive);
    t.via_switch = read_id(r, "via_switch");
    const auto sw = std::find_if(line.switches.begin(), line.switches.end(),
                                 [&](const Switch &s) { return s.id == t.via_switch; });
    if (sw == line.switches.end()) {
      r.fail("via_switch", "unknown switch '" + t.via_switch + "' (not in switches)");
    }
    if (sw->reverse_track != t.id) {
      r.fail("via_switch", "switch '" + t.via_switch + "' leads to '" + sw->reverse_track +
                               "' in its reverse position, not to '" + t.id + "'");
    }
    line.tracks.push_back(t);
  }

  // Several switches may lead to one side track (a depot track with an entry and an
  // exit switch); via_switch names one of them.
  for (std::size_t i = 0; i < line.switches.size(); ++i) {
    const auto &sw = line.switches[i];
    const bool known = std::any_of(line.tracks.begin() + 1, line.tracks.end(),
                                   [&](const Track &t) { return t.id == sw.reverse_track; });
    if (!known) {
      switches[i].fail("reverse_track",
                       "unknown side track '" + sw.reverse_track + "' (not in side_tracks)");
    }
  }
}

void read_sections(const MapReader &root, Line &line) {
  const auto items = root.maps("sections", {"id", "track", "start_m", "end_m"}, true);
  std::map<std::string, Stretch> last_on_track;
  for (const auto &r : items) {
    Section s;
    s.id = read_id(r, "id");
    if (contains_id(line.sections, s.id)) {
      r.fail("id", "duplicate section id '" + s.id + "'");
    }
    s.track_id = read_id(r, "track");
    const Track *track = line.track(s.track_id);
    if (track == nullptr) {
      r.fail("track", "unknown track '" + s.track_id + "' (main_track.id or side_tracks)");
    }
    const auto previous = last_on_track.find(s.track_id);
    const Stretch st =
        read_stretch(r, track->end_m(),
                     (track->start_m == 0.0 ? "length of track " : "end of track ") + s.track_id,
                     previous == last_on_track.end() ? nullptr : &previous->second);
    const double expected_start =
        previous == last_on_track.end() ? track->start_m : previous->second.end_m;
    if (st.start_m != expected_start) {
      r.fail("start_m", "sections must cover their track without gaps: expected " +
                            number_text(expected_start) + ", got " + number_text(st.start_m));
    }
    s.start_m = st.start_m;
    s.end_m = st.end_m;
    last_on_track[s.track_id] = st;
    line.sections.push_back(s);
  }
  for (const auto &t : line.tracks) {
    const auto last = last_on_track.find(t.id);
    const double covered = last == last_on_track.end() ? t.start_m : last->second.end_m;
    if (covered != t.end_m()) {
      root.fail("sections", "sections on track '" + t.id + "' leave " +
                                interval_text(covered, t.end_m()) + " uncovered");
    }
  }
}

const Track &read_track(const MapReader &r, const Line &line, const std::string &key,
                        std::string &id) {
  id = read_id(r, key);
  const Track *track = line.track(id);
  if (track == nullptr) {
    r.fail(key, "unknown track '" + id + "' (main_track.id or side_tracks)");
  }
  return *track;
}

// A route's switches: known, each once, lying on the route's stretch of the main track.
void read_route_switches(const MapReader &r, const Line &line, Route &route) {
  const auto items = r.maps("switches", {"id", "position"}, true);
  if (items.empty()) {
    r.fail("switches", "a route needs at least one switch");
  }
  const bool between = route.from_track != route.to_track;
  for (const auto &s : items) {
    RouteSwitch rs;
    rs.switch_id = read_id(s, "id");
    const auto sw = std::find_if(line.switches.begin(), line.switches.end(),
                                 [&](const Switch &x) { return x.id == rs.switch_id; });
    if (sw == line.switches.end()) {
      s.fail("id", "unknown switch '" + rs.switch_id + "' (not in switches)");
    }
    if (std::any_of(route.switches.begin(), route.switches.end(),
                    [&](const RouteSwitch &x) { return x.switch_id == rs.switch_id; })) {
      s.fail("id", "switch '" + rs.switch_id + "' is named twice");
    }
    rs.reverse = s.choice("position", {"normal", "reverse"}) == 1;
    const bool on_from = route.from_track == line.main_track_id;
    const double lo = on_from ? route.entry_m : route.join_m;
    const double hi = on_from ? (between ? route.leave_m : route.exit_m) : route.exit_m;
    if ((on_from || route.to_track == line.main_track_id) &&
        (sw->position_m < lo || sw->position_m + sw->length_m > hi)) {
      s.fail("id", "switch '" + rs.switch_id + "' " +
                       interval_text(sw->position_m, sw->position_m + sw->length_m) +
                       " lies outside the route's stretch " + interval_text(lo, hi) + " of " +
                       line.main_track_id);
    }
    route.switches.push_back(rs);
  }
  if (between &&
      std::none_of(route.switches.begin(), route.switches.end(), [&](const RouteSwitch &x) {
        const auto sw = std::find_if(line.switches.begin(), line.switches.end(),
                                     [&](const Switch &y) { return y.id == x.switch_id; });
        return x.reverse &&
               (sw->reverse_track == route.to_track || sw->reverse_track == route.from_track);
      })) {
    r.fail("switches", "a route from '" + route.from_track + "' to '" + route.to_track +
                           "' needs a switch in reverse that leads to one of them");
  }
}

// Routes (after switches, tracks and sections): see docs/configuration.md.
void read_routes(const MapReader &root, Line &line) {
  const auto items = root.maps("routes",
                               {"id", "from_track", "to_track", "switches", "sections", "entry_m",
                                "leave_m", "join_m", "exit_m"},
                               false);
  if (!items.empty() || root.has("authority_margin_m")) {
    line.authority_margin_m = root.param("authority_margin_m", non_negative);
  }
  for (const auto &r : items) {
    Route route;
    route.id = read_id(r, "id");
    constexpr std::size_t max_route_id = 24; // RouteRequest/RouteStatus.route_id, idl/ifom.idl
    if (route.id.size() > max_route_id) {
      r.fail("id",
             "at most " + std::to_string(max_route_id) + " characters, got '" + route.id + "'");
    }
    if (contains_id(line.routes, route.id)) {
      r.fail("id", "duplicate route id '" + route.id + "'");
    }
    const Track &from = read_track(r, line, "from_track", route.from_track);
    const Track &to = read_track(r, line, "to_track", route.to_track);
    route.entry_m = r.number("entry_m", Bounds{from.start_m, from.end_m(), false, false});
    if (route.from_track != route.to_track) {
      route.leave_m = r.number("leave_m", Bounds{route.entry_m, from.end_m(), false, false});
      route.join_m = r.number("join_m", Bounds{to.start_m, to.end_m(), false, false});
      route.exit_m = r.number("exit_m", Bounds{route.join_m, to.end_m(), false, false});
    } else {
      for (const char *key : {"leave_m", "join_m"}) {
        if (r.has(key)) {
          r.fail(key, "only for a route between two tracks (from_track and to_track are both '" +
                          route.from_track + "')");
        }
      }
      route.leave_m = route.join_m = route.entry_m;
      route.exit_m = r.number("exit_m", Bounds{route.entry_m, to.end_m(), true, false});
    }
    read_route_switches(r, line, route);
    route.sections = r.strings("sections");
    if (route.sections.empty()) {
      r.fail("sections", "a route covers at least one section");
    }
    for (std::size_t k = 0; k < route.sections.size(); ++k) {
      const std::string key = "sections[" + std::to_string(k) + "]";
      const std::string &id = route.sections[k];
      const auto section = std::find_if(line.sections.begin(), line.sections.end(),
                                        [&](const Section &x) { return x.id == id; });
      if (section == line.sections.end()) {
        r.fail(key, "unknown section '" + id + "' (not in sections)");
      }
      if (section->track_id != route.from_track && section->track_id != route.to_track) {
        r.fail(key, "section '" + id + "' is on track '" + section->track_id +
                        "', not on the route's tracks");
      }
      const auto before = route.sections.begin() + static_cast<std::ptrdiff_t>(k);
      if (std::find(route.sections.begin(), before, id) != before) {
        r.fail(key, "section '" + id + "' is named twice");
      }
    }
    line.routes.push_back(std::move(route));
  }
}

// Stabling points (after the tracks): on a side track, inside it; ids unique and not
// a station's (the file's nor, on a two-track line, the expanded ones).
void read_stabling_points(const MapReader &root, Line &line,
                          const std::vector<std::string> &file_station_ids) {
  const auto items = root.maps("stabling_points", {"id", "track", "stopping_point_m"}, false);
  for (const auto &r : items) {
    StablingPoint p;
    p.id = read_id(r, "id");
    if (contains_id(line.stabling_points, p.id)) {
      r.fail("id", "duplicate stabling point id '" + p.id + "'");
    }
    if (contains_id(line.stations, p.id) ||
        std::find(file_station_ids.begin(), file_station_ids.end(), p.id) !=
            file_station_ids.end()) {
      r.fail("id",
             "'" + p.id + "' is a station id (stabling points and stations need distinct ids)");
    }
    p.track_id = read_id(r, "track");
    const Track *track = line.track(p.track_id);
    if (track == nullptr || track->kind == TrackKind::main) {
      r.fail("track", "unknown side track '" + p.track_id +
                          "' (stabling points lie on side_tracks, not on the main track)");
    }
    p.stopping_point_m =
        r.number("stopping_point_m", Bounds{track->start_m, track->end_m(), false, false});
    line.stabling_points.push_back(p);
  }
}

// A documented choice {value: <word>, source: <text>}: the index of the word in choices.
std::size_t choice_param(const MapReader &r, const std::string &key,
                         const std::vector<std::string> &choices) {
  const MapReader p = r.map(key, {"value", "source"});
  (void)p.string("source");
  return p.choice("value", choices);
}

// The running surface (docs/equations.md, "Running surface"): ISO 8608 roughness of
// both wheel lines and their coherence. G_d(n0) must lie in its ISO 8608 class: class
// A up to 32e-6 m^3, each next class up to four times the previous bound (ISO
// 8608:2016, Table 1: A-H), H unbounded.
void read_running_surface(const MapReader &root, Line &line) {
  const MapReader r =
      root.map("running_surface", {"description", "iso8608_class", "psd_at_n0_m3", "n_min_cpm",
                                   "n_max_cpm", "harmonics", "wheel_line_spacing_m", "coherence"});
  (void)r.string_or("description", "");
  const std::vector<std::string> classes{"A", "B", "C", "D", "E", "F", "G", "H"};
  const std::size_t c = choice_param(r, "iso8608_class", classes);
  RunningSurfaceParams &out = line.running_surface;
  out.psd_at_n0_m3 = r.param("psd_at_n0_m3", positive);
  constexpr double class_a_upper_m3 = 32e-6;
  constexpr double class_ratio = 4.0;
  const double upper_m3 = c + 1 == classes.size()
                              ? std::numeric_limits<double>::infinity()
                              : class_a_upper_m3 * std::pow(class_ratio, static_cast<double>(c));
  const double lower_m3 =
      c == 0 ? 0.0 : class_a_upper_m3 * std::pow(class_ratio, static_cast<double>(c) - 1.0);
  if (!(out.psd_at_n0_m3 > lower_m3 && out.psd_at_n0_m3 <= upper_m3)) {
    r.fail("psd_at_n0_m3.value", "must lie in ISO 8608 class " + classes[c] + ", (" +
                                     number_text(lower_m3) + ", " + number_text(upper_m3) +
                                     "] m^3, got " + number_text(out.psd_at_n0_m3));
  }
  out.n_min_cpm = r.param("n_min_cpm", positive);
  out.n_max_cpm = r.param("n_max_cpm", positive);
  if (out.n_max_cpm <= out.n_min_cpm) {
    r.fail("n_max_cpm.value", "must be > n_min_cpm (" + number_text(out.n_min_cpm) + "), got " +
                                  number_text(out.n_max_cpm));
  }
  constexpr std::int64_t max_harmonics = 65536;
  out.harmonics = static_cast<std::size_t>(r.int_param("harmonics", 1, max_harmonics));
  out.wheel_line_spacing_m = r.param("wheel_line_spacing_m", non_negative);
  out.coherence = static_cast<SurfaceCoherence>(
      choice_param(r, "coherence", {"isotropic", "one_profile", "independent"}));
}

} // namespace

Line load_line(const fs::path &line_file) {
  const std::string file = detail::display(line_file);
  const MapReader root(detail::parse_file(line_file), file, "",
                       {"id",
                        "name",
                        "description",
                        "main_track",
                        "line_speed_limit_kmh",
                        "stations",
                        "curves",
                        "gradients",
                        "vertical_curve_radius_m",
                        "tunnels",
                        "speed_limits",
                        "switches",
                        "side_tracks",
                        "sections",
                        "routes",
                        "authority_margin_m",
                        "layout",
                        "turning_loops",
                        "circuit_speed_limits",
                        "stabling_points",
                        "interlocking_cycle_s",
                        "running_surface"});
  Line line;
  line.source_file = file;
  line.id = read_id(root, "id");
  line.name = root.string_or("name", line.id);
  (void)root.string_or("description", "");
  if (root.has("interlocking_cycle_s")) {
    line.interlocking_cycle_s = root.param("interlocking_cycle_s", positive);
  }
  const MapReader main = root.map("main_track", {"id", "length_m"});
  line.main_track_id = read_id(main, "id");
  line.length_m = main.number("length_m", positive);
  line.tracks.push_back({line.main_track_id, TrackKind::main, line.length_m, "", 0.0});
  line.line_speed_limit_mps = root.number("line_speed_limit_kmh", positive) / kmh_per_mps;
  // layout two_track: the items below up to speed_limits are the UP track's, in its
  // chainage x on [0, main_track.length_m]; the loader expands them into the circuit.
  const bool two_track = root.has("layout") && root.choice("layout", {"two_track"}) == 0;
  if (!two_track) {
    for (const char *key : {"turning_loops", "circuit_speed_limits"}) {
      if (root.has(key)) {
        root.fail(key, "only for a line with layout: two_track");
      }
    }
  }

  read_stations(root, line);
  std::vector<std::string> file_station_ids;
  for (const auto &st : line.stations) {
    file_station_ids.push_back(st.id);
  }
  read_curves(root, line);
  read_gradients(root, line);
  read_vertical_curves(root, line);
  read_tunnels(root, line);
  read_speed_limits(root, line);
  if (two_track) {
    const TurningLoops loops = read_turning_loops(root, line);
    check_two_track_grades(root, line, loops);
    expand_two_track(line, loops);
    check_vertical_curves(root, line);
    read_circuit_speed_limits(root, line);
  }
  read_switches_and_tracks(root, line);
  read_sections(root, line);
  read_routes(root, line);
  read_stabling_points(root, line, file_station_ids);
  read_running_surface(root, line);
  return line;
}

} // namespace ifom::config
