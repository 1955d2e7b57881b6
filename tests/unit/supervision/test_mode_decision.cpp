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
// Kq 0.15, hold 300 s, a fleet of 20 vehicles.
constexpr int kDecisionFleet = 20;
DecisionParams params_of_20_vehicles() {
  return DecisionParams{0.15, 300.0, 10000.0, 1000.0, kDecisionFleet};
}

TEST(ModeDecision, CapacityCoefficientIsOfferedOverReferenceCapacity) {
  EXPECT_DOUBLE_EQ(capacity_coefficient(6, params_of_20_vehicles()), 0.6);
  EXPECT_DOUBLE_EQ(capacity_coefficient(0, params_of_20_vehicles()), 0.0);
}

TEST(ModeDecision, ShortOfCapacityAddsTheFewestVehiclesThatSuffice) {
  ModeDecider decider(params_of_20_vehicles());
  // Kc 0.6, Kp 1.0: |0.4| > 0.15; 0.4 - 0.15 = 0.25 -> 3 vehicles (Kc 0.9, |0.1| <= Kq).
  const ModeDecision d = decider.decide(Direction::up, 1.0, 6, 0.0);
  EXPECT_EQ(d.adjustment, Adjustment::add_vehicles);
  EXPECT_EQ(d.vehicle_change, 3);
  EXPECT_NE(d.reason.find("short"), std::string::npos) << d.reason;
}

TEST(ModeDecision, ExcessCapacityWithdrawsVehicles) {
  ModeDecider decider(params_of_20_vehicles());
  // Kc 0.8, Kp 0.3: 0.5 - 0.15 = 0.35 -> 4 vehicles (Kc 0.4, |0.1| <= Kq).
  const ModeDecision d = decider.decide(Direction::down, 0.3, 8, 0.0);
  EXPECT_EQ(d.adjustment, Adjustment::withdraw_vehicles);
  EXPECT_EQ(d.vehicle_change, -4);
  EXPECT_NE(d.reason.find("excess"), std::string::npos) << d.reason;
}

TEST(ModeDecision, AtTheBoundaryTheCapacityIsKept) {
  ModeDecider decider(DecisionParams{0.25, 300.0, 10000.0, 1000.0, kDecisionFleet});
  // |Kp - Kc| = 0.25 = Kq exactly (binary-exact numbers): Eq. 1 is strict.
  EXPECT_EQ(decider.decide(Direction::up, 0.75, 5, 0.0).adjustment, Adjustment::keep);
  EXPECT_EQ(decider.decide(Direction::up, 0.25, 5, 0.0).adjustment, Adjustment::keep);
  EXPECT_EQ(decider.decide(Direction::up, 0.7500001, 5, 0.0).adjustment, Adjustment::add_vehicles);
}

