// The multibody model's inputs over one control period, from the longitudinal motion
// and the line: where the car body, the bogies and the axles are, the curvature, cant
// and vertical curvature under them, and the running surface under every tyre.
//
// Within the period [t0, t1] the front's chainage is the cubic Hermite interpolant of
// the longitudinal plant's (x, v) at both ends (C1 across periods). The track
// conditions under the three bodies are taken at both ends and interpolated linearly
// in time (they are piecewise linear in the chainage). The running surface is sampled
// at every call (RunningSurface, the grid covering the period's axle positions).
#pragma once

#include "ifom/common/line_geometry.hpp"
#include "ifom/plant/multibody_model.hpp"
#include "ifom/plant/running_surface.hpp"

#include <array>

namespace ifom::plant {

// Track conditions under one body at one chainage.
struct BodyTrack {
  double curvature_per_m{};          // > 0 to the left [1/m]
  double cant_rad{};                 // superelevation signed like the curvature [rad]
  double vertical_curvature_per_m{}; // d grade / dx, > 0 in a sag [1/m]
};

class MultibodyExcitation {
public:
  // References must outlive the excitation.
  MultibodyExcitation(const MultibodyModel &model, const LineGeometry &geometry,
                      RunningSurface &surface);

  // The period [t0_s, t1_s] (t1 > t0) with the front at x0 [m] moving at v0 [m/s] at
  // t0 and at x1, v1 at t1. Covers the running surface under the axles.
  void set_period(double t0_s, double t1_s, double x0_m, double v0_mps, double x1_m, double v1_mps);
  // The inputs at t in [t0, t1].
  MultibodyInputs at(double t_s) const;

  BodyTrack track_at(double chainage_m) const;

private:
  const MultibodyModel &model_;
  const LineGeometry &geometry_;
  RunningSurface &surface_;
  bool has_period_{false};
  double t0_s_{0.0};
  double t1_s_{1.0};
  double x0_m_{0.0};
  double v0_mps_{0.0};
  double x1_m_{0.0};
  double v1_mps_{0.0};
  std::array<BodyTrack, kBodyCount> start_{};  // under body, front and rear bogie at t0
  std::array<BodyTrack, kBodyCount> end_{};    // at t1
  std::array<double, kBodyCount> offsets_m_{}; // behind the front
  std::array<double, kTyreCount> tyre_offsets_m_{};
};

} // namespace ifom::plant
