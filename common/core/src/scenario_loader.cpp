#include "ifom/common/scenario_loader.hpp"

#include "ifom/common/line_geometry.hpp"
#include "yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <set>

namespace ifom::config {

namespace fs = std::filesystem;
using detail::Bounds;
using detail::MapReader;
using detail::non_negative;
using detail::number_text;
using detail::positive;

namespace {

constexpr double kmh_per_mps = 3.6;
constexpr double max_abs_slope_permille = 100.0; // sanity bound, straddle lines go to ~60
constexpr Bounds superelevation_bounds{0.0, std::numbers::pi / 6.0, false, true};
constexpr Bounds rotating_mass_bounds{1.0, 2.0, false, false};

// The file named by field key of r, relative to the file r comes from; it must exist.
fs::path referenced_file(const MapReader &r, const std::string &key) {
  const fs::path ref(r.string(key));
  const fs::path naming_file(r.file());
  const fs::path resolved = (ref.is_absolute() ? ref : naming_file.parent_path() / ref);
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec)) {
    r.fail(key, "file not found: '" + ref.string() + "' (resolved to '" +
                    detail::display(resolved) + "', relative to the file that names it)");
  }
  return resolved.lexically_normal();
}

std::string interval_text(double start_m, double end_m) {
  return "[" + number_text(start_m) + ", " + number_text(end_m) + "]";
}

