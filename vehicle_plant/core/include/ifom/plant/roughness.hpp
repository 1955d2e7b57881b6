// Running-surface roughness of the track beam: one profile per running-wheel line,
// each after ISO 8608 (displacement PSD G_d(n) = G_d(n0) (n / n0)^-w, w = 2), the two
// coherent as on one surface. The multibody model reads it through RunningSurface
// (running_surface.hpp), sampled on a grid. Parameters: the line file's
// `running_surface` block (config::RunningSurfaceParams; docs/equations.md, "Running
// surface").
//
// The left line is a harmonic superposition z_L(x) = sum_k a_k cos(2 pi n_k x + phi_k)
// with log-spaced spatial frequencies: the band [n_min, n_max] is cut into N bins of
// equal width in log(n), n_k is the geometric centre of bin k, dn_k its width and
// a_k = sqrt(2 G_d(n_k) dn_k). For w = 2 G_d(n_k) dn_k is exactly the integral of G_d
// over the bin, so the variance of z is exactly G_d(n0) n0^2 (1/n_min - 1/n_max). Log
// spacing puts the same number of harmonics in every octave, and the frequencies have
// no common period, so the profile does not repeat along the line.
//
// The right line mixes, per harmonic, the left line's (shared) phase and an
// independent one with the weights of the Cholesky factor of the two lines' spectral
// matrix G_d [1 rho; rho 1] (the spectral representation of a bivariate process,
// Shinozuka and Deodatis 1991, Appl. Mech. Rev. 44(4) 191-204):
//   z_R(x) = sum_k a_k [rho_k cos(2 pi n_k x + phi_k) + sqrt(1 - rho_k^2) cos(2 pi n_k x + phi_k +
//   d_k)],
// rho_k = line_coherency(n_k), d_k the independent phase offset. Then E[G_R] = G_d and
// E[G_LR] = rho G_d. The offsets are antithetic in pairs of neighbouring harmonics
// (d_{2m+1} = d_{2m} + pi, d_{2m} uniform): the terms in cos(d) that make one
// realization's cross-spectrum and right-line PSD scatter around their expectations
// cancel pair by pair (neighbours differ in a_k^2 by 1 %), so in any band of a few
// harmonics both follow the model closely. rho = 1 gives one profile under both lines
// (bit for bit), rho = 0 independent lines.
//
// Determinism: the phases phi_k = 2 pi u_k and offsets d_2m = 2 pi u_m come from the
// raw 64-bit outputs of std::mt19937_64 (u = top 53 bits * 2^-53, in [0, 1)), not from
// std::uniform_real_distribution (implementation-defined), so a seed gives the same
// surface with any standard library. The surface is a function of chainage only:
// every vehicle passing a place sees the same elevation there.
#pragma once

#include "ifom/common/config.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ifom::plant {

// ISO 8608 reference spatial frequency n0 [cycle/m].
inline constexpr double kIso8608ReferenceFrequency_cpm = 0.1;
// ISO 8608 waviness w of the displacement PSD [-].
inline constexpr double kIso8608Waviness = 2.0;

// The running-wheel line of the beam's running surface.
enum class WheelLine : std::uint32_t { left = 0, right = 1 };

using RoughnessParams = config::RunningSurfaceParams;

// ISO 8608 displacement PSD G_d(n) = G_d(n0) (n / n0)^-w with w = 2 [m^3], n [cycle/m].
double iso8608_psd_m3(double psd_at_n0_m3, double n_cpm);

// The coherency of the two lines, rho(n) = G_LR(n) / G_d(n), the real normalized
// cross-spectrum at n [cycle/m] (the magnitude-squared coherence is rho^2) [-]:
//   isotropic:   rho = x K1(x), x = 2 pi n b, b = wheel_line_spacing_m, K1 the modified
//                Bessel function of the second kind; the cross-spectrum of two parallel
//                tracks b apart on a homogeneous isotropic surface (Dodds and Robson
//                1973, J. Sound Vib. 31(2) 175-183; Kamash and Robson 1978, J. Sound
//                Vib. 57(1) 89-100) whose track PSD is ISO 8608's with w = 2, for which
//                the isotropic integral has this closed form (docs/equations.md);
//   one_profile: 1;   independent: 0.
double line_coherency(const RoughnessParams &params, double n_cpm);

// The phase seed of one wheel line: splitmix64 finaliser (Steele, Lea, Flood 2014) of
// seed + (line index + 1) * golden gamma, i.e. the (index + 1)-th splitmix64 output
// from seed: the left line's phases and the right line's independent offsets.
std::uint64_t roughness_seed(std::uint64_t seed, WheelLine line);

class RoughnessProfile {
public:
  // The profile of one wheel line (the right line is built on the left's phases).
  // Throws std::invalid_argument on a non-finite or out-of-range parameter.
  RoughnessProfile(const RoughnessParams &params, std::uint64_t seed, WheelLine line);

  struct Harmonic {
    double wavenumber_radpm; // 2 pi n_k [rad/m]
    double amplitude_m;      // this line's: a_k left, a_k |rho_k + c_k e^(i d_k)| right [m]
    double phase_rad;        // this line's: phi_k left, phi_k + arg(...) right [rad]
  };

  // Elevation of the running surface at chainage_m [m] (zero mean) [m].
  double elevation_m(double chainage_m) const;
  // z(x) = sum a_k cos(wavenumber_k x + phase_k) (RunningSurface samples it on a grid).
  const std::vector<Harmonic> &harmonics() const { return harmonics_; }

private:
  std::vector<Harmonic> harmonics_;
};

} // namespace ifom::plant
