// Running-surface roughness (ISO 8608 class A): determinism, parameter checks, variance
// against the integral of G_d over the band, PSD of a sampled profile against G_d(n);
// the two wheel lines' coherence: the isotropic model against its defining integral,
// and the cross-spectrum of the generated lines (Welch, estimated here) against it.
#include "ifom/plant/roughness.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace ifom::plant {
namespace {

constexpr std::uint64_t kRoughnessSeed = 42;
// Tolerances of the two-line cross-spectrum test (CrossSpectrumOfTheTwoLines...): over
// seeds 1-20 the band coherency was within 0.057 of the model and the quadrature part
// within 0.054 of 0 (both worst in the upper bands, where rho is small and Welch's
// estimate of a small cross-spectrum is noisiest), each line's band PSD within a factor
// 1.10 of ISO 8608's and (seeds 1-12) the cross-level's within 1.06 of 2 G_d (1 - rho): limits
// about twice those.
constexpr double kCoherencyTolerance = 0.1;
constexpr double kPsdFactor = 1.2;
constexpr double kCrossLevelFactor = 1.2;

// Variance of z over [n_min, n_max] for w = 2: integral of G_d(n0) (n / n0)^-2 dn [m^2].
double band_variance_m2(double psd_at_n0_m3, double lower_cpm, double upper_cpm) {
  const double n0_cpm = kIso8608ReferenceFrequency_cpm;
  return psd_at_n0_m3 * n0_cpm * n0_cpm * (1.0 / lower_cpm - 1.0 / upper_cpm);
}

std::vector<double> sample(const RoughnessProfile &profile, double start_m, double step_m,
                           std::size_t count) {
  std::vector<double> z_m(count);
  for (std::size_t i = 0; i < count; ++i) {
    z_m[i] = profile.elevation_m(start_m + step_m * static_cast<double>(i));
  }
  return z_m;
}

TEST(Roughness, SameSeedSameSurfaceOtherSeedOrLineDiffers) {
  const RoughnessParams params;
  const RoughnessProfile left(params, kRoughnessSeed, WheelLine::left);
  const RoughnessProfile left_again(params, kRoughnessSeed, WheelLine::left);
  const RoughnessProfile right(params, kRoughnessSeed, WheelLine::right);
  const RoughnessProfile other_seed(params, kRoughnessSeed + 1, WheelLine::left);
  for (const double x_m : {0.0, 12.5, 1234.567, 9999.0}) {
    EXPECT_EQ(left.elevation_m(x_m), left_again.elevation_m(x_m));
    // Differences of the order of the 3.8 mm rms, never near rounding.
    EXPECT_GT(std::abs(left.elevation_m(x_m) - right.elevation_m(x_m)), 1e-6);
    EXPECT_GT(std::abs(left.elevation_m(x_m) - other_seed.elevation_m(x_m)), 1e-6);
  }
  EXPECT_NE(roughness_seed(kRoughnessSeed, WheelLine::left),
            roughness_seed(kRoughnessSeed, WheelLine::right));
}

TEST(Roughness, InvalidParametersThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto throws = [](RoughnessParams p) {
    EXPECT_THROW(RoughnessProfile(p, kRoughnessSeed, WheelLine::left), std::invalid_argument);
  };
  RoughnessParams p;
  p.psd_at_n0_m3 = 0.0;
  throws(p);
  p.psd_at_n0_m3 = nan;
  throws(p);
  p = {};
  p.n_min_cpm = 0.0;
  throws(p);
  p.n_min_cpm = 3.0; // above n_max
  throws(p);
  p.n_min_cpm = p.n_max_cpm; // empty band
  throws(p);
  p = {};
  p.n_max_cpm = inf;
  throws(p);
  p = {};
  p.harmonics = 0;
  throws(p);
  p = {};
  p.wheel_line_spacing_m = -0.1;
  throws(p);
  p.wheel_line_spacing_m = nan;
  throws(p);
}

TEST(Roughness, ZeroMeanAndVarianceIsTheBandIntegralOfTheIsoPsd) {
  const RoughnessParams params;
  const double expected_m2 =
      band_variance_m2(params.psd_at_n0_m3, params.n_min_cpm, params.n_max_cpm);
  // Mean and mean square over both wheel lines x 8 km sampled every 1 m (the longest
  // wavelength is 1 / n_min = 91 m, so 88 of them per line).
  constexpr std::size_t kSamples = 8000;
  constexpr double kStep_m = 1.0;
  double sum_m = 0.0;
  double sum_sq_m2 = 0.0;
  for (const WheelLine line : {WheelLine::left, WheelLine::right}) {
    const RoughnessProfile profile(params, kRoughnessSeed, line);
    for (const double z_m : sample(profile, 0.0, kStep_m, kSamples)) {
      sum_m += z_m;
      sum_sq_m2 += z_m * z_m;
    }
  }
  const double count = 2.0 * static_cast<double>(kSamples);
  const double mean_m = sum_m / count;
  const double variance_m2 = sum_sq_m2 / count - mean_m * mean_m;
  // Over 30 seeds this estimate fell within 0.98-1.02 of the analytic variance (the
  // spread comes from the cross terms of close low-frequency harmonics over a finite
  // length) and |mean| below 0.003 sigma: tolerances 5 % and 0.02 sigma, > twice that.
  EXPECT_NEAR(variance_m2 / expected_m2, 1.0, 0.05);
  EXPECT_LT(std::abs(mean_m), 0.02 * std::sqrt(expected_m2));
}

// One-sided PSD of z sampled every step_m, Hann-windowed periodogram averaged over
// consecutive segments of `segment` samples, at bins j = 0..max_bin (n_j = j / (segment
// step_m)), by a direct DFT [m^3].
std::vector<double> averaged_periodogram_m3(const std::vector<double> &z_m, double step_m,
                                            std::size_t segment, std::size_t max_bin) {
  const double two_pi = 2.0 * std::numbers::pi;
  const double length = static_cast<double>(segment);
  std::vector<double> window(segment);
  std::vector<std::complex<double>> twiddle(segment);
  double window_power = 0.0;
  for (std::size_t m = 0; m < segment; ++m) {
    const double angle_rad = two_pi * static_cast<double>(m) / length;
    window[m] = 0.5 * (1.0 - std::cos(angle_rad));
    window_power += window[m] * window[m];
    twiddle[m] = std::polar(1.0, -angle_rad);
  }
  const std::size_t segments = z_m.size() / segment;
  std::vector<double> psd_m3(max_bin + 1, 0.0);
  for (std::size_t s = 0; s < segments; ++s) {
    for (std::size_t j = 0; j <= max_bin; ++j) {
      std::complex<double> sum_m{};
      for (std::size_t m = 0; m < segment; ++m) {
        sum_m += window[m] * z_m[s * segment + m] * twiddle[(j * m) % segment];
      }
      // One-sided: twice the two-sided |X|^2 step / sum(w^2).
      psd_m3[j] += 2.0 * std::norm(sum_m) * step_m / window_power;
    }
  }
  for (double &value : psd_m3) {
    value /= static_cast<double>(segments);
  }
  return psd_m3;
}

TEST(Roughness, PeriodogramFollowsTheIsoPsdInOctaveBands) {
  const RoughnessParams params;
  // 16 segments of 1024 samples every 0.1 m (Nyquist 5 cycle/m > n_max, no aliasing):
  // bins every 1 / 102.4 m = 0.0098 cycle/m, six octave bands from 0.04 to 2.56 cycle/m
  // (the lowest holds 4 bins).
  constexpr double kStep_m = 0.1;
  constexpr std::size_t kSegment = 1024;
  constexpr std::size_t kSegments = 16;
  const double bin_cpm = 1.0 / (kStep_m * static_cast<double>(kSegment));
  const RoughnessProfile profile(params, kRoughnessSeed, WheelLine::left);
  const std::vector<double> z_m = sample(profile, 0.0, kStep_m, kSegment * kSegments);
  constexpr double kLowest_cpm = 0.04;
  constexpr int kOctaves = 6;
  const double highest_cpm = kLowest_cpm * std::pow(2.0, kOctaves);
  const auto max_bin = static_cast<std::size_t>(highest_cpm / bin_cpm);
  const std::vector<double> psd_m3 = averaged_periodogram_m3(z_m, kStep_m, kSegment, max_bin);
  for (int octave = 0; octave < kOctaves; ++octave) {
    const double lower_cpm = kLowest_cpm * std::pow(2.0, octave);
    double estimated_m3 = 0.0;
    double expected_m3 = 0.0;
    for (std::size_t j = 1; j <= max_bin; ++j) {
      const double n_cpm = static_cast<double>(j) * bin_cpm;
      if (n_cpm >= lower_cpm && n_cpm < 2.0 * lower_cpm) {
        estimated_m3 += psd_m3[j];
        expected_m3 += iso8608_psd_m3(params.psd_at_n0_m3, n_cpm);
      }
    }
    // Over 20 seeds the ratio fell within 0.78-1.27 (widest in the lowest octaves: few
    // bins, many harmonics beating within each bin over a 102 m segment) and within
    // 0.99-1.01 in the highest; the Hann window biases a 1/n^2 spectrum by < 10 % at the
    // lowest bins. Tolerance: a factor 1.5 either way in every octave.
    const double ratio = estimated_m3 / expected_m3;
    EXPECT_GT(ratio, 1.0 / 1.5) << "octave from " << lower_cpm << " cycle/m";
    EXPECT_LT(ratio, 1.5) << "octave from " << lower_cpm << " cycle/m";
  }
}

// ------------------------------------------------------------------ coherence

// The isotropic model's coherency for w = 2 from its definition: on a homogeneous
// isotropic surface whose track PSD is G(k) ~ k^-2 the 2D spectrum is ~ |kappa|^-3, and
// two tracks b apart have G_LR(k) / G(k) = int cos(q b) (k^2 + q^2)^-3/2 dq /
// int (k^2 + q^2)^-3/2 dq over q; with q = k t: int_0^inf cos(x t) (1 + t^2)^-3/2 dt,
// x = k b (the denominator is 1). Simpson's rule up to t = 400 (the tail is below
// 1 / (x 400^3)) against x K1(x).
TEST(RoughnessCoherence, IsotropicModelIsTheIntegralOverTheIsotropicSurface) {
  RoughnessParams p;
  ASSERT_EQ(p.coherence, config::SurfaceCoherence::isotropic);
  constexpr double kEnd = 400.0;
  constexpr int kIntervals = 400000; // even
  const double h = kEnd / kIntervals;
  for (const double n_cpm : {0.011, 0.05, 0.1, 0.3, 0.6, 1.0, 2.0}) {
    const double x = 2.0 * std::numbers::pi * n_cpm * p.wheel_line_spacing_m;
    double sum = 0.0;
    for (int i = 0; i <= kIntervals; ++i) {
      const double t = h * i;
      const double f = std::cos(x * t) * std::pow(1.0 + t * t, -1.5);
      const double weight = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      sum += weight * f;
    }
    const double integral = sum * h / 3.0;
    EXPECT_NEAR(line_coherency(p, n_cpm), integral, 1e-5) << n_cpm << " cycle/m";
  }
  // Limits: one surface point (b = 0) and the long waves are fully coherent.
  p.wheel_line_spacing_m = 0.0;
  EXPECT_EQ(line_coherency(p, 1.0), 1.0);
  p = {};
  EXPECT_GT(line_coherency(p, 0.011), 0.99);
  EXPECT_LT(line_coherency(p, 2.83), 0.002);
  p.coherence = config::SurfaceCoherence::one_profile;
  EXPECT_EQ(line_coherency(p, 2.0), 1.0);
  p.coherence = config::SurfaceCoherence::independent;
  EXPECT_EQ(line_coherency(p, 0.011), 0.0);
}

TEST(RoughnessCoherence, OneProfileIsTheSameProfileUnderBothLines) {
  RoughnessParams p;
  p.coherence = config::SurfaceCoherence::one_profile;
  const RoughnessProfile left(p, kRoughnessSeed, WheelLine::left);
  const RoughnessProfile right(p, kRoughnessSeed, WheelLine::right);
  for (const double x_m : {0.0, 3.3, 777.7, 5000.0}) {
    EXPECT_EQ(left.elevation_m(x_m), right.elevation_m(x_m));
  }
  // The left line does not depend on the coherence model.
  const RoughnessProfile isotropic_left(RoughnessParams{}, kRoughnessSeed, WheelLine::left);
  EXPECT_EQ(isotropic_left.elevation_m(777.7), left.elevation_m(777.7));
}

// Welch's estimate of the one-sided cross-spectral densities of two records sampled
// every step_m: Hann-windowed segments of `segment` samples overlapping by half, at bins
// j = 0..max_bin (n_j = j / (segment step_m)), by a direct DFT. S_ab = 2 X_a conj(X_b)
// step / sum(w^2), averaged over the segments [m^3].
struct CrossSpectra {
  std::vector<double> left_m3;
  std::vector<double> right_m3;
  std::vector<std::complex<double>> cross_m3; // left times conj(right)
};

CrossSpectra welch(const std::vector<double> &left_m, const std::vector<double> &right_m,
                   double step_m, std::size_t segment, std::size_t max_bin) {
  const double two_pi = 2.0 * std::numbers::pi;
  std::vector<double> window(segment);
  std::vector<std::complex<double>> twiddle(segment);
  double window_power = 0.0;
  for (std::size_t m = 0; m < segment; ++m) {
    const double angle_rad = two_pi * static_cast<double>(m) / static_cast<double>(segment);
    window[m] = 0.5 * (1.0 - std::cos(angle_rad));
    window_power += window[m] * window[m];
    twiddle[m] = std::polar(1.0, -angle_rad);
  }
  CrossSpectra out{std::vector<double>(max_bin + 1, 0.0), std::vector<double>(max_bin + 1, 0.0),
                   std::vector<std::complex<double>>(max_bin + 1)};
  const std::size_t hop = segment / 2;
  std::size_t segments = 0;
  for (std::size_t start = 0; start + segment <= left_m.size(); start += hop, ++segments) {
    for (std::size_t j = 0; j <= max_bin; ++j) {
      std::complex<double> a{};
      std::complex<double> b{};
      for (std::size_t m = 0; m < segment; ++m) {
        const std::complex<double> w = window[m] * twiddle[(j * m) % segment];
        a += left_m[start + m] * w;
        b += right_m[start + m] * w;
      }
      const double scale = 2.0 * step_m / window_power;
      out.left_m3[j] += scale * std::norm(a);
      out.right_m3[j] += scale * std::norm(b);
      out.cross_m3[j] += scale * a * std::conj(b);
    }
  }
  const double count = static_cast<double>(segments);
  for (std::size_t j = 0; j <= max_bin; ++j) {
    out.left_m3[j] /= count;
    out.right_m3[j] /= count;
    out.cross_m3[j] /= count;
  }
  return out;
}

// The two generated lines of the reference surface (isotropic coherence, 0.46 m),
// 64 segments of 1024 samples every 0.1 m (6.55 km; Nyquist 5 cycle/m > n_max), Welch
// with half overlap: in half-octave bands from 0.04 to 2.56 cycle/m the estimated
// coherency Re(sum S_LR) / sqrt(sum S_LL sum S_RR) against the model's band value
// sum rho G_d / sum G_d, the quadrature part Im(sum S_LR) against 0, and each line's
// PSD against ISO 8608's.
void expect_cross_spectrum_follows_model(std::uint64_t seed) {
  const RoughnessParams params;
  constexpr double kStep_m = 0.1;
  constexpr std::size_t kSegment = 1024;
  constexpr std::size_t kRecord = 64 * kSegment;
  const double bin_cpm = 1.0 / (kStep_m * static_cast<double>(kSegment));
  constexpr double kLowest_cpm = 0.04;
  constexpr int kBands = 12; // half octaves up to 2.56 cycle/m
  const double band_ratio = std::sqrt(2.0);
  const double highest_cpm = kLowest_cpm * std::pow(band_ratio, kBands);
  const auto max_bin = static_cast<std::size_t>(highest_cpm / bin_cpm);
  const RoughnessProfile left(params, seed, WheelLine::left);
  const RoughnessProfile right(params, seed, WheelLine::right);
  const CrossSpectra s = welch(sample(left, 0.0, kStep_m, kRecord),
                               sample(right, 0.0, kStep_m, kRecord), kStep_m, kSegment, max_bin);
  for (int band = 0; band < kBands; ++band) {
    const double lower_cpm = kLowest_cpm * std::pow(band_ratio, band);
    double left_m3 = 0.0;
    double right_m3 = 0.0;
    std::complex<double> cross_m3{};
    double iso_m3 = 0.0;
    double model_cross_m3 = 0.0;
    for (std::size_t j = 1; j <= max_bin; ++j) {
      const double n_cpm = static_cast<double>(j) * bin_cpm;
      if (n_cpm >= lower_cpm && n_cpm < band_ratio * lower_cpm) {
        left_m3 += s.left_m3[j];
        right_m3 += s.right_m3[j];
        cross_m3 += s.cross_m3[j];
        const double g_m3 = iso8608_psd_m3(params.psd_at_n0_m3, n_cpm);
        iso_m3 += g_m3;
        model_cross_m3 += line_coherency(params, n_cpm) * g_m3;
      }
    }
    const double norm_m3 = std::sqrt(left_m3 * right_m3);
    const double coherency = cross_m3.real() / norm_m3;
    const double quadrature = cross_m3.imag() / norm_m3;
    const double model = model_cross_m3 / iso_m3;
    // The cross-level z_L - z_R that rolls the vehicle: PSD 2 G_d (1 - rho).
    const double difference_ratio =
        (left_m3 + right_m3 - 2.0 * cross_m3.real()) / (2.0 * (iso_m3 - model_cross_m3));
    std::printf("band %5.3f-%5.3f cycle/m: coherency %.4f (model %.4f), quadrature %+.4f, "
                "PSD left %.3f right %.3f of ISO, cross-level %.3f of the model\n",
                lower_cpm, band_ratio * lower_cpm, coherency, model, quadrature, left_m3 / iso_m3,
                right_m3 / iso_m3, difference_ratio);
    EXPECT_NEAR(coherency, model, kCoherencyTolerance) << "band from " << lower_cpm;
    EXPECT_LT(std::abs(quadrature), kCoherencyTolerance) << "band from " << lower_cpm;
    for (const double ratio : {left_m3 / iso_m3, right_m3 / iso_m3}) {
      EXPECT_GT(ratio, 1.0 / kPsdFactor) << "band from " << lower_cpm;
      EXPECT_LT(ratio, kPsdFactor) << "band from " << lower_cpm;
    }
    EXPECT_GT(difference_ratio, 1.0 / kCrossLevelFactor) << "band from " << lower_cpm;
    EXPECT_LT(difference_ratio, kCrossLevelFactor) << "band from " << lower_cpm;
  }
}

TEST(RoughnessCoherence, CrossSpectrumOfTheTwoLinesFollowsTheModelAndEachLineTheIsoPsd) {
  expect_cross_spectrum_follows_model(kRoughnessSeed);
}

} // namespace
} // namespace ifom::plant
