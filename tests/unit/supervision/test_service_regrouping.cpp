// Unit tier: carrying out capacity decisions in a service plan's day
// (ats/core service_regrouping.hpp) on scenarios/morning_peak_slice.yaml (two units in
// service, V6 and V7 parked on DEPOT-U beside the up track, V8 on DEPOT-D): where a unit
// may leave service, which depot vehicles enter service, which units leave (never the
// last), and the dispatch of a unit that leaves (every passenger off, to its stabling
// point, marked to park, out of service).
#include "ifom/ats/service_regrouping.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace ifom;
using ifom::test::kSource;

class ServiceRegrouping : public testing::Test {
protected:
  ServiceRegrouping()
      : scenario(config::load_scenario(kSource / "scenarios/morning_peak_slice.yaml")),
        orders(ats::initial_orders(scenario)), service(scenario) {
    for (const auto &v : scenario.vehicles) {
      views[v.id] = {v.initial_position_m, 0.0, v.params.length_m, v.initial_track_id};
    }
  }
  config::Scenario scenario;
  std::vector<ats::OperationOrder> orders;
  ats::ServiceDispatcher service;
  std::map<std::string, ats::VehicleView> views;
};

TEST_F(ServiceRegrouping, UnitsLeaveServiceAtTerminalAndDepotSidePlatforms) {
  const std::set<std::string> expected{"B-up", "D-up", "C-down", "A-down"};
  for (const auto &station : scenario.line.stations) {
    EXPECT_EQ(ats::withdrawal_platform(scenario.line, service, station.id),
              expected.count(station.id) != 0)
        << station.id;
  }
  // From A-up (200 m) the next is B-up (1000 m); from just before B-up too; standing at
  // B-up (within the capture distance) the next one, D-up (2600 m).
  EXPECT_DOUBLE_EQ(*ats::distance_to_withdrawal_platform_m(scenario.line, service, 200.0), 800.0);
  EXPECT_DOUBLE_EQ(*ats::distance_to_withdrawal_platform_m(scenario.line, service, 990.0), 10.0);
  EXPECT_DOUBLE_EQ(*ats::distance_to_withdrawal_platform_m(scenario.line, service, 999.0), 1601.0);
}

TEST_F(ServiceRegrouping, DepotVehiclesThatExitTheDecisionsWayEnterFirst) {
  EXPECT_EQ(ats::depot_vehicles_to_add(scenario, orders, views, ats::Direction::up, 1),
            (std::vector<std::string>{"V6"}));
  EXPECT_EQ(ats::depot_vehicles_to_add(scenario, orders, views, ats::Direction::up, 5),
            (std::vector<std::string>{"V6", "V7", "V8"}));
  EXPECT_EQ(ats::depot_vehicles_to_add(scenario, orders, views, ats::Direction::down, 2),
            (std::vector<std::string>{"V8", "V6"}));
  // Vehicles in service are not candidates.
  for (auto &o : orders) {
    if (o.vehicle_id == "V8") {
      o.mode = ats::Mode::svom;
    }
  }
  EXPECT_EQ(ats::depot_vehicles_to_add(scenario, orders, views, ats::Direction::down, 1),
            (std::vector<std::string>{"V6"}));
}

TEST_F(ServiceRegrouping, OnOneDepotTrackTheVehicleNearestItsExitEntersFirst) {
  // V6 parked behind V7 (at U3, 1380 m, V7 at U2, 1420 m): V7 leaves first, whatever the ids.
  views["V6"].front_m = 1380.0;
  EXPECT_EQ(ats::depot_vehicles_to_add(scenario, orders, views, ats::Direction::up, 2),
            (std::vector<std::string>{"V7", "V6"}));
}

TEST_F(ServiceRegrouping, TheNearestUnitLeavesButNeverTheLastOne) {
  // V1 runs up (to B-up), V4 down (to D-down, from D-up through the loop).
  EXPECT_EQ(ats::units_to_withdraw(scenario, service, orders, views, ats::Direction::down, 3, {}),
            (std::vector<std::string>{"V4"})); // at most one of two: the last stays
  EXPECT_EQ(ats::units_to_withdraw(scenario, service, orders, views, ats::Direction::up, 1, {}),
            (std::vector<std::string>{"V1"}));
  // With V4 already leaving, V1 is the last unit staying.
  EXPECT_TRUE(
      ats::units_to_withdraw(scenario, service, orders, views, ats::Direction::up, 1, {"V4"})
          .empty());
  // A depot vehicle that entered service counts as staying.
  service.enter_service("V6", 10000.0);
  for (auto &o : orders) {
    if (o.vehicle_id == "V6") {
      o.mode = ats::Mode::svom;
      o.destination_station = "C-up";
    }
  }
  // One of the two staying may leave: V1, 800 m from B-up, before V6, 1140 m from D-up.
  EXPECT_EQ(ats::units_to_withdraw(scenario, service, orders, views, ats::Direction::up, 2, {"V4"}),
            (std::vector<std::string>{"V1"}));
}

TEST_F(ServiceRegrouping, AUnitLeavingRunsToItsStablingPointAndLeavesService) {
  ASSERT_TRUE(service.in_service("V4"));
  service.on_arrival("V4", "D-down", 9000);
  std::vector<std::string> notes;
  const auto leaving = [](const std::string &, double, const std::vector<std::string> &) {
    return ats::StopOutcome{25.0, {{"V4", 0.0}}, "D2"};
  };
  const auto changed = service.dispatch(9100, 9300, orders, notes, leaving);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].destination_station, "D2");
  EXPECT_DOUBLE_EQ(changed[0].departure_time_s, 90.0 + 25.0);
  EXPECT_TRUE(changed[0].park_when_stopped);
  EXPECT_DOUBLE_EQ(*changed[0].load_kg, 0.0);
  EXPECT_FALSE(service.in_service("V4"));
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("leaves service"), std::string::npos) << notes[0];
  // Its later arrivals are not dispatched.
  service.on_arrival("V4", "D2", 12000);
  EXPECT_TRUE(service.dispatch(12100, 12300, orders, notes, leaving).empty());
}

} // namespace
