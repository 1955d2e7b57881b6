// Unit tier: the ATS takes a failed vehicle out of service (ifom/ats/failures.hpp): its
// formation cut at it, the members behind alone in SVOM, never regrouped again; through
// AtsCore at its cycle step, and out of Kc.
#include "ifom/ats/ats_core.hpp"
#include "ifom/ats/failures.hpp"
#include "scenarios.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using ifom::ats::AtsCore;
using ifom::ats::FleetVehicle;
using ifom::ats::Mode;
using ifom::ats::OperationOrder;
using ifom::ats::take_out_failed;
using ifom::ats::test::scenario;

const OperationOrder &order_of(const std::vector<OperationOrder> &orders, const std::string &id) {
  const auto found = std::find_if(orders.begin(), orders.end(),
                                  [&](const OperationOrder &o) { return o.vehicle_id == id; });
  EXPECT_NE(found, orders.end()) << id;
  return *found;
}

void expect_alone_behind(const OperationOrder &o, const std::string &ahead_id) {
  EXPECT_EQ(o.mode, Mode::svom) << o.vehicle_id;
  EXPECT_TRUE(o.formation_id.empty()) << o.vehicle_id;
  EXPECT_EQ(o.formation_size, 1) << o.vehicle_id;
  EXPECT_EQ(o.vehicle_ahead_id, ahead_id) << o.vehicle_id;
  EXPECT_EQ(o.destination_station, "B") << o.vehicle_id << ": the formation's";
  EXPECT_FALSE(o.park_when_stopped) << o.vehicle_id << ": stays in service";
}

// fault_vobc_crash: F1 = V1, V2, V3 from A to B.
TEST(AtsFailures, AMiddleMemberFailsItsFormationIsCutAtItAndTheMemberBehindRunsAlone) {
  const auto s = scenario("fault_vobc_crash.yaml");
  auto orders = ifom::ats::initial_orders(s);
  const auto result = take_out_failed("V2", orders, 3000, 3200);
  ASSERT_EQ(result.changed.size(), 3u);
  for (const auto &o : result.changed) {
    EXPECT_EQ(o.revision, 2u) << o.vehicle_id;
    EXPECT_EQ(o.issued_step, 3000u);
    EXPECT_EQ(o.effective_step, 3200u);
  }
  const auto &v2 = order_of(orders, "V2");
  EXPECT_EQ(v2.mode, Mode::inactive);
  EXPECT_TRUE(v2.failed);
  const auto &v1 = order_of(orders, "V1");
  EXPECT_EQ(v1.mode, Mode::svom) << "one member left ahead: alone";
  EXPECT_TRUE(v1.formation_id.empty());
  EXPECT_EQ(v1.formation_size, 1);
  EXPECT_TRUE(v1.formation_rear_id.empty());
  expect_alone_behind(order_of(orders, "V3"), "V2");
  EXPECT_EQ(result.notes.size(), 3u);
  // Once: a failed vehicle is not taken out again.
  EXPECT_TRUE(take_out_failed("V2", orders, 3100, 3300).changed.empty());
}

TEST(AtsFailures, TheLeaderFailsEachMemberBehindRunsAloneBehindTheOneAheadOfIt) {
  const auto s = scenario("fault_vobc_crash.yaml");
  auto orders = ifom::ats::initial_orders(s);
  EXPECT_EQ(take_out_failed("V1", orders, 10, 20).changed.size(), 3u);
  EXPECT_EQ(order_of(orders, "V1").mode, Mode::inactive);
  expect_alone_behind(order_of(orders, "V2"), "V1");
  expect_alone_behind(order_of(orders, "V3"), "V2");
}

