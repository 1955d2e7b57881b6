// The ATS's mode decision (Eq. 1, Fig. 2) and the forecast validation
// (ats/core/include/ifom/ats/mode_decision.hpp), on hand-made numbers.
#include "ifom/ats/mode_decision.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ifom::ats {
namespace {

// C_ref 10000 passengers/h, one vehicle 1000 passengers/h: each vehicle is 0.1 of Kc.
// Kq 0.15, hold 300 s.
DecisionParams params() {
  return DecisionParams{0.15, 300.0, 10000.0, 1000.0};
}

TEST(ModeDecision, CapacityCoefficientIsOfferedOverReferenceCapacity) {
  EXPECT_DOUBLE_EQ(capacity_coefficient(6, params()), 0.6);
  EXPECT_DOUBLE_EQ(capacity_coefficient(0, params()), 0.0);
}

TEST(ModeDecision, ShortOfCapacityAddsTheFewestVehiclesThatSuffice) {
  ModeDecider decider(params());
  // Kc 0.6, Kp 1.0: |0.4| > 0.15; 0.4 - 0.15 = 0.25 -> 3 vehicles (Kc 0.9, |0.1| <= Kq).
  const ModeDecision d = decider.decide(Direction::up, 1.0, 6, 0.0);
  EXPECT_EQ(d.adjustment, Adjustment::add_vehicles);
  EXPECT_EQ(d.vehicle_change, 3);
  EXPECT_NE(d.reason.find("short"), std::string::npos) << d.reason;
}

TEST(ModeDecision, ExcessCapacityWithdrawsVehicles) {
  ModeDecider decider(params());
  // Kc 0.8, Kp 0.3: 0.5 - 0.15 = 0.35 -> 4 vehicles (Kc 0.4, |0.1| <= Kq).
  const ModeDecision d = decider.decide(Direction::down, 0.3, 8, 0.0);
  EXPECT_EQ(d.adjustment, Adjustment::withdraw_vehicles);
  EXPECT_EQ(d.vehicle_change, -4);
  EXPECT_NE(d.reason.find("excess"), std::string::npos) << d.reason;
}

TEST(ModeDecision, AtTheBoundaryTheCapacityIsKept) {
  ModeDecider decider(DecisionParams{0.25, 300.0, 10000.0, 1000.0});
  // |Kp - Kc| = 0.25 = Kq exactly (binary-exact numbers): Eq. 1 is strict.
  EXPECT_EQ(decider.decide(Direction::up, 0.75, 5, 0.0).adjustment, Adjustment::keep);
  EXPECT_EQ(decider.decide(Direction::up, 0.25, 5, 0.0).adjustment, Adjustment::keep);
  EXPECT_EQ(decider.decide(Direction::up, 0.7500001, 5, 0.0).adjustment, Adjustment::add_vehicles);
}

TEST(ModeDecision, HoldTimeStopsChatteringPerDirection) {
  ModeDecider decider(params());
  EXPECT_EQ(decider.decide(Direction::up, 1.0, 6, 100.0).adjustment, Adjustment::add_vehicles);
  const ModeDecision held = decider.decide(Direction::up, 0.2, 9, 399.0);
  EXPECT_EQ(held.adjustment, Adjustment::hold);
  EXPECT_EQ(held.vehicle_change, 0);
  EXPECT_NE(held.reason.find("held"), std::string::npos) << held.reason;
  // The other direction has its own clock.
  EXPECT_EQ(decider.decide(Direction::down, 0.2, 9, 399.0).adjustment,
            Adjustment::withdraw_vehicles);
  // 300 s after the adjustment the up direction may be adjusted again.
  EXPECT_EQ(decider.decide(Direction::up, 0.2, 9, 400.0).adjustment, Adjustment::withdraw_vehicles);
}

TEST(ModeDecision, WithdrawsAtMostTheWholeFleet) {
  ModeDecider decider(params());
  // Kc 0.5, Kp 0: 0.5 - 0.15 = 0.35 -> 4 of the 5 vehicles (Kc 0.1 <= Kq).
  EXPECT_EQ(decider.decide(Direction::up, 0.0, 5, 0.0).vehicle_change, -4);
}

TEST(ModeDecision, BadParametersAreRefusedByName) {
  DecisionParams p = params();
  p.adjustment_coefficient = 0.0;
  EXPECT_THROW(ModeDecider{p}, std::invalid_argument);
  p = params();
  p.hold_s = std::numeric_limits<double>::quiet_NaN();
  try {
    ModeDecider decider(p);
    FAIL() << "NaN hold accepted";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("hold_s"), std::string::npos) << e.what();
  }
}

Forecast forecast(std::uint32_t sequence, double kp, double issued_s = 0.0) {
  return Forecast{"up", sequence, kp, issued_s, issued_s, issued_s + 900.0, "operator"};
}

TEST(ForecastBook, AcceptsAGoodForecastAndKeepsItForItsValidity) {
  ForecastBook book;
  EXPECT_EQ(book.offer(forecast(1, 1.3, 60.0)), "");
  ASSERT_TRUE(book.in_force(Direction::up, 60.0).has_value());
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 500.0)->kp, 1.3);
  EXPECT_FALSE(book.in_force(Direction::up, 960.0).has_value()); // expired
  EXPECT_FALSE(book.in_force(Direction::down, 500.0).has_value());
}

TEST(ForecastBook, RefusesBadInputAndKeepsTheLastGoodOne) {
  ForecastBook book;
  ASSERT_EQ(book.offer(forecast(1, 1.3)), "");
  Forecast bad = forecast(2, std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(book.offer(bad).find("finite"), std::string::npos);
  bad = forecast(2, std::numeric_limits<double>::infinity());
  EXPECT_NE(book.offer(bad).find("finite"), std::string::npos);
  EXPECT_NE(book.offer(forecast(2, -0.1)).find(">= 0"), std::string::npos);
  bad = forecast(2, 1.0);
  bad.direction = "sideways";
  EXPECT_NE(book.offer(bad).find("unknown direction"), std::string::npos);
  bad = forecast(2, 1.0);
  bad.valid_until_s = bad.valid_from_s;
  EXPECT_NE(book.offer(bad).find("valid_until_s"), std::string::npos);
  EXPECT_NE(book.offer(forecast(1, 1.0)).find("sequence"), std::string::npos); // replayed
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 10.0)->kp, 1.3);
  EXPECT_EQ(book.offer(forecast(2, 0.8, 30.0)), "");
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 40.0)->kp, 0.8);
}

TEST(ForecastBook, AForecastSentAheadComesIntoForceAtItsValidFromTime) {
  ForecastBook book;
  ASSERT_EQ(book.offer(forecast(1, 0.4, 0.0)), "");
  ASSERT_EQ(book.offer(forecast(2, 1.2, 300.0)), ""); // arrives at about 290 s
  ASSERT_EQ(book.offer(forecast(3, 0.6, 600.0)), "");
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 299.99)->kp, 0.4);
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 300.0)->kp, 1.2);
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 599.0)->kp, 1.2);
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 600.0)->kp, 0.6);
  // The first one has expired, the last one covers the time until 1500 s.
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 1400.0)->kp, 0.6);
  EXPECT_FALSE(book.in_force(Direction::up, 1500.0).has_value());
}

TEST(ForecastBook, RefusesAForecastIssuedBeforeTheLastOne) {
  ForecastBook book;
  ASSERT_EQ(book.offer(forecast(5, 1.0, 100.0)), "");
  EXPECT_NE(book.offer(forecast(6, 1.1, 50.0)).find("issued before"), std::string::npos);
}

} // namespace
} // namespace ifom::ats
