#include "ifom/report/ride.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace ifom::report {

namespace {

// ISO 2631-1:1997 Table A.2 [Hz, -].
constexpr double kBandHighPass_Hz = 0.4;  // f1
constexpr double kBandLowPass_Hz = 100.0; // f2
struct WeightingConstants {
  double f3_Hz;
  double f4_Hz;
  double q4;
  bool upward_step;
  double f5_Hz;
  double q5;
  double f6_Hz;
  double q6;
};
constexpr WeightingConstants kWk{12.5, 12.5, 0.63, true, 2.37, 0.91, 3.35, 0.91};
constexpr WeightingConstants kWd{2.0, 2.0, 0.63, false, 0.0, 0.0, 0.0, 0.0};
constexpr double kUniformTolerance = 1e-6;

// ISO 2631-1 Annex C.2.3.
struct Reaction {
  double from_mps2;
  double to_mps2;
  const char *text;
};
constexpr Reaction kReactions[] = {
    {0.0, 0.315, "not uncomfortable"},  {0.315, 0.63, "a little uncomfortable"},
    {0.5, 1.0, "fairly uncomfortable"}, {0.8, 1.6, "uncomfortable"},
    {1.25, 2.5, "very uncomfortable"},  {2.0, INFINITY, "extremely uncomfortable"}};

} // namespace

double iso2631_weight(Weighting weighting, double frequency_hz) {
  if (frequency_hz <= 0.0) {
    return 0.0; // the band limit's high-pass: no weight at 0 Hz
  }
  const WeightingConstants &c = weighting == Weighting::wk ? kWk : kWd;
  using Complex = std::complex<double>;
  const double two_pi = 2.0 * std::numbers::pi;
  const Complex s(0.0, two_pi * frequency_hz);
  const double w1 = two_pi * kBandHighPass_Hz;
  const double w2 = two_pi * kBandLowPass_Hz;
  const double w3 = two_pi * c.f3_Hz;
  const double w4 = two_pi * c.f4_Hz;
  const Complex high_pass = 1.0 / (1.0 + std::sqrt(2.0) * w1 / s + (w1 / s) * (w1 / s));
  const Complex low_pass = 1.0 / (1.0 + std::sqrt(2.0) * s / w2 + (s / w2) * (s / w2));
  const Complex transition = (1.0 + s / w3) / (1.0 + s / (c.q4 * w4) + (s / w4) * (s / w4));
  Complex step(1.0, 0.0);
  if (c.upward_step) {
    const double w5 = two_pi * c.f5_Hz;
    const double w6 = two_pi * c.f6_Hz;
    step = (1.0 + s / (c.q5 * w5) + (s / w5) * (s / w5)) /
           (1.0 + s / (c.q6 * w6) + (s / w6) * (s / w6)) * (w5 / w6) * (w5 / w6);
  }
  return std::abs(high_pass * low_pass * transition * step);
}

double weighted_rms_mps2(const std::vector<double> &time_s,
                         const std::vector<double> &acceleration_mps2, Weighting weighting) {
  const std::size_t n = acceleration_mps2.size();
  if (n < 2 || time_s.size() != n) {
    throw std::invalid_argument("weighted r.m.s.: needs two or more samples with their times");
  }
  const double dt_s = (time_s.back() - time_s.front()) / static_cast<double>(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    if (std::abs(time_s[i] - time_s[i - 1] - dt_s) > kUniformTolerance * dt_s) {
      throw std::invalid_argument("weighted r.m.s.: the sampling is not uniform");
    }
  }
  double mean = 0.0;
  for (const double a : acceleration_mps2) {
    mean += a;
  }
  mean /= static_cast<double>(n);
  std::vector<double> centred(n);
  for (std::size_t i = 0; i < n; ++i) {
    centred[i] = acceleration_mps2[i] - mean;
  }
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, centred);
  // Parseval: mean square = sum |X_k|^2 / n^2 over all n lines (both halves).
  double sum = 0.0;
  const double resolution_hz = 1.0 / (static_cast<double>(n) * dt_s);
  for (std::size_t k = 0; k < spectrum.size(); ++k) {
    const std::size_t line = k <= n / 2 ? k : n - k;
    const double w = iso2631_weight(weighting, static_cast<double>(line) * resolution_hz);
    sum += std::norm(spectrum[k]) * w * w;
  }
  return std::sqrt(sum) / static_cast<double>(n);
}

std::string comfort_reaction(double total_mps2) {
  std::string out;
  for (const Reaction &r : kReactions) {
    if (total_mps2 >= r.from_mps2 && total_mps2 < r.to_mps2) {
      out += (out.empty() ? "" : " / ") + std::string(r.text);
    }
  }
  return out;
}

RideComfort ride_comfort(const std::vector<double> &time_s,
                         const std::vector<double> &longitudinal_mps2,
                         const std::vector<double> &lateral_mps2,
                         const std::vector<double> &vertical_mps2) {
  RideComfort r;
  r.longitudinal_mps2 = weighted_rms_mps2(time_s, longitudinal_mps2, Weighting::wd);
  r.lateral_mps2 = weighted_rms_mps2(time_s, lateral_mps2, Weighting::wd);
  r.vertical_mps2 = weighted_rms_mps2(time_s, vertical_mps2, Weighting::wk);
  r.total_mps2 = std::sqrt(r.longitudinal_mps2 * r.longitudinal_mps2 +
                           r.lateral_mps2 * r.lateral_mps2 + r.vertical_mps2 * r.vertical_mps2);
  r.reaction = comfort_reaction(r.total_mps2);
  return r;
}

OverturningSummary summarize_overturning(const std::vector<double> &time_s,
                                         const std::vector<double> &position_m,
                                         const std::vector<double> &overturning) {
  if (overturning.empty() || time_s.size() != overturning.size() ||
      position_m.size() != overturning.size()) {
    throw std::invalid_argument("overturning: needs one time and position per value");
  }
  OverturningSummary s;
  s.max = overturning.front();
  s.time_s = time_s.front();
  s.position_m = position_m.front();
  for (std::size_t i = 1; i < overturning.size(); ++i) {
    if (overturning[i] > s.max) {
      s.max = overturning[i];
      s.time_s = time_s[i];
      s.position_m = position_m[i];
    }
  }
  return s;
}

} // namespace ifom::report