TEST(ModeDecision, HoldTimeStopsChatteringPerDirection) {
  ModeDecider decider(params_of_20_vehicles());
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

TEST(ModeDecision, TheMeasuredKcAndItsPerVehicleShareCountTheChange) {
  ModeDecider decider(params_of_20_vehicles());
  // The service run measured Kc 0.912 with one vehicle's share 0.456 (not the 0.1 of
  // capacity_coefficient): Kp 1.5 is 0.588 short, 0.588 - 0.15 = 0.438 -> 1 vehicle.
  const ModeDecision add = decider.decide(Direction::up, 1.5, 2, 0.0, 0.912, 0.456);
  EXPECT_EQ(add.adjustment, Adjustment::add_vehicles);
  EXPECT_EQ(add.vehicle_change, 1);
  EXPECT_NE(add.reason.find("of Kc 0.456 each"), std::string::npos) << add.reason;
  // Kc 2.28 of five vehicles against Kp 0: 2.13 / 0.456 -> 5, the 5 in service.
  const ModeDecision withdraw = decider.decide(Direction::down, 0.0, 5, 0.0, 2.28, 0.456);
  EXPECT_EQ(withdraw.vehicle_change, -5);
  // Without a share, capacity_coefficient's (0.1): the same Kc asks for 5 vehicles.
  EXPECT_EQ(
      ModeDecider(params_of_20_vehicles()).decide(Direction::up, 1.5, 2, 0.0, 0.912).vehicle_change,
      5);
}

TEST(ModeDecision, AStepWiderThanTwoKqMovesKcOnlyTowardsKp) {
  // One vehicle 0.456 of Kc, Kq 0.15 (2 Kq = 0.30): the smallest count within Kq can
  // overshoot; the count taken lands nearest Kp and strictly nearer than before.
  EXPECT_EQ(vehicles_towards_kp(0.20, 0.15, 0.456, 1), 0);  // 1 lands 0.256 away: keep
  EXPECT_EQ(vehicles_towards_kp(0.25, 0.15, 0.456, 1), 1);  // 0.206 < 0.25: add 1
  EXPECT_EQ(vehicles_towards_kp(0.228, 0.15, 0.456, 1), 0); // a tie with keeping: keep
  EXPECT_EQ(vehicles_towards_kp(1.98, 0.15, 0.456, 5), 4);  // 5 lands 0.30 away, 4 0.156
  EXPECT_EQ(vehicles_towards_kp(0.60, 0.15, 0.456, 1), 1);  // within Kq: unchanged
  // A step of at most 2 Kq: always the count within Kq (the rule of Eq. 1 unchanged).
  for (double gap = 0.16; gap < 3.0; gap += 0.01) {
    const int within = static_cast<int>(std::ceil((gap - 0.15) / 0.3 - 1e-12));
    EXPECT_EQ(vehicles_towards_kp(gap, 0.15, 0.3, within), within) << gap;
  }

  ModeDecider decider(params_of_20_vehicles());
  // Kc 0.912 (two vehicles), Kp 1.112: 0.2 short; a third vehicle makes Kc 1.368,
  // 0.256 in excess: the next judgment would withdraw it again. Keep, no hold started.
  const ModeDecision keep = decider.decide(Direction::up, 1.112, 2, 0.0, 0.912, 0.456);
  EXPECT_EQ(keep.adjustment, Adjustment::keep);
  EXPECT_EQ(keep.vehicle_change, 0);
  EXPECT_NE(keep.reason.find("would overshoot"), std::string::npos) << keep.reason;
  EXPECT_EQ(decider.decide(Direction::up, 1.2, 2, 10.0, 0.912, 0.456).vehicle_change, 1);
  // Withdrawing for a gap of 0.2 in excess would leave 0.256 short: keep.
  EXPECT_EQ(decider.decide(Direction::down, 0.712, 2, 0.0, 0.912, 0.456).adjustment,
            Adjustment::keep);
  // No swing: after the add (Kc 1.368 at Kp 1.2, 0.168 in excess) the decision keeps.
  EXPECT_EQ(decider.decide(Direction::up, 1.2, 3, 1000.0, 1.368, 0.456).adjustment,
            Adjustment::keep);
}

TEST(ModeDecision, WithKcFromTheServiceRunTheHoldIsTheMeasuringWindow) {
  DecisionParams p = params_of_20_vehicles();
  p.kc_settle_s = 900.0; // longer than hold_s 300
  ModeDecider decider(p);
  // Not held at the start: the first adjustment starts the clock.
  EXPECT_EQ(decider.decide(Direction::up, 1.5, 2, 0.0, 0.912, 0.456).adjustment,
            Adjustment::add_vehicles);
  const ModeDecision held = decider.decide(Direction::up, 1.5, 3, 899.0, 0.912, 0.456);
  EXPECT_EQ(held.adjustment, Adjustment::hold);
  EXPECT_NE(held.reason.find("hold 900 s, the measured Kc's window"), std::string::npos)
      << held.reason;
  EXPECT_EQ(decider.decide(Direction::up, 1.5, 3, 900.0, 0.912, 0.456).adjustment,
            Adjustment::add_vehicles);
  p.kc_settle_s = -1.0;
  EXPECT_THROW(ModeDecider{p}, std::invalid_argument);
}

TEST(ModeDecision, WithdrawsAtMostTheWholeFleet) {
  ModeDecider decider(params_of_20_vehicles());
  // Kc 0.5, Kp 0: 0.5 - 0.15 = 0.35 -> 4 of the 5 vehicles (Kc 0.1 <= Kq).
  EXPECT_EQ(decider.decide(Direction::up, 0.0, 5, 0.0).vehicle_change, -4);
}

TEST(ModeDecision, ExtremeForecastsGiveAChangeBoundedByTheFleet) {
  constexpr double kDenormal = std::numeric_limits<double>::denorm_min();
  constexpr double kLargest = std::numeric_limits<double>::max();
  // Far more demand than the fleet carries: add at most the whole fleet.
  for (const double kp : {kLargest, 1e308, std::numeric_limits<double>::infinity(), 1e20}) {
    ModeDecider decider(params_of_20_vehicles());
    const ModeDecision d = decider.decide(Direction::down, kp, 6, 0.0);
    EXPECT_EQ(d.adjustment, Adjustment::add_vehicles) << kp;
    EXPECT_EQ(d.vehicle_change, kDecisionFleet) << kp;
    EXPECT_NE(d.reason.find("add 20 vehicle(s) (at most the fleet of 20; Eq. 1 asks for more)"),
              std::string::npos)
        << d.reason;
  }
  ModeDecider decider(params_of_20_vehicles());
  EXPECT_EQ(decider.decide(Direction::up, kLargest, 0, 0.0).vehicle_change, kDecisionFleet);
  // More in service than the fleet (a bad count) is taken as the whole fleet: Kc 2.0,
  // withdraw to within Kq of Kp 0.
  const ModeDecision bad_count = decider.decide(Direction::down, 0.0, 1000, 1000.0);
  EXPECT_EQ(bad_count.vehicle_change, -(kDecisionFleet - 1));
  EXPECT_DOUBLE_EQ(bad_count.kc, 2.0);
  // A withdrawal is bounded by the vehicles in service.
  EXPECT_NE(
      decider.decide(Direction::down, -kLargest, 3, 2000.0)
          .reason.find("withdraw 3 vehicle(s) (at most those in service, 3; Eq. 1 asks for more)"),
      std::string::npos);
  // No or almost no demand: withdraw down to the vehicle within Kq (Kc 0.1), never more
  // than are in service.
  for (const double kp : {0.0, kDenormal, -kDenormal}) {
    ModeDecider fresh(params_of_20_vehicles());
    EXPECT_EQ(fresh.decide(Direction::up, kp, 6, 0.0).vehicle_change, -5) << kp;
    EXPECT_EQ(fresh.decide(Direction::down, kp, 1, 0.0).adjustment, Adjustment::keep) << kp;
  }
  // Not a number: |Kp - Kc| > Kq is false, the capacity is kept.
  const ModeDecision nan =
      decider.decide(Direction::up, std::numeric_limits<double>::quiet_NaN(), 6, 2000.0);
  EXPECT_EQ(nan.adjustment, Adjustment::keep);
  EXPECT_EQ(nan.vehicle_change, 0);
}

TEST(ModeDecision, BadParametersAreRefusedByName) {
  DecisionParams p = params_of_20_vehicles();
  p.adjustment_coefficient = 0.0;
  EXPECT_THROW(ModeDecider{p}, std::invalid_argument);
  p = params_of_20_vehicles();
  p.fleet_vehicles = 0;
  EXPECT_THROW(ModeDecider{p}, std::invalid_argument);
  p = params_of_20_vehicles();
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
  EXPECT_EQ(book.offer(forecast(1, 1.3, 60.0), 0.0), "");
  ASSERT_TRUE(book.in_force(Direction::up, 60.0).has_value());
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 500.0)->kp, 1.3);
  EXPECT_FALSE(book.in_force(Direction::up, 960.0).has_value()); // expired
  EXPECT_FALSE(book.in_force(Direction::down, 500.0).has_value());
}

