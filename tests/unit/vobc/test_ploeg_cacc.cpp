// The constant-time-gap CACC of Ploeg et al. (ITSC 2011) behind the FollowerLaw
// interface (follower_law.hpp, `follower_law: ploeg_cacc`): the law's step against a hand
// calculation, its parameter checks, and closed loops of three point-mass vehicles
// (fleet_loop.hpp) behind a leader on a speed curve: zero spacing error at r + h v at
// constant speed, and a small step of the leader's speed not amplified down the string.
#include "ifom/common/param_spec.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/vobc/follower_law.hpp"
#include "ifom/vobc/vobc.hpp"

#include "fleet_loop.hpp"
#include "vobc_test_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace ifom::vobc {
namespace {

using test::kPeriod_s;
using test::kTight;

// data/controllers/vobc_ploeg_cacc.yaml's law: Ploeg et al.'s gains, Eq. 24's r and h.
config::ControllerParams cacc_controller() {
  config::ControllerParams c = test::make_controller();
  c.max_jerk_mps3 = 0.6;
  c.follower_law = config::FollowerLaw::ploeg_cacc;
  c.cacc_kp_per_s2 = 0.2;
  c.cacc_kd_per_s = 0.7;
  c.cacc_actuator_lag_s = 0.1;
  return c;
}

TEST(PloegCaccLaw, KeepsRPlusHvAndIntegratesTheControllerOverOnePeriod) {
  const config::ControllerParams c = cacc_controller();
  const PloegCaccLaw law(c);
  EXPECT_EQ(law.reference_gap_m(7.5, 20.0), 7.5); // r + h v_j, Eq. 9 left to the protection
  EXPECT_TRUE(law.jerk_limited());
  SpacingStatus s;
  s.v2v_fresh = true;
  s.spacing_error_m = 0.4;
  s.front_speed_mps = 10.5;
  s.front_demanded_acceleration_mps2 = 0.3;
  const FollowerMotion own{10.0, 0.2, 22.0, 0.1, kPeriod_s};
  // e' = 10.5 - 10 - 0.25 x 0.2 = 0.45 m/s; input 0.2 x 0.4 + 0.7 x 0.45 + 0.3 = 0.695;
  // u = 0.1 + 0.01 / 0.25 (0.695 - 0.1).
  EXPECT_NEAR(law.demand_mps2(s, own), 0.1 + 0.04 * (0.695 - 0.1), kTight);
  // At the reference, matched speeds, nothing asked ahead and nothing given: zero.
  EXPECT_EQ(law.demand_mps2(SpacingStatus{}, FollowerMotion{0.0, 0.0, 22.0, 0.0, kPeriod_s}), 0.0);
  EXPECT_NE(dynamic_cast<const PloegCaccLaw *>(make_follower_law(c, test::make_vehicle()).get()),
            nullptr);
}

TEST(PloegCaccLaw, RefusesMissingGainsAZeroTimeGapAndAnUnstableKd) {
  config::ControllerParams missing = cacc_controller();
  missing.cacc_kd_per_s.reset();
  EXPECT_THROW(PloegCaccLaw{missing}, config::ConfigError);
  config::ControllerParams no_gap = cacc_controller();
  no_gap.time_gap_s = 0.0;
  EXPECT_THROW(PloegCaccLaw{no_gap}, config::ConfigError);
  config::ControllerParams unstable = cacc_controller();
  unstable.cacc_kd_per_s = 0.02; // k_p tau = 0.02: not above it
  EXPECT_THROW(PloegCaccLaw{unstable}, config::ConfigError);
  // The Vobc checks the same at start-up; the other laws do not need the keys.
  EXPECT_THROW(Vobc(unstable, test::make_vehicle(), 0.0, test::make_line()), config::ConfigError);
  EXPECT_NO_THROW(config::check_follower_law(test::make_controller()));
}

// The formation of three standing at S1 (400 m), the leader on `curve`, the followers on
// ploeg_cacc; every period the speeds and the spacing errors D_v - (r + h v_j).
struct StringRun {
  std::vector<double> time_s;
  std::vector<std::vector<double>> speed_mps{3};
  std::vector<std::vector<double>> error_m{2};
  std::vector<std::vector<double>> acceleration_mps2{3};
  test::FleetRun fleet;
};

StringRun run_string(const config::SpeedCurve &curve, double until_s) {
  const config::ControllerParams c = cacc_controller();
  const std::vector<std::string> ids{"V1", "V2", "V3"};
  std::vector<test::CarSpec> specs;
  for (int k = 0; k < 3; ++k) {
    const OperationCommand command = test::formation_order(
        config::DrivingProfile::speed_curve, "S2", static_cast<std::uint8_t>(k), 3,
        k == 0 ? "" : ids[static_cast<std::size_t>(k - 1)], k == 0 ? "V3" : "");
    test::CarSpec spec;
    spec.id = ids[static_cast<std::size_t>(k)];
    spec.load_kg = 1500.0 + 3000.0 * k; // 1500, 4500, 7500 kg
    spec.start_m = 400.0 - (12.0 + c.standstill_distance_m) * k;
    spec.curve = curve;
    spec.orders = {{0.0, command}};
    specs.push_back(spec);
  }
  test::Fleet fleet(test::flat_line(4000.0, {400.0, 3800.0}), c, test::make_vehicle(), specs);
  StringRun run;
  const int steps = static_cast<int>(std::lround(until_s / kPeriod_s));
  for (int k = 1; k <= steps; ++k) {
    (void)fleet.run_until(k * kPeriod_s);
    run.time_s.push_back(k * kPeriod_s);
    for (std::size_t i = 0; i < 3; ++i) {
      const MeasuredState s = fleet.state(ids[i]);
      run.speed_mps[i].push_back(s.speed_mps);
      run.acceleration_mps2[i].push_back(s.acceleration_mps2);
      if (i > 0) {
        run.error_m[i - 1].push_back(
            fleet.gap_m(ids[i - 1], ids[i]) -
            formation::desired_gap_m(c.standstill_distance_m, c.time_gap_s, s.speed_mps));
      }
    }
  }
  run.fleet = fleet.run_until(until_s);
  return run;
}

// 0 -> 10 m/s at 0.5 m/s^2, cruise; from 80 s up to 11 m/s at 0.5 m/s^2, cruise.
config::SpeedCurve speed_step() {
  config::SpeedCurve curve;
  curve.source_file = "test";
  curve.time_s = {0.0, 20.0, 80.0, 82.0, 300.0, 322.0};
  curve.speed_mps = {0.0, 10.0, 10.0, 11.0, 11.0, 0.0};
  return curve;
}

// The largest |x| over the samples with time in [from_s, to_s].
double peak(const StringRun &run, const std::vector<double> &x, double from_s, double to_s) {
  double out = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (run.time_s[k] >= from_s && run.time_s[k] <= to_s) {
      out = std::max(out, std::abs(x[k]));
    }
  }
  return out;
}

