#include "ifom/plant/roughness.hpp"

#include "ifom/common/seed_mix.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <stdexcept>

namespace ifom::plant {

namespace {

// Uniform in [0, 1): the top 53 bits of a 64-bit draw.
double uniform_closed_open(std::mt19937_64 &engine) {
  return unit_interval_of(engine());
}

void validate(const RoughnessParams &params) {
  if (!std::isfinite(params.psd_at_n0_m3) || params.psd_at_n0_m3 <= 0.0) {
    throw std::invalid_argument("roughness: G_d(n0) must be finite and > 0 m^3");
  }
  if (!std::isfinite(params.n_min_cpm) || !std::isfinite(params.n_max_cpm) ||
      params.n_min_cpm <= 0.0 || params.n_max_cpm <= params.n_min_cpm) {
    throw std::invalid_argument("roughness: the band must be finite, 0 < n_min < n_max cycle/m");
  }
  if (params.harmonics < 1) {
    throw std::invalid_argument("roughness: the number of harmonics must be >= 1");
  }
  if (!std::isfinite(params.wheel_line_spacing_m) || params.wheel_line_spacing_m < 0.0) {
    throw std::invalid_argument("roughness: the wheel lines' spacing must be finite and >= 0 m");
  }
}

} // namespace

double iso8608_psd_m3(double psd_at_n0_m3, double n_cpm) {
  return psd_at_n0_m3 * std::pow(n_cpm / kIso8608ReferenceFrequency_cpm, -kIso8608Waviness);
}

double line_coherency(const RoughnessParams &params, double n_cpm) {
  switch (params.coherence) {
  case config::SurfaceCoherence::one_profile:
    return 1.0;
  case config::SurfaceCoherence::independent:
    return 0.0;
  case config::SurfaceCoherence::isotropic:
    break;
  }
  const double x = 2.0 * std::numbers::pi * n_cpm * params.wheel_line_spacing_m;
  // x K1(x) -> 1 as x -> 0 (K1(x) ~ 1/x); K1 underflows to 0 far beyond the band.
  return x > 0.0 ? x * std::cyl_bessel_k(1.0, x) : 1.0;
}

std::uint64_t roughness_seed(std::uint64_t seed, WheelLine line) {
  // splitmix64: golden gamma increment, then the finaliser (ifom/common/seed_mix.hpp).
  return splitmix64_finalise(seed + (static_cast<std::uint64_t>(line) + 1) * kGoldenGamma);
}

RoughnessProfile::RoughnessProfile(const RoughnessParams &params, std::uint64_t seed,
                                   WheelLine line) {
  validate(params);
  std::mt19937_64 shared(roughness_seed(seed, WheelLine::left));
  std::mt19937_64 independent(roughness_seed(seed, WheelLine::right));
  const double two_pi = 2.0 * std::numbers::pi;
  const double count = static_cast<double>(params.harmonics);
  // Bin edges n_min * ratio^k, k = 0..N, ratio = (n_max / n_min)^(1/N) [-].
  const double log_ratio = std::log(params.n_max_cpm / params.n_min_cpm) / count;
  harmonics_.reserve(params.harmonics);
  double offset_rad = 0.0; // d_k, antithetic in pairs
  for (std::size_t k = 0; k < params.harmonics; ++k) {
    const double index = static_cast<double>(k);
    const double lower_cpm = params.n_min_cpm * std::exp(log_ratio * index);
    const double upper_cpm = params.n_min_cpm * std::exp(log_ratio * (index + 1.0));
    const double centre_cpm = std::sqrt(lower_cpm * upper_cpm);
    const double variance_m2 = iso8608_psd_m3(params.psd_at_n0_m3, centre_cpm) *
                               (upper_cpm - lower_cpm); // G_d(n_k) dn_k [m^2]
    const double amplitude_m = std::sqrt(2.0 * variance_m2);
    const double phase_rad = two_pi * uniform_closed_open(shared);
    offset_rad =
        k % 2 == 0 ? two_pi * uniform_closed_open(independent) : offset_rad + std::numbers::pi;
    Harmonic h{two_pi * centre_cpm, amplitude_m, phase_rad};
    if (line == WheelLine::right) {
      // rho e^(i phi) + sqrt(1 - rho^2) e^(i (phi + d)) = |m| e^(i (phi + arg m)).
      const double rho = line_coherency(params, centre_cpm);
      const std::complex<double> mix =
          rho + std::sqrt(std::max(0.0, 1.0 - rho * rho)) * std::polar(1.0, offset_rad);
      h.amplitude_m = amplitude_m * std::abs(mix);
      h.phase_rad = phase_rad + std::arg(mix);
    }
    harmonics_.push_back(h);
  }
}

double RoughnessProfile::elevation_m(double chainage_m) const {
  double z_m = 0.0;
  for (const Harmonic &h : harmonics_) {
    z_m += h.amplitude_m * std::cos(h.wavenumber_radpm * chainage_m + h.phase_rad);
  }
  return z_m;
}

} // namespace ifom::plant
