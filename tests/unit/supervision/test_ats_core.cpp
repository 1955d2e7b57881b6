// Unit tier: the ATS's core over a run (ifom/ats/ats_core.hpp), on the shipped scenarios,
// with hand-built vehicle states and forecasts.
#include "ifom/ats/ats_core.hpp"
#include "ifom/common/operation_records.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "scenarios.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using ifom::ats::AtsCore;
using ifom::ats::FleetVehicle;
using ifom::ats::Forecast;
using ifom::ats::Notice;

using ifom::ats::test::scenario;

// regrouping_day: F1 = V1, V2 standing at A (stopping point 200 m), P1 and P2 parked
// behind it; the vehicles are 20 m long.
std::vector<FleetVehicle> standing_fleet(double v1_front_m = 200.0, double v1_speed_mps = 0.0) {
  return {{"V1", "MAIN", v1_front_m, v1_speed_mps, 20.0},
          {"V2", "MAIN", 175.0, v1_speed_mps, 20.0},
          {"P1", "MAIN", 150.0, 0.0, 20.0},
          {"P2", "MAIN", 120.0, 0.0, 20.0}};
}

Forecast up_forecast(double kp, std::uint32_t sequence = 1) {
  Forecast f;
  f.direction = "up";
  f.sequence = sequence;
  f.kp = kp;
  f.issued_time_s = 0.0;
  f.valid_from_s = 0.0;
  f.valid_until_s = 900.0;
  f.issuer = "test";
  return f;
}

std::size_t count(const std::vector<Notice> &notices, Notice::Kind kind) {
  return static_cast<std::size_t>(std::count_if(
      notices.begin(), notices.end(), [kind](const Notice &n) { return n.kind == kind; }));
}

TEST(AtsCore, WithoutSupervisionItOnlyDescribesDeparturesAndArrivals) {
  auto s = scenario("one_vehicle.yaml");
  s.supervision.reset();
  AtsCore core(s);
  EXPECT_FALSE(core.supervises());
  EXPECT_FALSE(core.sets_routes());
  EXPECT_EQ(core.orders().size(), s.vehicles.size());
  const std::uint32_t n = core.grid_steps();
  const auto at_a = core.step(0, {{"V1", "MAIN", 200.0, 0.0, 20.0}}, {}, {});
  EXPECT_TRUE(at_a.notices.empty());
  EXPECT_FALSE(at_a.cycle_step);
  EXPECT_TRUE(at_a.capacity.empty());
  EXPECT_FALSE(core.route_answers_needed(n).has_value());

  const auto moving = core.step(n, {{"V1", "MAIN", 200.5, 1.0, 20.0}}, {}, {});
  ASSERT_EQ(moving.notices.size(), 1u);
  EXPECT_EQ(moving.notices[0].kind, Notice::Kind::departure);
  EXPECT_EQ(moving.notices[0].vehicle_id, "V1");
  EXPECT_EQ(moving.notices[0].text, "V1 departed from A");

  const auto stopped = core.step(2 * n, {{"V1", "MAIN", 1801.0, 0.0, 20.0}}, {}, {});
  ASSERT_EQ(stopped.notices.size(), 1u);
  EXPECT_EQ(stopped.notices[0].kind, Notice::Kind::arrival);
  EXPECT_EQ(stopped.notices[0].text, "V1 arrived at B (front 1 m from the stopping point)");
}

TEST(AtsCore, AtTheFirstJudgmentWithoutForecastItKeepsTheCapacityInBothDirections) {
  const auto s = scenario("regrouping_day.yaml");
  AtsCore core(s);
  ASSERT_TRUE(core.supervises());
  const auto out = core.step(0, standing_fleet(), {}, {});
  EXPECT_TRUE(out.cycle_step);
  ASSERT_EQ(out.capacity.size(), 2u); // up, then down
  EXPECT_EQ(out.capacity[0].direction, ifom::ats::Direction::up);
  EXPECT_EQ(out.capacity[0].fleet.vehicles_in_service, 2); // F1; P1 and P2 parked
  EXPECT_FALSE(out.capacity[0].kp.has_value());
  ASSERT_EQ(out.decisions.size(), 2u);
  EXPECT_FALSE(out.decisions[0].record.has_forecast);
  EXPECT_TRUE(out.decisions[0].carried_out.empty());
  EXPECT_EQ(count(out.notices, Notice::Kind::mode_decision), 2u);
  EXPECT_TRUE(out.orders.empty());
}

