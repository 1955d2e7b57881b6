// Running-surface roughness of the track beam, one profile per running-wheel line,
// after ISO 8608 (displacement PSD G_d(n) = G_d(n0) (n / n0)^-w). The multibody model
// reads it through RunningSurface (running_surface.hpp), sampled on a grid.
//
// The profile is a harmonic superposition z(x) = sum_k a_k cos(2 pi n_k x + phi_k) with
// log-spaced spatial frequencies: the band [n_min, n_max] is cut into N bins of equal
// width in log(n), n_k is the geometric centre of bin k, dn_k its width and
// a_k = sqrt(2 G_d(n_k) dn_k). For w = 2 (the only waviness here) G_d(n_k) dn_k is
// exactly the integral of G_d over the bin, so the variance of z is exactly
// G_d(n0) n0^2 (1/n_min - 1/n_max). Log spacing puts the same number of harmonics in
// every octave, and the frequencies have no common period, so the profile does not
// repeat along the line.
//
// Determinism: the phases phi_k = 2 pi u_k come from the raw 64-bit outputs of
// std::mt19937_64 (u_k = top 53 bits * 2^-53, in [0, 1)), not from
// std::uniform_real_distribution (implementation-defined), so a seed gives the same
// surface with any standard library. The surface is a function of chainage only:
// every vehicle passing a place sees the same elevation there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ifom::plant {

// ISO 8608 reference spatial frequency n0 [cycle/m].
inline constexpr double kIso8608ReferenceFrequency_cpm = 0.1;
// ISO 8608 waviness w of the displacement PSD [-].
inline constexpr double kIso8608Waviness = 2.0;
// ISO 8608 class A, G_d(n0): the class's tabulated geometric mean, 16e-6 m^3 (class A
// spans G_d(n0) <= 32e-6 m^3; each class's mean is half its upper bound)
// [m^3 = m^2/(cycle/m)].
inline constexpr double kIso8608ClassA_m3 = 16e-6;

// The running-wheel line of the beam's running surface.
enum class WheelLine : std::uint32_t { left = 0, right = 1 };

struct RoughnessParams {
  double psd_at_n0_m3{kIso8608ClassA_m3}; // G_d(n0) [m^3], > 0
  double n_min_cpm{0.011};                // lower band edge, ISO 8608's band [cycle/m], > 0
  double n_max_cpm{2.83};                 // upper band edge, ISO 8608's band [cycle/m], > n_min
  std::size_t harmonics{512};             // N, cosines over the band (64 per octave) [-], >= 1
};

// ISO 8608 displacement PSD G_d(n) = G_d(n0) (n / n0)^-w with w = 2 [m^3], n [cycle/m].
double iso8608_psd_m3(double psd_at_n0_m3, double n_cpm);

// The phase seed of one wheel line: splitmix64 finaliser (Steele, Lea, Flood 2014) of
// seed + (line index + 1) * golden gamma, i.e. the (index + 1)-th splitmix64 output
// from seed, so the two lines' phases are independent.
std::uint64_t roughness_seed(std::uint64_t seed, WheelLine line);

class RoughnessProfile {
public:
  // Throws std::invalid_argument on a non-finite or out-of-range parameter.
  RoughnessProfile(const RoughnessParams &params, std::uint64_t seed, WheelLine line);

  struct Harmonic {
    double wavenumber_radpm; // 2 pi n_k [rad/m]
    double amplitude_m;      // a_k [m]
    double phase_rad;        // phi_k [rad]
  };

  // Elevation of the running surface at chainage_m [m] (zero mean) [m].
  double elevation_m(double chainage_m) const;
  // z(x) = sum a_k cos(wavenumber_k x + phase_k) (RunningSurface samples it on a grid).
  const std::vector<Harmonic> &harmonics() const { return harmonics_; }

private:
  std::vector<Harmonic> harmonics_;
};

} // namespace ifom::plant
