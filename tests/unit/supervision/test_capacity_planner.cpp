// The ATS's judgment loop over time: when it judges, what it reports, which decisions
// become events.
#include "ifom/ats/capacity_planner.hpp"
#include "ifom/ats/supervision.hpp"
#include "ifom/common/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ifom::ats {
namespace {

constexpr int kPlannedFleet = 30;

config::SupervisionParams supervision_params() {
  config::SupervisionParams p;
  p.adjustment_coefficient = 0.15;
  p.hold_s = 120.0;
  p.evaluation_interval_s = 10.0;
  p.reference_capacity_pph = 6000.0;
  p.vehicle_capacity_pax = 100.0;
  p.cycle_time_s = 1800.0; // 200 passengers/h per vehicle: one vehicle = 1/30 of C_ref
  return p;
}

Forecast up(std::uint32_t sequence, double kp, double at_s) {
  return Forecast{"up", sequence, kp, at_s, at_s, at_s + 900.0, "test"};
}

std::map<Direction, FleetCount> fleet(int up_vehicles, int up_formations = 0) {
  return {{Direction::up, {up_vehicles, up_formations}}, {Direction::down, {0, 0}}};
}

TEST(CapacityPlanner, VehicleCapacityPerHourComesFromTheCycleTime) {
  EXPECT_DOUBLE_EQ(supervision_params().vehicle_capacity_pph(), 200.0);
  EXPECT_DOUBLE_EQ(decision_params(supervision_params(), kPlannedFleet).vehicle_capacity_pph,
                   200.0);
}

TEST(CapacityPlanner, ReportsCapacityAgainstDemandForBothDirections) {
  CapacityPlanner planner(supervision_params(), kPlannedFleet);
  ForecastBook book;
  ASSERT_EQ(book.offer(up(1, 0.2, 0.0), 0.0), "");
  const auto judgment = planner.update(0.0, book, fleet(6, 2));
  ASSERT_EQ(judgment.capacity.size(), 2u);
  const CapacityRecord &u = judgment.capacity[0];
  EXPECT_EQ(u.direction, Direction::up);
  EXPECT_DOUBLE_EQ(u.kc, 6.0 * 200.0 / 6000.0);
  EXPECT_DOUBLE_EQ(u.capacity_pph, 1200.0);
  ASSERT_TRUE(u.kp && u.demand_pph);
  EXPECT_DOUBLE_EQ(*u.demand_pph, 1200.0);
  EXPECT_EQ(u.fleet.formations, 2);
  const CapacityRecord &d = judgment.capacity[1];
  EXPECT_EQ(d.direction, Direction::down);
  EXPECT_FALSE(d.kp.has_value());
  EXPECT_DOUBLE_EQ(d.kc, 0.0);
}

TEST(CapacityPlanner, RaisesAnEventOnAdjustmentsAndOnChangesOfOutcomeOnly) {
  CapacityPlanner planner(supervision_params(), kPlannedFleet);
  ForecastBook book;
  // No forecast: one event per direction, then nothing while nothing changes.
  auto j = planner.update(0.0, book, fleet(3));
  ASSERT_EQ(j.decisions.size(), 2u);
  EXPECT_FALSE(j.decisions[0].has_forecast);
  EXPECT_NE(j.decisions[0].decision.reason.find("no forecast"), std::string::npos);
  EXPECT_TRUE(planner.update(10.0, book, fleet(3)).decisions.empty());
  // Kp 0.5 against Kc 0.1 with Kq 0.15: short by 0.25 -> add ceil(0.25 / (1/30)) = 8.
  ASSERT_EQ(book.offer(up(1, 0.5, 15.0), 0.0), "");
  EXPECT_TRUE(planner.update(10.0, book, fleet(3)).decisions.empty()); // not yet in force
  j = planner.update(15.0, book, fleet(3));
  ASSERT_EQ(j.decisions.size(), 1u);
  EXPECT_EQ(j.decisions[0].decision.adjustment, Adjustment::add_vehicles);
  EXPECT_EQ(j.decisions[0].decision.vehicle_change, 8);
  // Within the hold time the rule still calls for an adjustment: one "hold" event.
  j = planner.update(25.0, book, fleet(3));
  ASSERT_EQ(j.decisions.size(), 1u);
  EXPECT_EQ(j.decisions[0].decision.adjustment, Adjustment::hold);
  EXPECT_TRUE(planner.update(35.0, book, fleet(3)).decisions.empty());
  // The vehicles came: capacity matches, "keep" is news once.
  j = planner.update(45.0, book, fleet(11));
  ASSERT_EQ(j.decisions.size(), 1u);
  EXPECT_EQ(j.decisions[0].decision.adjustment, Adjustment::keep);
  EXPECT_TRUE(planner.update(55.0, book, fleet(11)).decisions.empty());
  // After the hold time a fall of demand withdraws vehicles.
  ASSERT_EQ(book.offer(up(2, 0.1, 200.0), 0.0), "");
  j = planner.update(200.0, book, fleet(11));
  ASSERT_EQ(j.decisions.size(), 1u);
  EXPECT_EQ(j.decisions[0].decision.adjustment, Adjustment::withdraw_vehicles);
  EXPECT_LT(j.decisions[0].decision.vehicle_change, 0);
}

TEST(CapacityPlanner, ExtremeForecastsGiveBoundedDecisions) {
  CapacityPlanner planner(supervision_params(), kPlannedFleet);
  // A book without bounds, so that the extremes reach the planner.
  constexpr double kLargest = std::numeric_limits<double>::max();
  ForecastBook book(ForecastLimits{kLargest, kLargest, kLargest});
  ASSERT_EQ(book.offer(Forecast{"up", 1, kLargest, 0.0, 0.0, 1e300, "test"}, 0.0), "");
  ASSERT_EQ(book.offer(Forecast{"down", 1, std::numeric_limits<double>::denorm_min(), 0.0, 0.0,
                                1e300, "test"},
                       0.0),
            "");
  const std::map<Direction, FleetCount> count{{Direction::up, {3, 1}}, {Direction::down, {12, 2}}};
  const auto j = planner.update(1e6, book, count); // far into the validity
  ASSERT_EQ(j.decisions.size(), 2u);
  EXPECT_EQ(j.decisions[0].decision.adjustment, Adjustment::add_vehicles);
  EXPECT_EQ(j.decisions[0].decision.vehicle_change, kPlannedFleet);
  // Kc 0.4 against Kp ~0: withdraw to within Kq, ceil((0.4 - 0.15) x 30) = 8.
  EXPECT_EQ(j.decisions[1].decision.adjustment, Adjustment::withdraw_vehicles);
  EXPECT_EQ(j.decisions[1].decision.vehicle_change, -8);
  for (const CapacityRecord &r : j.capacity) {
    EXPECT_TRUE(std::isfinite(r.kc) && std::isfinite(r.capacity_pph));
  }
}

TEST(CapacityPlanner, ForecastBoundsComeFromTheScenarioFleetAndDuration) {
  const config::Scenario scenario =
      config::load_scenario(IFOM_SOURCE_DIR "/scenarios/regrouping_day.yaml");
  const ForecastLimits limits = forecast_limits(scenario);
  // 4 vehicles of 115 passengers every 1980 s: Kc 0.836 at C_ref 1000; ten times that.
  EXPECT_NEAR(limits.max_kp, 10.0 * 4.0 * 115.0 * 3600.0 / 1980.0 / 1000.0, 1e-9);
  EXPECT_DOUBLE_EQ(limits.max_time_s, scenario.duration_s);
  EXPECT_DOUBLE_EQ(limits.max_validity_s, kMaxForecastValidity_s);
  // No supervision: the absolute Kp bound.
  const config::Scenario alone =
      config::load_scenario(IFOM_SOURCE_DIR "/scenarios/three_vehicle_ifom_unsupervised.yaml");
  EXPECT_DOUBLE_EQ(forecast_limits(alone).max_kp, kMaxForecastKp);
}

TEST(CapacityPlanner, CountsTheScenarioFleetInServiceByDirection) {
  const config::Scenario scenario =
      config::load_scenario(IFOM_SOURCE_DIR "/scenarios/three_vehicle_ifom.yaml");
  auto orders = initial_orders(scenario);
  auto count = fleet_in_service(scenario, orders);
  EXPECT_EQ(count[Direction::up].vehicles_in_service, 3);
  EXPECT_EQ(count[Direction::up].formations, 1);
  EXPECT_EQ(count[Direction::down].vehicles_in_service, 0);
  orders[2].mode = Mode::inactive;
  count = fleet_in_service(scenario, orders);
  EXPECT_EQ(count[Direction::up].vehicles_in_service, 2);
}

} // namespace
} // namespace ifom::ats
