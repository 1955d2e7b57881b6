#include "ifom/common/line_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace ifom {

namespace {

// Every lookup treats a stretch as the half-open interval [start_m, end_m).
template <typename T> const T *find_containing(const std::vector<T> &items, double chainage_m) {
  // items sorted by start_m and non-overlapping: the candidate is the last one
  // starting at or before chainage_m.
  const auto after = std::upper_bound(items.begin(), items.end(), chainage_m,
                                      [](double x, const T &item) { return x < item.start_m; });
  if (after == items.begin()) {
    return nullptr;
  }
  const T &candidate = *(after - 1);
  return chainage_m < candidate.end_m ? &candidate : nullptr;
}

template <typename T> void sort_by_start(std::vector<T> &items) {
  std::stable_sort(items.begin(), items.end(),
                   [](const T &a, const T &b) { return a.start_m < b.start_m; });
}

// 0 outside the curve, 1 in its body, linear on the transitions at both ends.
double curve_ramp(const config::Curve &c, double chainage_m) {
  if (c.transition_m <= 0.0) {
    return 1.0;
  }
  const double from_start = chainage_m - c.start_m;
  const double to_end = c.end_m - chainage_m;
  return std::clamp(std::min(from_start, to_end) / c.transition_m, 0.0, 1.0);
}

// Shortens overlapping neighbours in proportion to their lengths until they touch,
// left to right; shortening a curve never makes it overlap the one before it.
void clip_overlaps(std::vector<VerticalCurve> &curves) {
  for (std::size_t k = 0; k + 1 < curves.size(); ++k) {
    VerticalCurve &a = curves[k];
    VerticalCurve &b = curves[k + 1];
    const double half_a_m = a.end_m - a.change_m;
    const double half_b_m = b.change_m - b.start_m;
    const double gap_m = b.change_m - a.change_m;
    if (half_a_m + half_b_m > gap_m) {
      const double scale = gap_m / (half_a_m + half_b_m);
      a.start_m = a.change_m - scale * (a.change_m - a.start_m);
      a.end_m = a.change_m + scale * half_a_m;
      b.start_m = a.end_m;
      b.end_m = b.change_m + scale * (b.end_m - b.change_m);
    }
  }
}

} // namespace

std::vector<VerticalCurve> designed_vertical_curves(const config::Line &line) {
  std::vector<config::Gradient> gradients = line.gradients;
  sort_by_start(gradients);
  const double radius_m = std::max(line.vertical_curve_radius_m, 0.0);
  std::vector<VerticalCurve> out;
  const auto add_change = [&](double at_m, double before, double after) {
    if (at_m <= 0.0 || at_m >= line.length_m || before == after) {
      return; // the grade continues beyond the ends of the line
    }
    const double half_m = 0.5 * radius_m * std::abs(after - before);
    out.push_back({at_m, at_m - half_m, at_m + half_m, before, after});
  };
  double grade = 0.0; // of the track just before chainage position_m
  double position_m = 0.0;
  for (const auto &g : gradients) {
    if (g.start_m > position_m) { // level track on [position_m, g.start_m)
      add_change(position_m, grade, 0.0);
      grade = 0.0;
    }
    add_change(g.start_m, grade, g.slope);
    grade = g.slope;
    position_m = g.end_m;
  }
  add_change(position_m, grade, 0.0);
  return out;
}

const config::TrackPiece *piece_at(const config::Line &line, double p_m) {
  if (line.pieces.empty() || p_m < line.pieces.front().start_m || p_m > line.pieces.back().end_m) {
    return nullptr;
  }
  for (const auto &piece : line.pieces) {
    if (p_m < piece.end_m) {
      return &piece;
    }
  }
  return &line.pieces.back();
}

double physical_chainage_m(const config::Line &line, double p_m) {
  const config::TrackPiece *piece = piece_at(line, p_m);
  if (piece == nullptr) {
    return p_m;
  }
  return piece->direction < 0 ? piece->end_m - p_m : p_m - piece->start_m;
}

bool is_circuit(const config::Line &line) {
  return !line.pieces.empty();
}

double circuit_chainage_m(const config::Line &line, double p_m) {
  if (!is_circuit(line)) {
    return p_m;
  }
  const double length_m = line.length_m;
  const double place_m = p_m - length_m * std::floor(p_m / length_m);
  return place_m < length_m ? place_m : 0.0; // a rounding residue below 0 lands on length_m
}

double distance_ahead_m(const config::Line &line, double from_m, double to_m, double behind_m) {
  const double difference_m = to_m - from_m;
  if (!is_circuit(line)) {
    return difference_m;
  }
  const double length_m = line.length_m;
  return difference_m - length_m * std::floor((difference_m + behind_m) / length_m);
}

double distance_ahead_m(const config::Line &line, double from_m, double to_m) {
  return distance_ahead_m(line, from_m, to_m, 0.5 * line.length_m);
}

double running_chainage_near_m(const config::Line &line, double reference_m, double p_m,
                               double behind_m) {
  return is_circuit(line) ? reference_m + distance_ahead_m(line, reference_m, p_m, behind_m) : p_m;
}