bool valid_id(const std::string &id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

std::string read_id(const MapReader &r, const std::string &key) {
  const std::string id = r.string(key);
  if (!valid_id(id)) {
    r.fail(key, "ids may contain only letters, digits, '_' and '-', got '" + id + "'");
  }
  return id;
}

// A stretch [start_m, end_m] of a track of length track_length_m, in file order after
// previous_end_m (segments must be sorted and must not overlap).
struct Stretch {
  double start_m;
  double end_m;
};

Stretch read_stretch(const MapReader &r, double track_length_m, const std::string &length_field,
                     const Stretch *previous) {
  const double start_m = r.number("start_m", non_negative);
  const double end_m = r.number("end_m");
  if (end_m <= start_m) {
    r.fail("end_m", "must be > start_m (" + number_text(start_m) + "), got " + number_text(end_m));
  }
  if (end_m > track_length_m) {
    r.fail("end_m", "lies outside the track: must be <= " + number_text(track_length_m) + " (" +
                        length_field + "), got " + number_text(end_m));
  }
  if (previous != nullptr && start_m < previous->end_m) {
    r.fail("start_m", "segment " + interval_text(start_m, end_m) +
                          " overlaps or precedes the previous one " +
                          interval_text(previous->start_m, previous->end_m) +
                          " (segments must be sorted and must not overlap)");
  }
  return {start_m, end_m};
}

template <typename T> bool contains_id(const std::vector<T> &items, const std::string &id) {
  return std::any_of(items.begin(), items.end(), [&](const T &t) { return t.id == id; });
}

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

void read_gradients(const MapReader &root, Line &line) {
  const auto items = root.maps("gradients", {"start_m", "end_m", "slope_permille"}, false);
  for (const auto &r : items) {
    const Stretch previous = line.gradients.empty() ? Stretch{}
                                                    : Stretch{line.gradients.back().start_m,
                                                              line.gradients.back().end_m};
    const Stretch s = read_stretch(r, line.length_m, "main_track.length_m",
                                   line.gradients.empty() ? nullptr : &previous);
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
    const Stretch previous = line.speed_limits.empty() ? Stretch{}
                                                       : Stretch{line.speed_limits.back().start_m,
                                                                 line.speed_limits.back().end_m};
    const Stretch s = read_stretch(r, line.length_m, "main_track.length_m",
                                   line.speed_limits.empty() ? nullptr : &previous);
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

struct TurningLoops {
  double length_m{};
  double radius_m{};
  double superelevation_rad{};
  double transition_m{};
  double limit_mps{};
};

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

// The circuit of a two-track line from the UP track's items (docs/configuration.md):
// UP [0, L], LOOP-D [L, L+T], DOWN [L+T, 2L+T] (x = 2L+T - p), LOOP-A [2L+T, 2L+2T].
void expand_two_track(Line &line, const TurningLoops &loops) {
  const double up_m = line.length_m;
  const double loop_m = loops.length_m;
  const double down_end_m = 2.0 * up_m + loop_m; // DOWN: x = down_end_m - p
  const auto mirror = [down_end_m](double start_m, double end_m) {
    return Stretch{down_end_m - end_m, down_end_m - start_m};
  };

  std::vector<Station> stations;
  std::vector<Station> downs;
  for (const auto &st : line.stations) {
    Station up = st;
    up.id += "-up";
    up.name += " (up)";
    stations.push_back(up);
    Station down = st;
    down.id += "-down";
    down.name += " (down)";
    down.stopping_point_m = down_end_m - (st.stopping_point_m - st.platform_length_m);
    downs.push_back(down);
  }
  stations.insert(stations.end(), downs.rbegin(), downs.rend());
  line.stations = std::move(stations);

  const auto loop_curve = [&](double start_m) {
    return Curve{
        start_m, start_m + loop_m, loops.radius_m, loops.superelevation_rad, loops.transition_m, 1};
  };
  std::vector<Curve> curves = line.curves;
  curves.push_back(loop_curve(up_m));
  for (auto c = line.curves.rbegin(); c != line.curves.rend(); ++c) {
    const Stretch m = mirror(c->start_m, c->end_m);
    curves.push_back(
        {m.start_m, m.end_m, c->radius_m, c->superelevation_rad, c->transition_m, -c->direction});
  }
  curves.push_back(loop_curve(down_end_m));
  line.curves = std::move(curves);

  std::vector<Gradient> gradients = line.gradients;
  for (auto g = line.gradients.rbegin(); g != line.gradients.rend(); ++g) {
    const Stretch m = mirror(g->start_m, g->end_m);
    gradients.push_back({m.start_m, m.end_m, -g->slope});
  }
  line.gradients = std::move(gradients);

  std::vector<Tunnel> tunnels;
  for (const auto &t : line.tunnels) {
    tunnels.push_back({t.id + "-up", t.start_m, t.end_m});
  }
  for (auto t = line.tunnels.rbegin(); t != line.tunnels.rend(); ++t) {
    const Stretch m = mirror(t->start_m, t->end_m);
    tunnels.push_back({t->id + "-down", m.start_m, m.end_m});
  }
  line.tunnels = std::move(tunnels);

  std::vector<SpeedLimit> limits = line.speed_limits;
  limits.push_back({up_m, up_m + loop_m, loops.limit_mps});
  for (auto l = line.speed_limits.rbegin(); l != line.speed_limits.rend(); ++l) {
    const Stretch m = mirror(l->start_m, l->end_m);
    limits.push_back({m.start_m, m.end_m, l->limit_mps});
  }
  limits.push_back({down_end_m, down_end_m + loop_m, loops.limit_mps});
  line.speed_limits = std::move(limits);

  line.pieces = {{"UP", 0.0, up_m, 1},
                 {"LOOP-D", up_m, up_m + loop_m, 0},
                 {"DOWN", up_m + loop_m, down_end_m, -1},
                 {"LOOP-A", down_end_m, down_end_m + loop_m, 0}};
  line.length_m = down_end_m + loop_m;
  line.tracks.front().length_m = line.length_m;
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
    const auto track = std::find_if(line.tracks.begin(), line.tracks.end(),
                                    [&](const Track &t) { return t.id == s.track_id; });
    if (track == line.tracks.end()) {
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

const Track *track_named(const Line &line, const std::string &id) {
  const auto it = std::find_if(line.tracks.begin(), line.tracks.end(),
                               [&id](const Track &t) { return t.id == id; });
  return it == line.tracks.end() ? nullptr : &*it;
}

const Track &read_track(const MapReader &r, const Line &line, const std::string &key,
                        std::string &id) {
  id = read_id(r, key);
  const Track *track = track_named(line, id);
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
    const Track *track = track_named(line, p.track_id);
    if (track == nullptr || track->kind == TrackKind::main) {
      r.fail("track", "unknown side track '" + p.track_id +
                          "' (stabling points lie on side_tracks, not on the main track)");
    }
    p.stopping_point_m =
        r.number("stopping_point_m", Bounds{track->start_m, track->end_m(), false, false});
    line.stabling_points.push_back(p);
  }
}

// ------------------------------------------------------------------ helpers for params

double param_at_most(const MapReader &r, const std::string &key, double limit,
                     const std::string &limit_name, const Bounds &bounds) {
  const double value = r.param(key, bounds);
  if (value > limit) {
    r.fail(key + ".value",
           "must be <= " + number_text(limit) + " (" + limit_name + "), got " + number_text(value));
  }
  return value;
}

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

// A vehicle's own fields: its vehicle file (each loaded once), load and emergency stop.
ScenarioVehicle read_vehicle(const MapReader &r, const std::string &id, const Scenario &s,
                             std::map<fs::path, VehicleParams> &vehicle_files) {
  ScenarioVehicle v;
  v.id = id;
  const fs::path vehicle_path = referenced_file(r, "vehicle");
  auto cached = vehicle_files.find(vehicle_path);
  if (cached == vehicle_files.end()) {
    cached = vehicle_files.emplace(vehicle_path, load_vehicle_params(vehicle_path)).first;
  }
  v.params = cached->second;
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
        "speed_curve", "emergency_stop_at_s"}) {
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
  const auto point = std::find_if(s.line.stabling_points.begin(), s.line.stabling_points.end(),
                                  [&id](const StablingPoint &p) { return p.id == id; });
  if (point == s.line.stabling_points.end()) {
    r.fail("parked_at", "unknown stabling point '" + id + "' (not in stabling_points of " +
                            s.line.source_file + ")");
  }
  const Track *track = track_named(s.line, point->track_id);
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
// than L_safe (controller safety_margin_m, Eq. 9 at standstill); vehicles on different
// tracks (a depot's stabling points beside the main track) do not meet. The later
// vehicle of the file is the one reported.
void check_start_spacing(const std::vector<MapReader> &items,
                         const std::vector<ScenarioVehicle> &vehicles, const Scenario &s) {
  const double l_safe_m = s.controller.safety_margin_m;
  for (std::size_t j = 0; j < vehicles.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const ScenarioVehicle &a = vehicles[j];
      const ScenarioVehicle &b = vehicles[i];
      if (a.initial_track_id != b.initial_track_id) {
        continue;
      }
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
                             number_text(l_safe_m) + " m of the controller)");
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
  if (destination->stopping_point_m <= v.initial_position_m) {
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
    const double needed_m = destination->stopping_point_m - v.initial_position_m;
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

namespace {

// The multibody block of a vehicle file (read after the vehicle's own fields, whose
// length and mass it is checked against).
MultibodyParams read_multibody_params(const MapReader &vehicle, const VehicleParams &p) {
  const MapReader r = vehicle.map("multibody", {"description",
                                                "bogie_mass_kg",
                                                "body_roll_gyration_radius_m",
                                                "body_pitch_gyration_radius_m",
                                                "bogie_roll_gyration_radius_m",
                                                "bogie_pitch_gyration_radius_m",
                                                "bogie_half_spacing_m",
                                                "bogie_cg_height_m",
                                                "l_bz_m",
                                                "l_fz_m",
                                                "air_spring_half_spacing_m",
                                                "secondary_vertical_stiffness_N_per_m",
                                                "secondary_vertical_damping_Ns_per_m",
                                                "secondary_lateral_stiffness_N_per_m",
                                                "secondary_lateral_damping_Ns_per_m",
                                                "running_tyre_half_spacing_m",
                                                "running_tyre_stiffness_N_per_m",
                                                "running_tyre_damping_Ns_per_m",
                                                "beam_half_width_m",
                                                "guide_wheels_per_bogie_side",
                                                "guide_wheel_height_m",
                                                "guide_wheel_stiffness_N_per_m",
                                                "guide_wheel_damping_Ns_per_m",
                                                "stabilizing_wheels_per_bogie_side",
                                                "stabilizing_wheel_height_m",
                                                "stabilizing_wheel_stiffness_N_per_m",
                                                "stabilizing_wheel_damping_Ns_per_m"});
  constexpr std::int64_t max_side_wheels = 8;
  constexpr Bounds below_beam_top{-std::numeric_limits<double>::infinity(), 0.0, false, true};
  MultibodyParams m;
  (void)r.string_or("description", "");
  m.bogie_mass_kg = r.param("bogie_mass_kg", positive);
  if (2.0 * m.bogie_mass_kg >= p.empty_mass_kg) {
    r.fail("bogie_mass_kg.value", "two bogies must weigh less than empty_mass_kg (" +
                                      number_text(p.empty_mass_kg) + "), got 2 x " +
                                      number_text(m.bogie_mass_kg));
  }
  m.body_roll_gyration_radius_m = r.param("body_roll_gyration_radius_m", positive);
  m.body_pitch_gyration_radius_m = r.param("body_pitch_gyration_radius_m", positive);
  m.bogie_roll_gyration_radius_m = r.param("bogie_roll_gyration_radius_m", positive);
  m.bogie_pitch_gyration_radius_m = r.param("bogie_pitch_gyration_radius_m", positive);
  m.bogie_half_spacing_m = r.param("bogie_half_spacing_m", positive);
  if (m.bogie_half_spacing_m + p.bogie_half_wheelbase_m > 0.5 * p.length_m) {
    r.fail("bogie_half_spacing_m.value",
           "the outer axles (bogie_half_spacing_m + bogie_half_wheelbase_m " +
               number_text(p.bogie_half_wheelbase_m) + ") must lie within half the length " +
               number_text(0.5 * p.length_m) + ", got " + number_text(m.bogie_half_spacing_m));
  }
  if (m.bogie_half_spacing_m <= p.bogie_half_wheelbase_m) {
    r.fail("bogie_half_spacing_m.value", "must be > bogie_half_wheelbase_m (" +
                                             number_text(p.bogie_half_wheelbase_m) + "), got " +
                                             number_text(m.bogie_half_spacing_m));
  }
  m.bogie_cg_height_m = r.param("bogie_cg_height_m");
  m.l_bz_m = r.param("l_bz_m", positive);
  m.l_fz_m = r.param("l_fz_m", positive);
  m.air_spring_half_spacing_m = r.param("air_spring_half_spacing_m", positive);
  m.secondary_vertical_stiffness_N_per_m =
      r.param("secondary_vertical_stiffness_N_per_m", positive);
  m.secondary_vertical_damping_Ns_per_m =
      r.param("secondary_vertical_damping_Ns_per_m", non_negative);
  m.secondary_lateral_stiffness_N_per_m = r.param("secondary_lateral_stiffness_N_per_m", positive);
  m.secondary_lateral_damping_Ns_per_m =
      r.param("secondary_lateral_damping_Ns_per_m", non_negative);
  m.running_tyre_half_spacing_m = r.param("running_tyre_half_spacing_m", positive);
  m.running_tyre_stiffness_N_per_m = r.param("running_tyre_stiffness_N_per_m", positive);
  m.running_tyre_damping_Ns_per_m = r.param("running_tyre_damping_Ns_per_m", non_negative);
  m.beam_half_width_m = r.param("beam_half_width_m", positive);
  if (m.running_tyre_half_spacing_m > m.beam_half_width_m) {
    r.fail("running_tyre_half_spacing_m.value",
           "the running tyres must stand on the beam: must be <= beam_half_width_m (" +
               number_text(m.beam_half_width_m) + "), got " +
               number_text(m.running_tyre_half_spacing_m));
  }
  m.guide_wheels_per_bogie_side =
      static_cast<int>(r.int_param("guide_wheels_per_bogie_side", 1, max_side_wheels));
  m.guide_wheel_height_m = r.param("guide_wheel_height_m", below_beam_top);
  m.guide_wheel_stiffness_N_per_m = r.param("guide_wheel_stiffness_N_per_m", positive);
  m.guide_wheel_damping_Ns_per_m = r.param("guide_wheel_damping_Ns_per_m", non_negative);
  m.stabilizing_wheels_per_bogie_side =
      static_cast<int>(r.int_param("stabilizing_wheels_per_bogie_side", 1, max_side_wheels));
  m.stabilizing_wheel_height_m = r.param("stabilizing_wheel_height_m", below_beam_top);
  if (m.stabilizing_wheel_height_m >= m.guide_wheel_height_m) {
    r.fail("stabilizing_wheel_height_m.value",
           "the stabilizing wheels run below the guide wheels: must be < guide_wheel_height_m (" +
               number_text(m.guide_wheel_height_m) + "), got " +
               number_text(m.stabilizing_wheel_height_m));
  }
  m.stabilizing_wheel_stiffness_N_per_m = r.param("stabilizing_wheel_stiffness_N_per_m", positive);
  m.stabilizing_wheel_damping_Ns_per_m =
      r.param("stabilizing_wheel_damping_Ns_per_m", non_negative);
  return m;
}

} // namespace

VehicleParams load_vehicle_params(const fs::path &vehicle_file) {
  const std::string file = detail::display(vehicle_file);
  const MapReader r(detail::parse_file(vehicle_file), file, "",
                    {"type_id",
                     "description",
                     "length_m",
                     "empty_mass_kg",
                     "max_payload_kg",
                     "rotating_mass_factor",
                     "max_speed_mps",
                     "rolling_coefficient",
                     "guide_wheel_preload_N",
                     "stabilizing_wheel_preload_N",
                     "drag_coefficient",
                     "frontal_area_m2",
                     "cornering_stiffness_N_per_rad",
                     "bogie_half_wheelbase_m",
                     "tunnel_resistance_N_per_kN_per_m",
                     "max_traction_force_N",
                     "max_traction_power_W",
                     "service_brake_deceleration_mps2",
                     "emergency_brake_deceleration_mps2",
                     "service_brake_max_force_N",
                     "emergency_brake_max_force_N",
                     "tyre_adhesion_dry",
                     "tyre_adhesion_wet",
                     "service_brake_idle_time_s",
                     "emergency_brake_idle_time_s",
                     "max_regenerative_power_W",
                     "battery_capacity_J",
                     "battery_initial_soc",
                     "battery_voltage_V",
                     "motor_efficiency",
                     "transmission_efficiency",
                     "auxiliary_power_W",
                     "radar_range_m",
                     "radar_noise_m",
                     "odometry_noise_mps",
                     "multibody"});
  VehicleParams p;
  p.source_file = file;
  p.type_id = read_id(r, "type_id");
  (void)r.string_or("description", "");
  p.length_m = r.param("length_m", positive);
  p.empty_mass_kg = r.param("empty_mass_kg", positive);
  p.max_payload_kg = r.param("max_payload_kg", non_negative);
  p.rotating_mass_factor = r.param("rotating_mass_factor", rotating_mass_bounds);
  p.max_speed_mps = r.param("max_speed_mps", positive);
  p.rolling_coefficient = r.param("rolling_coefficient", Bounds{0.0, 1.0, false, true});
  p.guide_wheel_preload_N = r.param("guide_wheel_preload_N", non_negative);
  p.stabilizing_wheel_preload_N = r.param("stabilizing_wheel_preload_N", non_negative);
  p.drag_coefficient = r.param("drag_coefficient", positive);
  p.frontal_area_m2 = r.param("frontal_area_m2", positive);
  p.cornering_stiffness_N_per_rad = r.param("cornering_stiffness_N_per_rad", positive);
  p.bogie_half_wheelbase_m = r.param("bogie_half_wheelbase_m", positive);
  p.tunnel_resistance_N_per_kN_per_m = r.param("tunnel_resistance_N_per_kN_per_m", non_negative);
  p.max_traction_force_N = r.param("max_traction_force_N", positive);
  p.max_traction_power_W = r.param("max_traction_power_W", positive);
  p.service_brake_deceleration_mps2 = r.param("service_brake_deceleration_mps2", positive);
  p.emergency_brake_deceleration_mps2 = r.param("emergency_brake_deceleration_mps2", positive);
  if (p.emergency_brake_deceleration_mps2 < p.service_brake_deceleration_mps2) {
    r.fail("emergency_brake_deceleration_mps2.value",
           "must be >= " + number_text(p.service_brake_deceleration_mps2) +
               " (service_brake_deceleration_mps2), got " +
               number_text(p.emergency_brake_deceleration_mps2));
  }
  const auto optional_param = [&r](const char *key, const Bounds &bounds) {
    return r.has(key) ? std::optional<double>(r.param(key, bounds)) : std::nullopt;
  };
  p.service_brake_max_force_N = optional_param("service_brake_max_force_N", positive);
  p.emergency_brake_max_force_N = optional_param("emergency_brake_max_force_N", positive);
  const Bounds adhesion{0.0, 2.0, true, false};
  p.tyre_adhesion_dry = optional_param("tyre_adhesion_dry", adhesion);
  p.tyre_adhesion_wet = optional_param("tyre_adhesion_wet", adhesion);
  p.service_brake_idle_time_s = r.param("service_brake_idle_time_s", non_negative);
  p.emergency_brake_idle_time_s = r.param("emergency_brake_idle_time_s", non_negative);
  p.max_regenerative_power_W = r.param("max_regenerative_power_W", non_negative);
  p.battery_capacity_J = r.param("battery_capacity_J", positive);
  p.battery_initial_soc = r.param("battery_initial_soc", detail::unit_interval);
  p.battery_voltage_V = r.param("battery_voltage_V", positive);
  p.motor_efficiency = r.param("motor_efficiency", detail::efficiency);
  p.transmission_efficiency = r.param("transmission_efficiency", detail::efficiency);
  p.auxiliary_power_W = r.param("auxiliary_power_W", non_negative);
  p.radar_range_m = r.param("radar_range_m", positive);
  p.radar_noise_m = r.param("radar_noise_m", non_negative);
  p.odometry_noise_mps = r.param("odometry_noise_mps", non_negative);
  p.multibody = read_multibody_params(r, p);
  return p;
}

ControllerParams load_controller_params(const fs::path &controller_file) {
  const std::string file = detail::display(controller_file);
  const MapReader r(detail::parse_file(controller_file), file, "",
                    {"description",
                     "follower_law",
                     "max_acceleration_mps2",
                     "max_deceleration_mps2",
                     "max_jerk_mps3",
                     "speed_gain_per_s",
                     "limit_margin_mps",
                     "overspeed_eb_margin_mps",
                     "stopping_deceleration_mps2",
                     "stop_hold_speed_mps",
                     "apf_k1_mps2",
                     "apf_k2_mps2",
                     "standstill_distance_m",
                     "time_gap_s",
                     "safety_margin_m",
                     "v2v_timeout_s",
                     "max_formation_size",
                     "apf_feedforward_gain",
                     "safe_gap_margin_m",
                     "leader_max_acceleration_mps2",
                     "leader_max_deceleration_mps2",
                     "spacing_preview_s",
                     "manoeuvre_speed_difference_mps",
                     "manoeuvre_acceleration_mps2",
                     "manoeuvre_jerk_mps3"});
  constexpr std::int64_t max_formation = 64;
  ControllerParams c;
  c.source_file = file;
  (void)r.string_or("description", "");
  if (r.has("follower_law")) {
    c.follower_law = static_cast<FollowerLaw>(r.choice("follower_law", {"ifom_apf", "paper_apf"}));
  }
  c.max_acceleration_mps2 = r.param("max_acceleration_mps2", positive);
  c.max_deceleration_mps2 = r.param("max_deceleration_mps2", positive);
  c.max_jerk_mps3 = r.param("max_jerk_mps3", positive);
  c.speed_gain_per_s = r.param("speed_gain_per_s", positive);
  c.limit_margin_mps = r.param("limit_margin_mps", non_negative);
  c.overspeed_eb_margin_mps = r.param("overspeed_eb_margin_mps", positive);
  c.stopping_deceleration_mps2 = param_at_most(
      r, "stopping_deceleration_mps2", c.max_deceleration_mps2, "max_deceleration_mps2", positive);
  c.stop_hold_speed_mps = r.param("stop_hold_speed_mps", positive);
  c.apf_k1_mps2 = r.param("apf_k1_mps2", positive);
  c.apf_k2_mps2 = r.param("apf_k2_mps2", positive);
  c.apf_feedforward_gain = r.param("apf_feedforward_gain", non_negative);
  c.safe_gap_margin_m = r.param("safe_gap_margin_m", positive);
  c.spacing_preview_s = r.param("spacing_preview_s", non_negative);
  c.leader_max_acceleration_mps2 =
      param_at_most(r, "leader_max_acceleration_mps2", c.max_acceleration_mps2,
                    "max_acceleration_mps2", positive);
  c.leader_max_deceleration_mps2 =
      param_at_most(r, "leader_max_deceleration_mps2", c.max_deceleration_mps2,
                    "max_deceleration_mps2", positive);
  c.standstill_distance_m = r.param("standstill_distance_m", non_negative);
  c.time_gap_s = r.param("time_gap_s", non_negative);
  c.safety_margin_m = r.param("safety_margin_m", non_negative);
  c.v2v_timeout_s = r.param("v2v_timeout_s", positive);
  c.max_formation_size = static_cast<int>(r.int_param("max_formation_size", 2, max_formation));
  c.manoeuvre_speed_difference_mps = r.param("manoeuvre_speed_difference_mps", positive);
  c.manoeuvre_acceleration_mps2 = param_at_most(
      r, "manoeuvre_acceleration_mps2", c.max_acceleration_mps2, "max_acceleration_mps2", positive);
  c.manoeuvre_jerk_mps3 =
      param_at_most(r, "manoeuvre_jerk_mps3", c.max_jerk_mps3, "max_jerk_mps3", positive);
  return c;
}

SpeedCurve load_speed_curve(const fs::path &csv_file) {
  const std::string file = detail::display(csv_file);
  std::error_code ec;
  if (!fs::is_regular_file(csv_file, ec)) {
    throw ConfigError(file, "", "cannot open file (missing or not a regular file)");
  }
  std::ifstream in(csv_file);
  if (!in) {
    throw ConfigError(file, "", "cannot open file");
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

  SpeedCurve curve;
  curve.source_file = file;
  std::string text;
  std::size_t line_no = 0;
  bool header_seen = false;
  while (std::getline(in, text)) {
    ++line_no;
    text = trim(text);
    if (text.empty()) {
      continue;
    }
    const std::string where = "line " + std::to_string(line_no);
    if (!header_seen) {
      if (text != "time_s,speed_mps") {
        throw ConfigError(file, where,
                          "expected the header 'time_s,speed_mps', got '" + text + "'");
      }
      header_seen = true;
      continue;
    }
    const auto comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
      throw ConfigError(file, where, "expected two comma-separated values, got '" + text + "'");
    }
    const double t = parse(text.substr(0, comma), where + ", time_s");
    const double v = parse(text.substr(comma + 1), where + ", speed_mps");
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
  if (!header_seen) {
    throw ConfigError(file, "", "empty file, expected the header 'time_s,speed_mps' and samples");
  }
  if (curve.time_s.size() < 2) {
    throw ConfigError(file, "",
                      "a speed curve needs at least two samples, got " +
                          std::to_string(curve.time_s.size()));
  }
  return curve;
}

SupervisionParams load_supervision_params(const fs::path &supervision_file) {
  const std::string file = detail::display(supervision_file);
  const MapReader r(detail::parse_file(supervision_file), file, "",
                    {"description", "adjustment_coefficient", "hold_s", "evaluation_interval_s",
                     "command_lead_s", "reference_capacity_pph", "vehicle_capacity_pax",
                     "cycle_time_s", "route_request_distance_m", "route_retry_s", "ats_cycle_s"});
  SupervisionParams p;
  p.source_file = file;
  (void)r.string_or("description", "");
  p.adjustment_coefficient = r.param("adjustment_coefficient", positive);
  p.hold_s = r.param("hold_s", non_negative);
  p.evaluation_interval_s = r.param("evaluation_interval_s", positive);
  p.command_lead_s = r.param("command_lead_s", positive);
  p.reference_capacity_pph = r.param("reference_capacity_pph", positive);
  p.vehicle_capacity_pax = r.param("vehicle_capacity_pax", positive);
  p.cycle_time_s = r.param("cycle_time_s", positive);
  p.route_request_distance_m = r.param("route_request_distance_m", positive);
  p.route_retry_s = r.param("route_retry_s", positive);
  p.ats_cycle_s = r.param("ats_cycle_s", positive);
  return p;
}

namespace {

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

} // namespace

Scenario load_scenario(const fs::path &scenario_file) {
  const std::string file = detail::display(scenario_file);
  const MapReader root(detail::parse_file(scenario_file), file, "",
                       {"name", "description", "period_s", "duration_s", "seed", "environment",
                        "integration", "line", "controller", "supervision", "vehicles",
                        "formations"});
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

  const auto items = root.maps("vehicles",
                               {"id", "vehicle", "load_kg", "start_station", "start_m",
                                "destination_station", "departure_time_s", "profile", "speed_curve",
                                "emergency_stop_at_s", "parked_at_m", "parked_at"},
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
  std::map<fs::path, VehicleParams> vehicle_files; // each file loaded once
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
      v.initial_position_m =
          ahead.initial_position_m - ahead.params.length_m - s.controller.standstill_distance_m;
      const double rear_m = v.initial_position_m - v.params.length_m;
      if (rear_m < 0.0) {
        formation_items[q].fail(
            "members[" + std::to_string(k) + "]",
            "vehicle '" + v.id + "' would start with its rear at " + number_text(rear_m) +
                " m, before chainage 0 (its front " + number_text(v.initial_position_m) +
                " m is standstill_distance_m " + number_text(s.controller.standstill_distance_m) +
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
  s.vehicles = std::move(vehicles);
  return s;
}

} // namespace ifom::config
