// Queries on the line: what lies under a vehicle at a chainage. Pure, no I/O.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/line_pieces.hpp"

#include <optional>
#include <vector>

namespace ifom {

// Track conditions at one chainage of the main track.
struct TrackConditions {
  double grade{};              // rise/run [-], positive uphill (see conditions_under)
  double curvature_per_m{};    // 1/radius, 0 on straight track, signed by direction [1/m]
  double curve_radius_m{};     // |1/curvature|, 0 on straight track [m]
  double superelevation_rad{}; // [rad], ramps with curvature on transitions
  bool in_tunnel{false};
  double tunnel_length_m{}; // length of the tunnel the point is in, 0 outside [m]
};

// A change of grade and the vertical curve that joins the two gradients: the grade
// varies linearly from grade_before at start_m to grade_after at end_m (a parabolic
// vertical profile of radius R = (end_m - start_m) / |grade_after - grade_before|).
struct VerticalCurve {
  double change_m{};     // where the two gradients meet (the tangents' intersection) [m]
  double start_m{};      // the grade begins to change [m]
  double end_m{};        // the grade has reached grade_after [m]
  double grade_before{}; // [-]
  double grade_after{};  // [-]
};

// Every change of grade on the main track, in order, each with its vertical curve of
// line.vertical_curve_radius_m centred on the change point (half length R |dS| / 2),
// as designed: neighbouring curves may overlap here (the loader rejects a line where
// they do). Changes are where two gradients meet or a gradient meets level track inside
// (0, length_m); the grade is taken to continue unchanged beyond both ends of the line.
std::vector<VerticalCurve> designed_vertical_curves(const config::Line &line);

// On a circuit (is_circuit, line_pieces.hpp) every query takes running chainages: any
// p_m + n length_m is the place p_m, and a range may run across the wrap (a vehicle's
// rear behind chainage 0, a look-ahead into the next lap); limit_changes gives the
// starts in the range's own running chainage.
class LineGeometry {
public:
  explicit LineGeometry(const config::Line &line);

  const config::Line &line() const { return line_; }

  // Grade (with the vertical curves), curvature, superelevation and tunnel at one
  // chainage.
  TrackConditions conditions_at(double chainage_m) const;
  // What a vehicle on [rear_m, front_m] runs on: the conditions at its centre, except
  // the grade, which is the mean over its length, (z(front) - z(rear)) / (front - rear):
  // the grade force on a body of uniformly distributed mass.
  TrackConditions conditions_under(double rear_m, double front_m) const;

  double grade_at(double chainage_m) const; // [-]
  // Height of the track above its height at chainage 0, the integral of the grade [m].
  double elevation_m(double chainage_m) const;
  // Mean grade over [from_m, to_m] (the grade at from_m when they coincide) [-].
  double mean_grade(double from_m, double to_m) const;
  // Lowest grade anywhere on [from_m, to_m] (the steepest downhill when < 0) [-].
  double min_grade(double from_m, double to_m) const;
  // The vertical curves as built: designed_vertical_curves with overlapping neighbours
  // shortened in proportion until they touch (only a hand-built Line can have them).
  const std::vector<VerticalCurve> &vertical_curves() const { return vertical_curves_; }

  // Permitted speed at one chainage (line speed where no limit applies) [m/s].
  double speed_limit_at(double chainage_m) const;
  // Most restrictive limit over [rear_m, front_m] (the whole vehicle) [m/s].
  double speed_limit_over(double rear_m, double front_m) const;

  // Speed-limit changes ahead: the start chainage and value of every limit that
  // begins in (from_m, to_m], in order. Used for braking curves.
  struct LimitChange {
    double start_m;
    double limit_mps;
  };
  std::vector<LimitChange> limit_changes(double from_m, double to_m) const;

  const config::Station *station(const std::string &id) const; // nullptr if unknown
  // First station whose stopping point is beyond chainage_m + min_distance_m (on a
  // circuit, chainage_m in [0, length_m); beyond the last: the first, of the next lap).
  const config::Station *next_station(double chainage_m, double min_distance_m = 1.0) const;
  // The station whose platform holds a front at chainage_m: [stopping_point_m -
  // platform_length_m, stopping_point_m + overrun_m] (a stop a little beyond the
  // stopping point still stands at it); nullptr between platforms. Main track chainage.
  const config::Station *platform_at(double chainage_m, double overrun_m = 0.0) const;
  // A stabling point (on a side track; never a station): nullptr if unknown.
  const config::StablingPoint *stabling_point(const std::string &id) const;

private:
  // The grade profile: linear between consecutive knots, constant before the first and
  // after the last; two knots at one chainage make a step (no vertical curve).
  struct GradeKnot {
    double chainage_m;
    double grade;
    double elevation_m; // above the first knot [m]
  };
  double elevation_above_first_knot_m(double chainage_m) const;
  // The place in [0, length_m) of a running chainage on a circuit; chainage_m elsewhere.
  double place_m(double chainage_m) const;
  // f(a_m, b_m, offset_m, first) for each lap's part [a_m, b_m] (within [0, length_m])
  // of [from_m, to_m] on a circuit (at most one lap from from_m: beyond it the places
  // repeat), offset_m the running chainage of that lap's 0;
  // f(from_m, to_m, 0, true) on other lines.
  template <typename F> void for_each_lap(double from_m, double to_m, F &&f) const;
  // speed_limit_over on one lap's part.
  double speed_limit_within(double rear_m, double front_m) const;

  config::Line line_;
  bool circuit_{false};
  std::vector<VerticalCurve> vertical_curves_;
  std::vector<GradeKnot> grade_knots_;
  double start_grade_{};         // grade at chainage 0 and before [-]
  double elevation_at_zero_m_{}; // elevation_above_first_knot_m(0) [m]
};

} // namespace ifom