double running_chainage_near_m(const config::Line &line, double reference_m, double p_m) {
  return running_chainage_near_m(line, reference_m, p_m, 0.5 * line.length_m);
}

double running_chainage_m(const config::Line &line, double position_m, std::uint32_t lap) {
  return is_circuit(line) ? position_m + static_cast<double>(lap) * line.length_m : position_m;
}

bool extent_overlaps(const config::Line &line, double rear_m, double front_m, double start_m,
                     double end_m) {
  if (rear_m < end_m && start_m < front_m) {
    return true;
  }
  const double length_m = line.length_m;
  return is_circuit(line) && rear_m < 0.0 && rear_m + length_m < end_m &&
         start_m < front_m + length_m;
}

LineGeometry::LineGeometry(const config::Line &line) : line_(line), circuit_(is_circuit(line)) {
  sort_by_start(line_.curves);
  sort_by_start(line_.gradients);
  sort_by_start(line_.tunnels);
  sort_by_start(line_.speed_limits);
  std::stable_sort(line_.stations.begin(), line_.stations.end(),
                   [](const config::Station &a, const config::Station &b) {
                     return a.stopping_point_m < b.stopping_point_m;
                   });

  if (const auto *g = find_containing(line_.gradients, 0.0)) {
    start_grade_ = g->slope;
  }
  vertical_curves_ = designed_vertical_curves(line_);
  clip_overlaps(vertical_curves_);
  for (const auto &c : vertical_curves_) {
    grade_knots_.push_back({c.start_m, c.grade_before, 0.0});
    grade_knots_.push_back({c.end_m, c.grade_after, 0.0});
  }
  for (std::size_t i = 1; i < grade_knots_.size(); ++i) {
    const GradeKnot &a = grade_knots_[i - 1];
    grade_knots_[i].elevation_m = a.elevation_m + 0.5 * (a.grade + grade_knots_[i].grade) *
                                                      (grade_knots_[i].chainage_m - a.chainage_m);
  }
  elevation_at_zero_m_ = elevation_above_first_knot_m(0.0);
}

double LineGeometry::place_m(double chainage_m) const {
  return circuit_ ? circuit_chainage_m(line_, chainage_m) : chainage_m;
}

template <typename F> void LineGeometry::for_each_lap(double from_m, double to_m, F &&f) const {
  if (!circuit_) {
    f(from_m, to_m, 0.0, true);
    return;
  }
  const double length_m = line_.length_m;
  // A range of a lap or more covers every place once: one lap from from_m.
  to_m = std::min(to_m, from_m + length_m);
  double offset_m = length_m * std::floor(from_m / length_m);
  double start_m = from_m - offset_m;
  bool first = true;
  while (to_m - offset_m > length_m) {
    f(start_m, length_m, offset_m, first);
    offset_m += length_m;
    start_m = 0.0;
    first = false;
  }
  f(start_m, to_m - offset_m, offset_m, first);
}

double LineGeometry::grade_at(double chainage_m) const {
  chainage_m = place_m(chainage_m);
  if (grade_knots_.empty()) {
    return start_grade_;
  }
  const auto after =
      std::upper_bound(grade_knots_.begin(), grade_knots_.end(), chainage_m,
                       [](double x, const GradeKnot &knot) { return x < knot.chainage_m; });
  if (after == grade_knots_.begin()) {
    return grade_knots_.front().grade;
  }
  const GradeKnot &a = *(after - 1);
  if (after == grade_knots_.end()) {
    return a.grade;
  }
  const GradeKnot &b = *after; // b.chainage_m > chainage_m >= a.chainage_m
  return a.grade +
         (b.grade - a.grade) * (chainage_m - a.chainage_m) / (b.chainage_m - a.chainage_m);
}

double LineGeometry::elevation_above_first_knot_m(double chainage_m) const {
  if (grade_knots_.empty()) {
    return start_grade_ * chainage_m;
  }
  const auto after =
      std::upper_bound(grade_knots_.begin(), grade_knots_.end(), chainage_m,
                       [](double x, const GradeKnot &knot) { return x < knot.chainage_m; });
  if (after == grade_knots_.begin()) {
    const GradeKnot &first = grade_knots_.front();
    return first.grade * (chainage_m - first.chainage_m);
  }
  const GradeKnot &a = *(after - 1);
  const double run_m = chainage_m - a.chainage_m;
  if (after == grade_knots_.end()) {
    return a.elevation_m + a.grade * run_m;
  }
  const GradeKnot &b = *after;
  const double grade_change_per_m = (b.grade - a.grade) / (b.chainage_m - a.chainage_m);
  return a.elevation_m + a.grade * run_m + 0.5 * grade_change_per_m * run_m * run_m;
}

double LineGeometry::elevation_m(double chainage_m) const {
  return elevation_above_first_knot_m(place_m(chainage_m)) - elevation_at_zero_m_;
}

