#include "ifom/plant/multibody_excitation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ifom::plant {

namespace {

constexpr double kCoverMargin_m = 1.0;     // beyond the period's axle positions [m]
constexpr double kGradeDifference_m = 0.5; // half step of the grade's central difference [m]

} // namespace

MultibodyExcitation::MultibodyExcitation(const MultibodyModel &model, const LineGeometry &geometry,
                                         RunningSurface &surface)
    : model_(model), geometry_(geometry), surface_(surface) {
  offsets_m_ = {model.body_offset_m(), model.bogie_offset_m(0), model.bogie_offset_m(1)};
  for (std::size_t t = 0; t < kTyreCount; ++t) {
    tyre_offsets_m_[t] = model.tyre_offset_m(t);
  }
}

BodyTrack MultibodyExcitation::track_at(double chainage_m) const {
  const TrackConditions c = geometry_.conditions_at(chainage_m);
  BodyTrack out;
  out.curvature_per_m = c.curvature_per_m;
  out.cant_rad = c.curvature_per_m < 0.0 ? -c.superelevation_rad : c.superelevation_rad;
  out.vertical_curvature_per_m = (geometry_.grade_at(chainage_m + kGradeDifference_m) -
                                  geometry_.grade_at(chainage_m - kGradeDifference_m)) /
                                 (2.0 * kGradeDifference_m);
  return out;
}

void MultibodyExcitation::set_period(double t0_s, double t1_s, double x0_m, double v0_mps,
                                     double x1_m, double v1_mps) {
  if (!(t1_s > t0_s)) {
    throw std::invalid_argument("multibody excitation: the period must have t1 > t0");
  }
  const bool continues = has_period_ && t0_s == t1_s_ && x0_m == x1_m_;
  has_period_ = true;
  t0_s_ = t0_s;
  t1_s_ = t1_s;
  x0_m_ = x0_m;
  v0_mps_ = v0_mps;
  x1_m_ = x1_m;
  v1_mps_ = v1_mps;
  for (std::size_t j = 0; j < kBodyCount; ++j) {
    start_[j] = continues ? end_[j] : track_at(x0_m - offsets_m_[j]);
  }
  for (std::size_t j = 0; j < kBodyCount; ++j) {
    end_[j] = track_at(x1_m - offsets_m_[j]);
  }
  const auto [first, last] = std::minmax_element(tyre_offsets_m_.begin(), tyre_offsets_m_.end());
  surface_.cover(std::min(x0_m, x1_m) - *last - kCoverMargin_m,
                 std::max(x0_m, x1_m) - *first + kCoverMargin_m);
}

MultibodyInputs MultibodyExcitation::at(double t_s) const {
  const double h = t1_s_ - t0_s_;
  const double s = std::clamp((t_s - t0_s_) / h, 0.0, 1.0);
  const double s2 = s * s;
  const double s3 = s2 * s;
  // Cubic Hermite of the front's chainage and its derivative.
  const double x_m = (2.0 * s3 - 3.0 * s2 + 1.0) * x0_m_ + (s3 - 2.0 * s2 + s) * h * v0_mps_ +
                     (-2.0 * s3 + 3.0 * s2) * x1_m_ + (s3 - s2) * h * v1_mps_;
  const double v_mps = ((6.0 * s2 - 6.0 * s) * x0_m_ + (3.0 * s2 - 4.0 * s + 1.0) * h * v0_mps_ +
                        (-6.0 * s2 + 6.0 * s) * x1_m_ + (3.0 * s2 - 2.0 * s) * h * v1_mps_) /
                       h;
  const double g = model_.gravity_mps2();
  const auto lerp = [s](double a, double b) { return a + (b - a) * s; };

  std::array<double, kBodyCount> curvature{};
  std::array<double, kBodyCount> cant{};
  std::array<double, kBodyCount> vertical_curvature{};
  for (std::size_t j = 0; j < kBodyCount; ++j) {
    curvature[j] = lerp(start_[j].curvature_per_m, end_[j].curvature_per_m);
    cant[j] = lerp(start_[j].cant_rad, end_[j].cant_rad);
    vertical_curvature[j] =
        lerp(start_[j].vertical_curvature_per_m, end_[j].vertical_curvature_per_m);
  }
  // The car body's frame is the chord between the bogie frames: cant their mean.
  cant[0] = 0.5 * (cant[1] + cant[2]);
  MultibodyInputs in;
  const double v2 = v_mps * v_mps;
  for (std::size_t j = 0; j < kBodyCount; ++j) {
    const double sin_cant = std::sin(cant[j]);
    const double cos_cant = std::cos(cant[j]);
    in.lateral_mps2[j] = g * sin_cant - v2 * curvature[j] * cos_cant;
    in.vertical_excess_mps2[j] =
        g * cos_cant + v2 * curvature[j] * sin_cant + v2 * vertical_curvature[j] - g;
  }
  const double twist_start = 0.5 * (start_[1].cant_rad - start_[2].cant_rad);
  const double twist_end = 0.5 * (end_[1].cant_rad - end_[2].cant_rad);
  const double twist = lerp(twist_start, twist_end);
  const double twist_rate = (twist_end - twist_start) / h;
  in.twist_rad = {twist, -twist};
  in.twist_rate_radps = {twist_rate, -twist_rate};
  for (std::size_t t = 0; t < kTyreCount; ++t) {
    const auto line = (t % 2 == 0) ? WheelLine::left : WheelLine::right;
    const RunningSurface::Sample road = surface_.sample(line, x_m - tyre_offsets_m_[t]);
    in.road_m[t] = road.elevation_m;
    in.road_rate_mps[t] = v_mps * road.slope;
  }
  return in;
}

} // namespace ifom::plant