TEST(PloegCaccString, ZeroSpacingErrorAtRPlusHvAtConstantSpeed) {
  const StringRun run = run_string(speed_step(), 80.0);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LT(std::abs(run.error_m[i].back()), 0.01) << "V" << i + 2;
    EXPECT_NEAR(run.speed_mps[i + 1].back(), run.speed_mps[0].back(), 1e-3) << "V" << i + 2;
  }
  EXPECT_NEAR(run.speed_mps[0].back(), 10.0, 0.05);
  EXPECT_FALSE(run.fleet.cars.at("V2").protection);
  EXPECT_FALSE(run.fleet.cars.at("V3").protection);
  EXPECT_GT(run.fleet.min_margin_m, 0.0); // Eq. 10 throughout, the start included
}

TEST(PloegCaccString, ASpeedStepOfTheLeaderIsNotAmplifiedDownTheString) {
  const StringRun run = run_string(speed_step(), 140.0);
  // From cruise at 10 m/s (70 s) through the step at 80 s until all settled.
  const double e2_m = peak(run, run.error_m[0], 70.0, 140.0);
  const double e3_m = peak(run, run.error_m[1], 70.0, 140.0);
  std::vector<double> over(3);
  std::vector<double> a(3);
  for (std::size_t i = 0; i < 3; ++i) {
    std::vector<double> above(run.speed_mps[i].size());
    std::transform(run.speed_mps[i].begin(), run.speed_mps[i].end(), above.begin(),
                   [](double v) { return std::max(0.0, v - 11.0); });
    over[i] = peak(run, above, 70.0, 140.0);
    a[i] = peak(run, run.acceleration_mps2[i], 70.0, 140.0);
  }
  std::cout << "  spacing error peaks V2 " << e2_m << " m, V3 " << e3_m
            << " m; speed above 11 m/s V1 " << over[0] << ", V2 " << over[1] << ", V3 " << over[2]
            << " m/s; acceleration peaks " << a[0] << ", " << a[1] << ", " << a[2] << " m/s^2\n";
  EXPECT_GT(e2_m, 1e-4); // the step is seen (the feed-forward keeps it below a millimetre)
  EXPECT_LE(e3_m, e2_m);
  EXPECT_LE(over[1], over[0] + 1e-3);
  EXPECT_LE(over[2], over[1] + 1e-3);
  EXPECT_LE(a[2], a[1] + 1e-3);
  EXPECT_LE(a[1], a[0] + 1e-3);
  EXPECT_LT(std::abs(run.error_m[1].back()), 0.01);
  EXPECT_FALSE(run.fleet.cars.at("V3").protection);
}

} // namespace
} // namespace ifom::vobc