TEST(ForecastBook, RefusesBadInputAndKeepsTheLastGoodOne) {
  ForecastBook book;
  ASSERT_EQ(book.offer(forecast(1, 1.3), 0.0), "");
  Forecast bad = forecast(2, std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(book.offer(bad, 0.0).find("finite"), std::string::npos);
  bad = forecast(2, std::numeric_limits<double>::infinity());
  EXPECT_NE(book.offer(bad, 0.0).find("finite"), std::string::npos);
  EXPECT_NE(book.offer(forecast(2, -0.1), 0.0).find(">= 0"), std::string::npos);
  bad = forecast(2, 1.0);
  bad.direction = "sideways";
  EXPECT_NE(book.offer(bad, 0.0).find("unknown direction"), std::string::npos);
  bad = forecast(2, 1.0);
  bad.valid_until_s = bad.valid_from_s;
  EXPECT_NE(book.offer(bad, 0.0).find("valid_until_s"), std::string::npos);
  EXPECT_NE(book.offer(forecast(1, 1.0), 0.0).find("sequence"), std::string::npos); // replayed
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 10.0)->kp, 1.3);
  EXPECT_EQ(book.offer(forecast(2, 0.8, 30.0), 0.0), "");
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 40.0)->kp, 0.8);
}

TEST(ForecastBook, AForecastSentAheadComesIntoForceAtItsValidFromTime) {
  ForecastBook book;
  ASSERT_EQ(book.offer(forecast(1, 0.4, 0.0), 0.0), "");
  ASSERT_EQ(book.offer(forecast(2, 1.2, 300.0), 290.0), ""); // sent 10 s ahead
  ASSERT_EQ(book.offer(forecast(3, 0.6, 600.0), 0.0), "");
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 299.99)->kp, 0.4);
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 300.0)->kp, 1.2);
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 599.0)->kp, 1.2);
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 600.0)->kp, 0.6);
  // The first one has expired, the last one covers the time until 1500 s.
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 1400.0)->kp, 0.6);
  EXPECT_FALSE(book.in_force(Direction::up, 1500.0).has_value());
}

