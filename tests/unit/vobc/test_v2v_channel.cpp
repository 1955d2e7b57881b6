// The V2V channel core (v2v_channel.hpp): the loss rate within binomial bounds, the delay
// exact, the draws the same for a seed and independent per link; and the follower's
// reaction to what it lets through (follower.hpp): the extra age widens Eq. 9, a run of
// lost samples past v2v_timeout_s falls back on the radar.
#include "ifom/vobc/follower.hpp"
#include "ifom/vobc/v2v_channel.hpp"

#include "fleet_loop.hpp"
#include "vobc_test_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

namespace ifom::vobc {
namespace {

using test::kGravity_mps2;
using test::kPeriod_s;

config::V2VChannelParams channel(int seed, double loss_probability, double delay_s) {
  config::V2VChannelParams p;
  p.seed = seed;
  p.link = {loss_probability, delay_s};
  return p;
}

// The sample a sender broadcasts at step k: its time and a position that names k.
FrontVehicle sample_of(std::uint32_t k) {
  FrontVehicle f;
  f.sim_time_s = static_cast<double>(k) * kPeriod_s;
  f.position_m = 100.0 + static_cast<double>(k);
  f.speed_mps = 10.0;
  f.length_m = 12.0;
  f.idle_time_s = 1.0;
  f.emergency_deceleration_mps2 = 1.5;
  return f;
}

// Which of n samples on from->to are seen (true) through a channel to `to`.
std::vector<bool> seen_pattern(const config::V2VChannelParams &p, const std::string &from,
                               const std::string &to, std::uint32_t n) {
  V2VChannel c(p, to, kPeriod_s);
  std::vector<bool> seen;
  for (std::uint32_t k = 0; k < n; ++k) {
    seen.push_back(c.pass(from, k, sample_of(k)).has_value());
  }
  return seen;
}

TEST(V2VChannel, LosesTheGivenShareWithinBinomialBounds) {
  for (const double p : {0.05, 0.2, 0.5}) {
    const std::uint32_t n = 100000;
    const auto seen = seen_pattern(channel(7, p, 0.0), "V1", "V2", n);
    double lost = 0.0;
    for (const bool s : seen) {
      lost += s ? 0.0 : 1.0;
    }
    // 5 standard deviations of the binomial count: fails about once in 3.5 million.
    const double sigma = std::sqrt(n * p * (1.0 - p));
    EXPECT_NEAR(lost, n * p, 5.0 * sigma) << "p = " << p;
  }
}

TEST(V2VChannel, ProbabilityZeroLosesNothingAndOneLosesAll) {
  for (const bool s : seen_pattern(channel(1, 0.0, 0.0), "V1", "V2", 5000)) {
    EXPECT_TRUE(s);
  }
  for (const bool s : seen_pattern(channel(1, 1.0, 0.0), "V1", "V2", 5000)) {
    EXPECT_FALSE(s);
  }
}

TEST(V2VChannel, DelaysByExactlyTheGivenPeriods) {
  V2VChannel c(channel(1, 0.0, 0.05), "V2", kPeriod_s); // 5 periods
  for (std::uint32_t k = 0; k < 200; ++k) {
    const auto seen = c.pass("V1", k, sample_of(k));
    if (k < 5) {
      EXPECT_FALSE(seen) << "step " << k;
    } else {
      ASSERT_TRUE(seen) << "step " << k;
      EXPECT_EQ(seen->position_m, sample_of(k - 5).position_m);
      EXPECT_EQ(seen->sim_time_s, sample_of(k - 5).sim_time_s);
    }
  }
  const V2VLinkCounts &count = c.counts().at("V1");
  EXPECT_EQ(count.arrived, 200U);
  EXPECT_EQ(count.delivered, 195U);
  EXPECT_EQ(count.lost, 0U);
  EXPECT_EQ(count.delay_steps, 5U);
}

TEST(V2VChannel, DelayAndLossTogetherLoseTheSamplesOfTheSameSendSteps) {
  // The draw belongs to the sample's send step: delayed, the same samples are lost.
  const auto undelayed = seen_pattern(channel(3, 0.2, 0.0), "V1", "V2", 2000);
  const auto delayed = seen_pattern(channel(3, 0.2, 0.1), "V1", "V2", 2000);
  for (std::uint32_t k = 10; k < 2000; ++k) {
    EXPECT_EQ(delayed[k], undelayed[k - 10]) << "step " << k;
  }
}

TEST(V2VChannel, SameSeedSameLossesOtherSeedOthers) {
  const auto a = seen_pattern(channel(11, 0.2, 0.0), "V1", "V2", 5000);
  EXPECT_EQ(a, seen_pattern(channel(11, 0.2, 0.0), "V1", "V2", 5000));
  EXPECT_NE(a, seen_pattern(channel(12, 0.2, 0.0), "V1", "V2", 5000));
}

TEST(V2VChannel, LinksLoseIndependently) {
  // V1->V2 and V2->V3 (and the reverse V2->V1): about p^2 of the steps lose both.
  const double p = 0.2;
  const std::uint32_t n = 100000;
  const auto a = seen_pattern(channel(5, p, 0.0), "V1", "V2", n);
  for (const auto &[from, to] : {std::pair{"V2", "V3"}, std::pair{"V2", "V1"}}) {
    const auto b = seen_pattern(channel(5, p, 0.0), from, to, n);
    double both = 0.0;
    for (std::uint32_t k = 0; k < n; ++k) {
      both += (!a[k] && !b[k]) ? 1.0 : 0.0;
    }
    const double q = p * p;
    EXPECT_NEAR(both, n * q, 5.0 * std::sqrt(n * q * (1.0 - q))) << from << "->" << to;
  }
}

TEST(V2VChannel, ALinkOverrideReplacesTheBlocksValues) {
  config::V2VChannelParams p = channel(1, 0.0, 0.0);
  p.links.push_back({"V1", "V2", {1.0, 0.02}});
  V2VChannel to_v2(p, "V2", kPeriod_s);
  V2VChannel to_v3(p, "V3", kPeriod_s);
  for (std::uint32_t k = 0; k < 100; ++k) {
    EXPECT_FALSE(to_v2.pass("V1", k, sample_of(k)));
    EXPECT_TRUE(to_v3.pass("V1", k, sample_of(k)));
  }
  EXPECT_EQ(to_v2.counts().at("V1").delay_steps, 2U);
  EXPECT_EQ(to_v2.counts().at("V1").lost, 98U);
}

TEST(V2VChannel, ASkippedStepIsNotSeenLater) {
  // A reader that missed steps (a new sender after a topology change) sees nothing for
  // them; the buffer does not hand out an older sample in their place.
  V2VChannel c(channel(1, 0.0, 0.02), "V2", kPeriod_s);
  for (std::uint32_t k = 0; k < 10; ++k) {
    (void)c.pass("V1", k, sample_of(k));
  }
  EXPECT_FALSE(c.pass("V1", 50, sample_of(50))); // 48 never arrived
  EXPECT_FALSE(c.pass("V1", 51, sample_of(51)));
  const auto seen = c.pass("V1", 52, sample_of(52));
  ASSERT_TRUE(seen);
  EXPECT_EQ(seen->position_m, sample_of(50).position_m);
}

TEST(V2VChannel, RefusesADelayThatIsNotWholePeriods) {
  EXPECT_THROW(V2VChannel(channel(1, 0.0, 0.015), "V2", kPeriod_s), std::invalid_argument);
  EXPECT_NO_THROW(V2VChannel(channel(1, 0.0, 0.1), "V2", kPeriod_s));
}

// ------------------------------------------------------------------ the follower

class FollowerBehindAChannel : public ::testing::Test {
protected:
  config::ControllerParams controller_ = test::make_controller(); // v2v_timeout_s 0.5 s
  config::VehicleParams vehicle_ = test::make_vehicle();          // t_free 1 s, a_e 1.5
  LineGeometry geometry_{test::flat_line(3000.0, {})};            // level, straight
  Follower follower_{controller_, vehicle_, geometry_, kGravity_mps2};
};

TEST_F(FollowerBehindAChannel, AnOlderSampleWidensEq9AndTheReferenceByTheOwnSpeedTimesItsExtraAge) {
  // The same front state, seen one period old (the lock-step) and eleven (10 periods of
  // delay): D_vmin and D_vmin* grow by v_i x 0.1 s = 1.5 m at 15 m/s.
  FrontVehicle front = sample_of(1000); // 10 m/s
  front.speed_mps = 15.0;
  const MeasuredState own{front.position_m - 12.0 - 30.0, 15.0, 0.0};
  const double lockstep_now_s = front.sim_time_s + kPeriod_s;
  const SpacingStatus fresh = follower_.supervise(own, 0.0, lockstep_now_s, front, {}, kPeriod_s);
  // Carried forward 0.1 s further, the front moved on 1.5 m: shift it back so that both
  // see the same predicted gap.
  FrontVehicle late = front;
  late.position_m -= 15.0 * 0.1;
  const SpacingStatus delayed =
      follower_.supervise(own, 0.0, lockstep_now_s + 0.1, late, {}, kPeriod_s);
  EXPECT_NEAR(delayed.gap_m, fresh.gap_m, 1e-9);
  EXPECT_NEAR(delayed.minimum_safe_gap_m - fresh.minimum_safe_gap_m, 15.0 * 0.1, 1e-9);
  EXPECT_NEAR(delayed.matched_minimum_safe_gap_m - fresh.matched_minimum_safe_gap_m, 1.5, 1e-9);
  // The reference: d_ij = 5 + 0.25 x 15 = 8.75 m binds (D_vmin* + m = 2 + 1.5 on the
  // level), widened by v_j x 0.1 s.
  EXPECT_NEAR(fresh.reference_gap_m, 8.75, 1e-9);
  EXPECT_NEAR(delayed.reference_gap_m, 8.75 + 1.5, 1e-9);
  // Back to a lock-step sample: Eq. 9 at once, the reference's age decays slowly
  // (0.01 s per s: 0.1 - 0.0001 s after one period).
  const SpacingStatus again = follower_.supervise(own, 0.0, lockstep_now_s, front, {}, kPeriod_s);
  EXPECT_NEAR(again.minimum_safe_gap_m, fresh.minimum_safe_gap_m, 1e-9);
  EXPECT_NEAR(again.reference_gap_m, 8.75 + 15.0 * 0.0999, 1e-9);
  // Without a lock-step age (infinity) nothing is credited: the old behaviour.
  Follower plain(controller_, vehicle_, geometry_, kGravity_mps2);
  const SpacingStatus uncredited = plain.supervise(own, 0.0, lockstep_now_s + 0.1, late, {});
  EXPECT_NEAR(uncredited.minimum_safe_gap_m, fresh.minimum_safe_gap_m, 1e-9);
  EXPECT_NEAR(uncredited.reference_gap_m, fresh.reference_gap_m, 1e-9);
}

TEST_F(FollowerBehindAChannel, LostSamplesPastTheTimeoutFallBackOnTheRadar) {
  // Every sample lost from step 100 on: the follower keeps the last one, ageing, and
  // after v2v_timeout_s (0.5 s) protects itself on the radar's gap.
  config::V2VChannelParams p = channel(1, 0.0, 0.0);
  V2VChannel good(p, "V2", kPeriod_s);
  V2VChannel silent(channel(1, 1.0, 0.0), "V2", kPeriod_s);
  std::optional<FrontVehicle> last;
  const RadarReading radar{true, 80.0, 0.0};
  for (std::uint32_t k = 0; k < 200; ++k) {
    FrontVehicle sent = sample_of(k);
    sent.position_m = 1000.0 + 10.0 * sent.sim_time_s;
    const auto seen = k < 100 ? good.pass("V1", k, sent) : silent.pass("V1", k, sent);
    if (seen) {
      last = seen;
    }
    const double now_s = static_cast<double>(k + 1) * kPeriod_s;
    const MeasuredState own{1000.0 + 10.0 * now_s - 12.0 - 80.0, 10.0, 0.0};
    const SpacingStatus s = follower_.supervise(own, 0.0, now_s, last, radar, kPeriod_s);
    const double age_s = now_s - last->sim_time_s;
    if (age_s <= controller_.v2v_timeout_s) {
      EXPECT_TRUE(s.v2v_fresh) << "step " << k;
      EXPECT_NEAR(s.gap_m, 80.0, 1e-6) << "step " << k; // carried forward at 10 m/s
    } else {
      EXPECT_FALSE(s.v2v_fresh) << "step " << k;
      EXPECT_EQ(s.gap_m, radar.gap_m) << "step " << k;
      EXPECT_NE(s.action, SpacingAction::follow) << "step " << k;
    }
  }
  EXPECT_EQ(silent.counts().at("V1").lost, 100U);
}

} // namespace
} // namespace ifom::vobc
