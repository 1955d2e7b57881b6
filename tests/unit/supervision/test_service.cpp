// Unit tier: service runs (ats/core service.hpp) on scenarios/circulation.yaml: the ATS
// gives a unit in service the next station when it has arrived at its destination,
// lap after lap across the wrap, a formation through its leader, and after the service
// end sends it to the next terminal platform, where it stands.
#include "ifom/ats/ats_core.hpp"
#include "ifom/ats/service.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace ifom;
using ifom::test::kSource;

class Service : public testing::Test {
protected:
  Service()
      : scenario(config::load_scenario(kSource / "scenarios/circulation.yaml")),
        orders(ats::initial_orders(scenario)) {}
  const ats::OperationOrder &order(const std::string &id) const {
    return *std::find_if(orders.begin(), orders.end(),
                         [&](const ats::OperationOrder &o) { return o.vehicle_id == id; });
  }
  config::Scenario scenario;
  std::vector<ats::OperationOrder> orders;
  std::vector<std::string> notes;
};

TEST_F(Service, ThePathRunsLapAfterLapWithItsTerminalPlatforms) {
  ats::ServiceDispatcher service(scenario);
  ASSERT_TRUE(service.any());
  std::vector<std::string> path;
  std::string at = "A-up";
  for (int k = 0; k < 9; ++k) {
    path.push_back(at);
    at = service.next_station(at)->id;
  }
  EXPECT_EQ(path, (std::vector<std::string>{"A-up", "B-up", "C-up", "D-up", "D-down", "C-down",
                                            "B-down", "A-down", "A-up"}));
  EXPECT_TRUE(service.terminal_platform("D-up"));
  EXPECT_TRUE(service.terminal_platform("A-down"));
  EXPECT_FALSE(service.terminal_platform("A-up"));
  EXPECT_FALSE(service.terminal_platform("C-down"));
}

TEST_F(Service, AnArrivalAtItsDestinationGivesTheNextLegAcrossTheWrap) {
  ats::ServiceDispatcher service(scenario);
  // V1 runs from A-down to A-up: across the wrap. It arrives at step 9000 (90 s).
  service.on_arrival("V1", "A-up", 9000);
  const auto changed = service.dispatch(9100, 9300, orders, notes);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].vehicle_id, "V1");
  EXPECT_EQ(changed[0].destination_station, "B-up");
  EXPECT_EQ(changed[0].revision, 2u);
  EXPECT_EQ(changed[0].issued_step, 9100u);
  EXPECT_EQ(changed[0].effective_step, 9300u);
  EXPECT_DOUBLE_EQ(changed[0].departure_time_s, 90.0 + 30.0);
  EXPECT_EQ(order("V1").destination_station, "B-up");
  // Dispatched once: the same arrival is not seen again.
  EXPECT_TRUE(service.dispatch(9200, 9400, orders, notes).empty());
}

TEST_F(Service, AnArrivalElsewhereThanItsDestinationChangesNothing) {
  ats::ServiceDispatcher service(scenario);
  service.on_arrival("V2", "B-up", 100);
  EXPECT_TRUE(service.dispatch(200, 400, orders, notes).empty());
  EXPECT_EQ(order("V2").destination_station, "A-up");
}

TEST_F(Service, AFormationIsDispatchedThroughItsLeader) {
  ats::ServiceDispatcher service(scenario);
  service.on_arrival("V5", "A-down", 100); // a follower's arrival does not dispatch
  EXPECT_TRUE(service.dispatch(200, 400, orders, notes).empty());
  service.on_arrival("V4", "A-down", 6000);
  const auto changed = service.dispatch(6100, 6300, orders, notes);
  ASSERT_EQ(changed.size(), 2u);
  for (const auto &o : changed) {
    EXPECT_EQ(o.destination_station, "A-up") << o.vehicle_id;
    EXPECT_DOUBLE_EQ(o.departure_time_s, 60.0 + 30.0) << o.vehicle_id;
    EXPECT_EQ(o.formation_id, "F1") << o.vehicle_id;
  }
  EXPECT_EQ(order("V5").position_in_formation, 1);
  EXPECT_EQ(order("V5").vehicle_ahead_id, "V4");
}

TEST_F(Service, AfterTheServiceEndTheUnitRunsToTheNextTerminalPlatformAndStands) {
  ats::ServiceDispatcher service(scenario);
  // V3 (service until 200 s) arrives at B-down at 210 s: on to A-down, not beyond.
  service.on_arrival("V3", "B-down", 21000);
  auto changed = service.dispatch(21100, 21300, orders, notes);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].destination_station, "A-down");
  service.on_arrival("V3", "A-down", 30000);
  changed = service.dispatch(30100, 30300, orders, notes);
  EXPECT_TRUE(changed.empty());
  EXPECT_EQ(order("V3").destination_station, "A-down");
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.back().find("service ended"), std::string::npos) << notes.back();
}

TEST_F(Service, TheAtsDispatchesOnItsCycleAfterTheDescriberSawTheArrival) {
  ats::AtsCore core(scenario);
  const std::uint32_t cycle = scenario.ats_cycle_steps();
  const std::uint32_t grid = core.grid_steps();
  std::vector<ats::FleetVehicle> fleet;
  for (const auto &v : scenario.vehicles) {
    fleet.push_back({v.id, "MAIN", v.initial_position_m, 0.0, v.params.length_m});
  }
  const auto run_to = [&](std::uint32_t from, std::uint32_t to, double v3_front_m,
                          double v3_speed_mps) {
    std::vector<ats::OperationOrder> issued;
    for (std::uint32_t k = from; k <= to; k += grid) {
      fleet[2].front_m = v3_front_m;
      fleet[2].speed_mps = v3_speed_mps;
      const auto out = core.step(k, fleet, {}, {});
      issued.insert(issued.end(), out.orders.begin(), out.orders.end());
    }
    return issued;
  };
  // V3 moving towards B-down, then standing at it.
  EXPECT_TRUE(run_to(0, 10 * cycle, 4500.0, 15.0).empty());
  const auto issued = run_to(10 * cycle + grid, 12 * cycle, 4880.0, 0.0);
  ASSERT_EQ(issued.size(), 1u);
  EXPECT_EQ(issued[0].vehicle_id, "V3");
  EXPECT_EQ(issued[0].destination_station, "A-down");
  EXPECT_EQ(issued[0].issued_step % cycle, 0u);
  EXPECT_EQ(issued[0].effective_step, issued[0].issued_step + core.command_lead_steps());
}

} // namespace
