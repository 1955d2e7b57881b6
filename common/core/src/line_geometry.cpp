#include "ifom/common/line_geometry.hpp"

#include <algorithm>
#include <cmath>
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

} // namespace

LineGeometry::LineGeometry(const config::Line &line) : line_(line) {
  sort_by_start(line_.curves);
  sort_by_start(line_.gradients);
  sort_by_start(line_.tunnels);
  sort_by_start(line_.speed_limits);
  std::stable_sort(line_.stations.begin(), line_.stations.end(),
                   [](const config::Station &a, const config::Station &b) {
                     return a.stopping_point_m < b.stopping_point_m;
                   });
}

TrackConditions LineGeometry::conditions_at(double chainage_m) const {
  TrackConditions out;
  if (const auto *g = find_containing(line_.gradients, chainage_m)) {
    out.grade = g->slope;
  }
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
  const auto *l = find_containing(line_.speed_limits, chainage_m);
  return l != nullptr ? l->limit_mps : line_.line_speed_limit_mps;
}

double LineGeometry::speed_limit_over(double rear_m, double front_m) const {
  if (rear_m > front_m) {
    std::swap(rear_m, front_m);
  }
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
  for (const auto &l : line_.speed_limits) {
    if (l.start_m > from_m && l.start_m <= to_m) {
      out.push_back({l.start_m, l.limit_mps});
    }
  }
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

const config::Station *LineGeometry::next_station(double chainage_m, double min_distance_m) const {
  for (const auto &s : line_.stations) {
    if (s.stopping_point_m > chainage_m + min_distance_m) {
      return &s;
    }
  }
  return nullptr;
}

} // namespace ifom