TEST(ForecastBook, RefusesValuesOutsideThePlausibilityBoundsByName) {
  ForecastBook book;
  ASSERT_EQ(book.offer(forecast(1, 1.3), 0.0), "");
  for (const double kp : {1e308, std::numeric_limits<double>::max(), 100.5}) {
    const std::string problem = book.offer(forecast(2, kp), 0.0);
    EXPECT_NE(problem.find("is above the bound 100"), std::string::npos) << problem;
  }
  EXPECT_EQ(book.offer(forecast(2, 100.0), 0.0), ""); // the bound itself
  EXPECT_EQ(book.offer(forecast(3, std::numeric_limits<double>::denorm_min()), 0.0), "");
  // Times: --at 1e300 names the issue time, not the validity (1e300 + 900 == 1e300).
  std::string problem = book.offer(forecast(4, 1.0, 1e300), 0.0);
  EXPECT_NE(problem.find("issued_time_s 1e+300 s is after 86400 s"), std::string::npos) << problem;
  Forecast bad = forecast(4, 1.0);
  bad.valid_from_s = 1e300;
  bad.valid_until_s = 2e300;
  problem = book.offer(bad, 0.0);
  EXPECT_NE(problem.find("valid_from_s 1e+300 s is after 86400 s"), std::string::npos) << problem;
  bad = forecast(4, 1.0);
  bad.valid_until_s = 1e300;
  problem = book.offer(bad, 0.0);
  EXPECT_NE(problem.find("validity 1e+300 s is longer than 86400 s"), std::string::npos) << problem;
  // Issued "now" (< 0): only the validity's length counts.
  bad = Forecast{"up", 4, 1.0, -1e308, -1e308, 1e308, "raw writer"};
  EXPECT_NE(forecast_problem(bad).find("validity"), std::string::npos);
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 10.0)->kp,
                   std::numeric_limits<double>::denorm_min());
}

TEST(ForecastBook, TheScenarioTightensTheBounds) {
  ForecastBook book(ForecastLimits{2.0, 300.0, 900.0});
  EXPECT_NE(book.offer(forecast(1, 2.5), 0.0).find("kp 2.5 is above the bound 2"),
            std::string::npos);
  EXPECT_NE(book.offer(forecast(1, 1.0, 301.0), 0.0).find("after 300 s"), std::string::npos);
  Forecast day = forecast(1, 1.0);
  day.valid_until_s = 3600.0;
  EXPECT_NE(book.offer(day, 0.0).find("longer than 900 s"), std::string::npos);
  EXPECT_EQ(book.offer(forecast(1, 2.0, 300.0), 0.0), "");
}

TEST(ForecastBook, AForecastFromThePastIsClampedToNowOrRefusedWhenOver) {
  // Valid from 2 s, arriving at 23 s: in force from 23 s, until its end.
  Arrival late = on_arrival(forecast(1, 1.3, 2.0), 23.0);
  EXPECT_DOUBLE_EQ(late.forecast.valid_from_s, 23.0);
  EXPECT_DOUBLE_EQ(late.forecast.valid_until_s, 902.0);
  EXPECT_DOUBLE_EQ(late.forecast.issued_time_s, 2.0);
  EXPECT_NE(late.clamped.find("valid from 2 s, already past at 23 s: clamped to start now"),
            std::string::npos)
      << late.clamped;
  ForecastBook book;
  EXPECT_EQ(book.offer(late.forecast, 23.0), "");
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 23.0)->valid_from_s, 23.0);
  // Issued "now": stamped, validity kept, nothing clamped.
  const Arrival now = on_arrival(Forecast{"up", 2, 0.5, -1.0, -1.0, 899.0, "operator"}, 40.0);
  EXPECT_DOUBLE_EQ(now.forecast.issued_time_s, 40.0);
  EXPECT_DOUBLE_EQ(now.forecast.valid_until_s, 940.0);
  EXPECT_TRUE(now.clamped.empty());
  // Ahead of time: left alone.
  EXPECT_TRUE(on_arrival(forecast(3, 0.5, 60.0), 40.0).clamped.empty());
  // A validity already over is refused, the one in force stays.
  const Arrival over = on_arrival(forecast(4, 0.1, 0.0), 1000.0);
  EXPECT_TRUE(over.clamped.empty());
  const std::string problem = book.offer(over.forecast, 1000.0);
  EXPECT_NE(problem.find("valid until 900 s, already over at 1000 s"), std::string::npos)
      << problem;
  EXPECT_DOUBLE_EQ(book.in_force(Direction::up, 500.0)->kp, 1.3);
}

TEST(ForecastBook, RefusesAForecastIssuedBeforeTheLastOne) {
  ForecastBook book;
  ASSERT_EQ(book.offer(forecast(5, 1.0, 100.0), 0.0), "");
  EXPECT_NE(book.offer(forecast(6, 1.1, 50.0), 0.0).find("issued before"), std::string::npos);
}

} // namespace
} // namespace ifom::ats