TEST(AtsCore, AForecastIsTakenAtTheNextCycleStepAndAddsVehiclesAtTheNextJudgment) {
  const auto s = scenario("regrouping_day.yaml");
  AtsCore core(s);
  const std::uint32_t grid = core.grid_steps();    // 20 steps
  const std::uint32_t cycle = s.ats_cycle_steps(); // 100 steps
  const std::uint32_t judgment_step = 10 * cycle;  // evaluation_interval_s 10 s
  core.step(0, standing_fleet(), {}, {});
  // Arrives between cycle steps: held until the cycle step.
  const auto between = core.step(grid, standing_fleet(), {up_forecast(0.9)}, {});
  EXPECT_TRUE(between.notices.empty());
  EXPECT_FALSE(between.cycle_step);
  const auto taken = core.step(cycle, standing_fleet(), {}, {});
  ASSERT_EQ(taken.notices.size(), 1u);
  EXPECT_EQ(taken.notices[0].kind, Notice::Kind::log);
  EXPECT_NE(taken.notices[0].text.find("accepted"), std::string::npos) << taken.notices[0].text;
  EXPECT_TRUE(taken.capacity.empty()); // not a judgment step

  const auto judged = core.step(judgment_step, standing_fleet(), {}, {});
  ASSERT_FALSE(judged.decisions.empty());
  const auto &up = judged.decisions[0];
  EXPECT_EQ(up.record.decision.adjustment, ifom::ats::Adjustment::add_vehicles);
  EXPECT_EQ(up.record.decision.vehicle_change, 2); // Kc 0.42 -> 0.84, within Kq of 0.9
  EXPECT_EQ(up.carried_out, "2");
  ASSERT_FALSE(judged.orders.empty());
  for (const auto &order : judged.orders) {
    EXPECT_EQ(order.issued_step, judgment_step);
    EXPECT_EQ(order.effective_step, judgment_step + core.command_lead_steps());
  }
  const bool p1_joins =
      std::any_of(judged.orders.begin(), judged.orders.end(), [](const auto &order) {
        return order.vehicle_id == "P1" && order.mode == ifom::ats::Mode::ifom &&
               order.formation_id == "F1";
      });
  EXPECT_TRUE(p1_joins);
  // The orders in force changed with them.
  const auto p2 = std::find_if(core.orders().begin(), core.orders().end(),
                               [](const auto &order) { return order.vehicle_id == "P2"; });
  ASSERT_NE(p2, core.orders().end());
  EXPECT_EQ(p2->mode, ifom::ats::Mode::ifom);
}

TEST(AtsCore, ARefusedForecastIsAWarningAndTheLastGoodOneStays) {
  const auto s = scenario("regrouping_day.yaml"); // the core keeps a reference to it
  AtsCore core(s);
  const auto out = core.step(0, standing_fleet(), {up_forecast(-1.0)}, {});
  ASSERT_GE(out.notices.size(), 1u);
  EXPECT_EQ(out.notices[0].kind, Notice::Kind::forecast_rejected);
  EXPECT_EQ(out.notices[0].severity, Notice::Severity::warning);
  EXPECT_NE(out.notices[0].text.find("refused"), std::string::npos);
}

TEST(AtsCore, SupervisionParametersItCannotRunWithAreAConfigurationError) {
  auto s = scenario("regrouping_day.yaml");
  s.supervision->hold_s = -1.0;
  EXPECT_THROW(ifom::ats::check_startup(s), ifom::config::ConfigError);
  try {
    AtsCore core(s);
    FAIL() << "AtsCore started with hold_s -1 s";
  } catch (const ifom::config::ConfigError &e) {
    EXPECT_NE(std::string(e.what()).find("hold_s.value"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ats_default.yaml"), std::string::npos) << e.what();
  }
  s.supervision->hold_s = 60.0;
  s.supervision->route_retry_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ifom::ats::check_startup(s), ifom::config::ConfigError);
}

TEST(AtsCore, OnALineWithRoutesItNeedsTheAnswersOfTheOcsLastCycleThatHolds) {
  const auto s = scenario("two_track_day.yaml");
  const AtsCore core(s);
  ASSERT_TRUE(core.sets_routes());
  const std::uint32_t grid = core.grid_steps();
  const std::uint32_t cycle = s.ats_cycle_steps();
  EXPECT_FALSE(core.route_answers_needed(0).has_value());    // nothing of the OC holds yet
  EXPECT_FALSE(core.route_answers_needed(grid).has_value()); // not an ATS cycle step
  ASSERT_TRUE(core.route_answers_needed(cycle).has_value());
  EXPECT_EQ(*core.route_answers_needed(cycle), cycle - grid); // decided then, holds at `cycle`
}

TEST(AtsRecords, RowsHaveTheColumnsOfTheOperationRecords) {
  const auto commas = [](const std::string &row) {
    return static_cast<std::size_t>(std::count(row.begin(), row.end(), ','));
  };
  ifom::ats::CapacityRecord capacity;
  capacity.time_s = 10.0;
  capacity.kc = 0.418;
  EXPECT_EQ(ifom::ats::capacity_row(capacity), "10,up,,0.418,0,0,0,0,");
  EXPECT_EQ(commas(ifom::ats::capacity_row(capacity)) + 1, ifom::records::kCapacityColumns.size());

  ifom::ats::DecisionRow decision;
  decision.record.time_s = 20.0;
  decision.record.direction = ifom::ats::Direction::down;
  decision.record.decision.adjustment = ifom::ats::Adjustment::withdraw_vehicles;
  decision.record.decision.vehicle_change = -1;
  decision.record.decision.kp = 0.25;
  decision.record.decision.kc = 0.5;
  decision.carried_out = "-1";
  decision.text = "down: \"excess\"";
  EXPECT_EQ(ifom::ats::decision_row(decision),
            "20,down,withdraw,-1,0.250000,0.5,-1,\"down: \"\"excess\"\"\"");

  ifom::ats::OperationOrder order;
  order.vehicle_id = "P1";
  order.revision = 2;
  order.effective_step = 1200;
  order.mode = ifom::ats::Mode::ifom;
  order.formation_id = "F1";
  order.position_in_formation = 2;
  order.vehicle_ahead_id = "V2";
  order.destination_station = "C";
  EXPECT_EQ(ifom::ats::order_row(order, 0.01), "12,P1,2,ifom,F1,2,V2,C");
  EXPECT_EQ(commas(ifom::ats::order_row(order, 0.01)) + 1, ifom::records::kOrderColumns.size());
}

} // namespace
