// Running stability and ride indices of one vehicle from its recorded multibody
// columns: the overturning coefficient (Eq. 11) and the ride comfort after ISO 2631-1
// (1997), frequency-weighted r.m.s. accelerations of the car body. Plain computations
// on vectors (tools/report/README.md, "Overturning and ride comfort").
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ifom::report {

// ISO 2631-1 frequency weightings: W_k (vertical, z) and W_d (horizontal, x and y).
enum class Weighting { wk, wd };

// |W(f)| of ISO 2631-1 Annex A: the band limit (high-pass 0.4 Hz, low-pass 100 Hz, both
// second-order Butterworth), the acceleration-velocity transition and, for W_k, the
// upward step, with Table A.2's f3..f6 and Q4..Q6 [-].
double iso2631_weight(Weighting weighting, double frequency_hz);

// Frequency-weighted r.m.s. of a uniformly sampled acceleration: mean removed, DFT,
// each line weighted by |W(f)|, Parseval [m/s^2]. Throws std::invalid_argument for fewer
// than two samples or a sampling that is not uniform (to 1e-6 of the interval).
double weighted_rms_mps2(const std::vector<double> &time_s,
                         const std::vector<double> &acceleration_mps2, Weighting weighting);

// ISO 2631-1 (Annex C.2.3) comfort reactions for a vibration total value [m/s^2]; the
// standard's ranges overlap, every range that holds the value is named.
std::string comfort_reaction(double total_mps2);

struct RideComfort {
  double longitudinal_mps2{}; // a_wx, W_d, of the recorded longitudinal acceleration
  double lateral_mps2{};      // a_wy, W_d, car body at its centre of gravity
  double vertical_mps2{};     // a_wz, W_k
  double total_mps2{};        // a_v = sqrt(a_wx^2 + a_wy^2 + a_wz^2), k = 1 (seated comfort)
  std::string reaction;       // comfort_reaction(a_v)
};
RideComfort ride_comfort(const std::vector<double> &time_s,
                         const std::vector<double> &longitudinal_mps2,
                         const std::vector<double> &lateral_mps2,
                         const std::vector<double> &vertical_mps2);

struct OverturningSummary {
  double max{};        // largest D over the record [-]
  double time_s{};     // where first reached [s]
  double position_m{}; // front position there [m]
};
// Throws std::invalid_argument for an empty series or columns of different lengths.
OverturningSummary summarize_overturning(const std::vector<double> &time_s,
                                         const std::vector<double> &position_m,
                                         const std::vector<double> &overturning);

} // namespace ifom::report