TEST(AtsFailures, TheRearFailsTheMembersAheadStayTheFormation) {
  const auto s = scenario("fault_vobc_crash.yaml");
  auto orders = ifom::ats::initial_orders(s);
  EXPECT_EQ(take_out_failed("V3", orders, 10, 20).changed.size(), 3u);
  const auto &v1 = order_of(orders, "V1");
  const auto &v2 = order_of(orders, "V2");
  EXPECT_EQ(v1.mode, Mode::ifom);
  EXPECT_EQ(v1.formation_id, "F1");
  EXPECT_EQ(v1.formation_size, 2);
  EXPECT_EQ(v1.formation_rear_id, "V2");
  EXPECT_EQ(v2.mode, Mode::ifom);
  EXPECT_EQ(v2.position_in_formation, 1);
  EXPECT_EQ(v2.formation_size, 2);
  EXPECT_EQ(v2.vehicle_ahead_id, "V1");
  EXPECT_EQ(order_of(orders, "V3").mode, Mode::inactive);
}

TEST(AtsFailures, AnUnknownVehicleChangesNothing) {
  const auto s = scenario("fault_vobc_crash.yaml");
  auto orders = ifom::ats::initial_orders(s);
  EXPECT_TRUE(take_out_failed("V9", orders, 10, 20).changed.empty());
}

// regrouping_day: F1 = V1, V2 standing at A, P1 and P2 parked behind it (20 m long).
std::vector<FleetVehicle> fleet_with_v2_failed(bool failed) {
  return {{"V1", "MAIN", 200.0, 0.0, 20.0},
          {"V2", "MAIN", 175.0, 0.0, 20.0, failed},
          {"P1", "MAIN", 150.0, 0.0, 20.0},
          {"P2", "MAIN", 120.0, 0.0, 20.0}};
}

TEST(AtsFailures, TheAtsTakesAFailedVehicleOutAtItsCycleStepOutOfKcAndNeverAddsItAgain) {
  const auto s = scenario("regrouping_day.yaml");
  AtsCore core(s);
  const std::uint32_t grid = core.grid_steps();
  const std::uint32_t cycle = s.ats_cycle_steps();
  const std::uint32_t judgment_step = 10 * cycle; // evaluation_interval_s 10 s
  const auto start = core.step(0, fleet_with_v2_failed(false), {}, {});
  ASSERT_EQ(start.capacity.size(), 2u);
  EXPECT_EQ(start.capacity[0].fleet.vehicles_in_service, 2);
  // Seen between cycle steps: taken at the next one.
  EXPECT_TRUE(core.step(grid, fleet_with_v2_failed(true), {}, {}).orders.empty());
  const auto taken = core.step(cycle, fleet_with_v2_failed(true), {}, {});
  ASSERT_EQ(taken.orders.size(), 2u); // V2, and V1 alone
  for (const auto &o : taken.orders) {
    EXPECT_EQ(o.issued_step, cycle);
    EXPECT_EQ(o.effective_step, cycle + core.command_lead_steps());
  }
  EXPECT_EQ(order_of(core.orders(), "V2").mode, Mode::inactive);
  EXPECT_EQ(order_of(core.orders(), "V1").mode, Mode::svom);
  const bool warned = std::any_of(taken.notices.begin(), taken.notices.end(), [](const auto &n) {
    return n.vehicle_id == "V2" && n.text.find("failed") != std::string::npos;
  });
  EXPECT_TRUE(warned);
  // A forecast that asks for more vehicles: the failed V2 is not added, and P1 and P2,
  // parked behind it, cannot join V1 across it.
  ifom::ats::Forecast forecast;
  forecast.direction = "up";
  forecast.sequence = 1;
  forecast.kp = 1.5;
  forecast.valid_until_s = 900.0;
  forecast.issuer = "test";
  core.step(cycle + grid, fleet_with_v2_failed(true), {forecast}, {});
  const auto judged = core.step(judgment_step, fleet_with_v2_failed(true), {}, {});
  ASSERT_FALSE(judged.capacity.empty());
  EXPECT_EQ(judged.capacity[0].fleet.vehicles_in_service, 1) << "V1: V2 is out of Kc";
  ASSERT_FALSE(judged.decisions.empty());
  EXPECT_EQ(judged.decisions[0].record.decision.adjustment, ifom::ats::Adjustment::add_vehicles);
  EXPECT_TRUE(judged.orders.empty());
  for (const char *id : {"V2", "P1", "P2"}) {
    EXPECT_EQ(order_of(core.orders(), id).mode, Mode::inactive) << id;
  }
}

} // namespace
