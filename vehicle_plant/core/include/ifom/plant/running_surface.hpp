// The running surface under a vehicle: the ISO 8608 roughness of both running-wheel
// lines, coherent as on one beam top (roughness.hpp), sampled on a fixed grid of the
// line and interpolated, so that the multibody right-hand side never sums the 512
// harmonics itself.
//
// Grid: samples z_j = z(j h), j integer, h = grid spacing (0.025 m: 14 samples per
// shortest wavelength, 0.35 m). The grid is cut into blocks of kBlockSamples samples;
// each block is computed when a vehicle first needs it: the cosine of every harmonic is
// evaluated exactly at the sample before the block's first and at the first, then
// advanced sample by sample by cos(a + k h) = 2 cos(k h) cos(a) - cos(a - k h). A
// block's values depend on the seed, the wheel line and the block index only, so every
// vehicle computes the same numbers, bit for bit, at the same place. Between samples:
// Catmull-Rom cubic (C1: elevation and slope continuous), slope dz/dx analytic.
#pragma once

#include "ifom/plant/roughness.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace ifom::plant {

class RunningSurface {
public:
  static constexpr int kBlockSamples = 512;
  static constexpr double kDefaultSpacing_m = 0.025;

  struct Sample {
    double elevation_m{}; // [m]
    double slope{};       // dz/dx [-]
  };

  // Throws std::invalid_argument on invalid roughness parameters or spacing <= 0.
  RunningSurface(const RoughnessParams &params, std::uint64_t seed,
                 double spacing_m = kDefaultSpacing_m);

  // Makes [from_m, to_m] available to sample() (computes missing blocks; keeps only
  // the blocks the range needs).
  void cover(double from_m, double to_m);
  // Elevation and slope at chainage_m of one wheel line; chainage_m must lie in the
  // last range given to cover() (else std::out_of_range).
  Sample sample(WheelLine line, double chainage_m) const;

  // Blocks computed so far, per wheel line and block [-].
  long blocks_computed() const { return blocks_computed_; }

private:
  struct LineSamples {
    std::vector<double> twice_cos_step; // 2 cos(k_i h) per harmonic
    std::vector<double> wavenumber_radpm;
    std::vector<double> amplitude_m;
    std::vector<double> phase_rad;
    std::vector<double> window; // samples of blocks [first_block_, first_block_ + blocks_)
  };
  void compute_block(const LineSamples &line, std::int64_t block, double *out) const;

  double spacing_m_;
  std::array<LineSamples, 2> lines_;
  std::int64_t first_block_{0};
  std::int64_t block_count_{0};
  long blocks_computed_{0};
};

} // namespace ifom::plant
