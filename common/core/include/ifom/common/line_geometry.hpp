// Queries on the line: what lies under a vehicle at a chainage. Pure, no I/O.
#pragma once

#include "ifom/common/config.hpp"

#include <optional>

namespace ifom {

// Track conditions at one chainage of the main track.
struct TrackConditions {
  double grade{};              // rise/run [-], positive uphill
  double curvature_per_m{};    // 1/radius, 0 on straight track, signed by direction [1/m]
  double curve_radius_m{};     // |1/curvature|, 0 on straight track [m]
  double superelevation_rad{}; // [rad], ramps with curvature on transitions
  bool in_tunnel{false};
  double tunnel_length_m{};    // length of the tunnel the point is in, 0 outside [m]
};

class LineGeometry {
public:
  explicit LineGeometry(const config::Line &line);

  const config::Line &line() const { return line_; }

  TrackConditions conditions_at(double chainage_m) const;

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
  // First station whose stopping point is beyond chainage_m + min_distance_m.
  const config::Station *next_station(double chainage_m, double min_distance_m = 1.0) const;

private:
  config::Line line_;
};

} // namespace ifom
