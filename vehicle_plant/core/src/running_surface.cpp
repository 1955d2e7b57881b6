#include "ifom/plant/running_surface.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ifom::plant {

namespace {

constexpr std::size_t kLineCount = 2;
constexpr std::int64_t kStencilBefore = 1; // Catmull-Rom uses samples j-1 .. j+2
constexpr std::int64_t kStencilAfter = 2;

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

} // namespace

RunningSurface::RunningSurface(const RoughnessParams &params, std::uint64_t seed, double spacing_m)
    : spacing_m_(spacing_m) {
  if (!std::isfinite(spacing_m) || spacing_m <= 0.0) {
    throw std::invalid_argument("running surface: grid spacing must be finite and > 0 m");
  }
  for (std::size_t l = 0; l < kLineCount; ++l) {
    const RoughnessProfile profile(params, seed, static_cast<WheelLine>(l));
    LineSamples &line = lines_[l];
    for (const auto &h : profile.harmonics()) {
      line.wavenumber_radpm.push_back(h.wavenumber_radpm);
      line.amplitude_m.push_back(h.amplitude_m);
      line.phase_rad.push_back(h.phase_rad);
      line.twice_cos_step.push_back(2.0 * std::cos(h.wavenumber_radpm * spacing_m));
    }
  }
}

void RunningSurface::compute_block(const LineSamples &line, std::int64_t block, double *out) const {
  const auto n = static_cast<Eigen::Index>(line.amplitude_m.size());
  const Eigen::Map<const Eigen::ArrayXd> amplitude_m(line.amplitude_m.data(), n);
  const Eigen::Map<const Eigen::ArrayXd> twice_cos_step(line.twice_cos_step.data(), n);
  // Each harmonic's cos(k x + phi) at the sample before the block's first and at it.
  const double x0_m = static_cast<double>(block * kBlockSamples) * spacing_m_;
  Eigen::ArrayXd previous(n);
  Eigen::ArrayXd current(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double angle = line.wavenumber_radpm[i] * x0_m + line.phase_rad[i];
    current(k) = std::cos(angle);
    previous(k) = std::cos(angle - line.wavenumber_radpm[i] * spacing_m_);
  }
  for (int j = 0; j < kBlockSamples; ++j) {
    out[j] = (amplitude_m * current).sum();
    // cos(a + w) = 2 cos(w) cos(a) - cos(a - w), w = k h.
    previous = twice_cos_step * current - previous;
    previous.swap(current);
  }
}

void RunningSurface::cover(double from_m, double to_m) {
  if (!std::isfinite(from_m) || !std::isfinite(to_m) || to_m < from_m) {
    throw std::invalid_argument("running surface: invalid range to cover");
  }
  const auto first_sample =
      static_cast<std::int64_t>(std::floor(from_m / spacing_m_)) - kStencilBefore;
  const auto last_sample = static_cast<std::int64_t>(std::floor(to_m / spacing_m_)) + kStencilAfter;
  const std::int64_t lo = floor_div(first_sample, kBlockSamples);
  const std::int64_t hi = floor_div(last_sample, kBlockSamples);
  if (block_count_ > 0 && lo >= first_block_ && hi < first_block_ + block_count_) {
    return;
  }
  const std::int64_t count = hi - lo + 1;
  for (LineSamples &line : lines_) {
    std::vector<double> window(static_cast<std::size_t>(count * kBlockSamples));
    for (std::int64_t b = lo; b <= hi; ++b) {
      double *out = window.data() + (b - lo) * kBlockSamples;
      if (block_count_ > 0 && b >= first_block_ && b < first_block_ + block_count_) {
        const double *kept = line.window.data() + (b - first_block_) * kBlockSamples;
        std::copy(kept, kept + kBlockSamples, out);
      } else {
        compute_block(line, b, out);
        ++blocks_computed_;
      }
    }
    line.window = std::move(window);
  }
  first_block_ = lo;
  block_count_ = count;
}

RunningSurface::Sample RunningSurface::sample(WheelLine wheel_line, double chainage_m) const {
  const LineSamples &line = lines_[static_cast<std::size_t>(wheel_line)];
  const double u = chainage_m / spacing_m_;
  const double cell = std::floor(u);
  const double t = u - cell;
  const std::int64_t j = static_cast<std::int64_t>(cell) - first_block_ * kBlockSamples;
  if (block_count_ == 0 || j - kStencilBefore < 0 ||
      j + kStencilAfter >= block_count_ * kBlockSamples) {
    throw std::out_of_range("running surface: chainage " + std::to_string(chainage_m) +
                            " m not covered");
  }
  const double *z = line.window.data() + j;
  const double p0 = z[-1];
  const double p1 = z[0];
  const double p2 = z[1];
  const double p3 = z[2];
  // Catmull-Rom: tangents m1 = (p2 - p0) / 2, m2 = (p3 - p1) / 2 (per cell).
  const double a = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3;
  const double b = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3;
  const double c = -0.5 * p0 + 0.5 * p2;
  Sample out;
  out.elevation_m = ((a * t + b) * t + c) * t + p1;
  out.slope = ((3.0 * a * t + 2.0 * b) * t + c) / spacing_m_;
  return out;
}

} // namespace ifom::plant