double LineGeometry::mean_grade(double from_m, double to_m) const {
  if (from_m == to_m) {
    return grade_at(from_m);
  }
  // A circuit closes in height (its DOWN track falls what UP rises): one elevation per place.
  return (elevation_above_first_knot_m(place_m(to_m)) -
          elevation_above_first_knot_m(place_m(from_m))) /
         (to_m - from_m);
}

double LineGeometry::min_grade(double from_m, double to_m) const {
  if (from_m > to_m) {
    std::swap(from_m, to_m);
  }
  // Linear between knots: the minimum is at an end or at a knot inside.
  double lowest = std::min(grade_at(from_m), grade_at(to_m));
  for_each_lap(from_m, to_m, [&](double a_m, double b_m, double, bool) {
    for (const auto &knot : grade_knots_) {
      if (knot.chainage_m >= a_m && knot.chainage_m <= b_m) {
        lowest = std::min(lowest, knot.grade);
      }
    }
  });
  return lowest;
}

TrackConditions LineGeometry::conditions_under(double rear_m, double front_m) const {
  TrackConditions out = conditions_at(0.5 * (rear_m + front_m));
  out.grade = mean_grade(rear_m, front_m);
  return out;
}

TrackConditions LineGeometry::conditions_at(double chainage_m) const {
  chainage_m = place_m(chainage_m);
  TrackConditions out;
  out.grade = grade_at(chainage_m);
  if (const auto *c = find_containing(line_.curves, chainage_m)) {
    const double ramp = curve_ramp(*c, chainage_m);
    if (ramp > 0.0) {
      out.curvature_per_m = static_cast<double>(c->direction) * ramp / c->radius_m;
      out.curve_radius_m = c->radius_m / ramp;
      out.superelevation_rad = ramp * c->superelevation_rad;
    }
  }
  if (const auto *t = find_containing(line_.tunnels, chainage_m)) {
    out.in_tunnel = true;
    out.tunnel_length_m = t->end_m - t->start_m;
  }
  return out;
}

double LineGeometry::speed_limit_at(double chainage_m) const {
  const auto *l = find_containing(line_.speed_limits, place_m(chainage_m));
  return l != nullptr ? l->limit_mps : line_.line_speed_limit_mps;
}

double LineGeometry::speed_limit_over(double rear_m, double front_m) const {
  if (rear_m > front_m) {
    std::swap(rear_m, front_m);
  }
  double limit = std::numeric_limits<double>::infinity();
  for_each_lap(rear_m, front_m, [&](double a_m, double b_m, double, bool) {
    limit = std::min(limit, speed_limit_within(a_m, b_m));
  });
  return limit;
}

double LineGeometry::speed_limit_within(double rear_m, double front_m) const {
  // A limit [start, end) applies while any point of [rear, front] is in it. The line
  // speed applies if some point of [rear, front] is in no limit.
  double limit = std::numeric_limits<double>::infinity();
  double covered_to = rear_m; // [rear_m, covered_to) lies in limits seen so far
  bool gap = false;
  for (const auto &l : line_.speed_limits) {
    if (l.end_m <= rear_m) {
      continue;
    }
    if (l.start_m > front_m) {
      break;
    }
    limit = std::min(limit, l.limit_mps);
    if (l.start_m > covered_to) {
      gap = true;
    }
    covered_to = std::max(covered_to, l.end_m);
  }
  if (gap || covered_to <= front_m) {
    limit = std::min(limit, line_.line_speed_limit_mps);
  }
  return limit;
}

std::vector<LineGeometry::LimitChange> LineGeometry::limit_changes(double from_m,
                                                                   double to_m) const {
  std::vector<LimitChange> out;
  for_each_lap(from_m, to_m, [&](double a_m, double b_m, double offset_m, bool first) {
    for (const auto &l : line_.speed_limits) {
      // On a later lap a limit from chainage 0 begins where the lap begins.
      if ((l.start_m > a_m || (!first && l.start_m == a_m)) && l.start_m <= b_m) {
        out.push_back({l.start_m + offset_m, l.limit_mps});
      }
    }
  });
  return out;
}

const config::Station *LineGeometry::station(const std::string &id) const {
  for (const auto &s : line_.stations) {
    if (s.id == id) {
      return &s;
    }
  }
  return nullptr;
}

const config::StablingPoint *LineGeometry::stabling_point(const std::string &id) const {
  return line_.stabling_point(id);
}

const config::Station *LineGeometry::platform_at(double chainage_m, double overrun_m) const {
  for (const auto &s : line_.stations) {
    if (chainage_m >= s.stopping_point_m - s.platform_length_m &&
        chainage_m <= s.stopping_point_m + overrun_m) {
      return &s;
    }
  }
  return nullptr;
}

const config::Station *LineGeometry::next_station(double chainage_m, double min_distance_m) const {
  for (const auto &s : line_.stations) {
    if (s.stopping_point_m > chainage_m + min_distance_m) {
      return &s;
    }
  }
  // On a circuit the first station of the next lap.
  return circuit_ && !line_.stations.empty() ? &line_.stations.front() : nullptr;
}

} // namespace ifom
