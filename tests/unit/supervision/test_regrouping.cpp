// How the ATS carries out its decisions: who joins which formation, who leaves, the
// orders that say so, parking.
#include "ifom/ats/regrouping.hpp"
#include "ifom/common/scenario_loader.hpp"

#include <gtest/gtest.h>

namespace ifom::ats {
namespace {

// The reference line with F1 = V1, V2 at A, P1 and P2 parked behind.
config::Scenario formation_v1_v2_scenario() {
  config::Scenario s = config::load_scenario(IFOM_SOURCE_DIR "/scenarios/three_vehicle_ifom.yaml");
  s.vehicles.resize(2);
  s.formations.front().members = {"V1", "V2"};
  for (const char *id : {"P1", "P2"}) {
    config::ScenarioVehicle p = s.vehicles[1];
    p.id = id;
    p.parked = true;
    p.initial_position_m = std::string(id) == "P1" ? 150.0 : 120.0;
    s.vehicles.push_back(p);
  }
  return s;
}

std::map<std::string, VehicleView> at_rest(const config::Scenario &s) {
  std::map<std::string, VehicleView> views;
  for (const auto &v : s.vehicles) {
    views[v.id] = {v.initial_position_m, 0.0, v.params.length_m, {}};
  }
  return views;
}

const OperationOrder &order_of(const std::vector<OperationOrder> &orders, const std::string &id) {
  for (const auto &o : orders) {
    if (o.vehicle_id == id) {
      return o;
    }
  }
  throw std::out_of_range(id);
}

TEST(Regrouping, ParkedVehiclesStartInactive) {
  const auto s = formation_v1_v2_scenario();
  const auto orders = initial_orders(s);
  EXPECT_EQ(order_of(orders, "P1").mode, Mode::inactive);
  EXPECT_EQ(order_of(orders, "V2").mode, Mode::ifom);
}

TEST(Regrouping, TheNearestParkedVehicleJoinsAsTheNewRear) {
  const auto s = formation_v1_v2_scenario();
  auto orders = initial_orders(s);
  const Regrouper regrouper(s, 0.7, 20.0);
  const auto r = regrouper.regroup(+1, orders, at_rest(s), 1000, 1200);
  EXPECT_EQ(r.done, 1);
  const OperationOrder &p1 = order_of(orders, "P1");
  EXPECT_EQ(p1.mode, Mode::ifom);
  EXPECT_EQ(p1.formation_id, "F1");
  EXPECT_EQ(p1.position_in_formation, 2);
  EXPECT_EQ(p1.formation_size, 3);
  EXPECT_EQ(p1.vehicle_ahead_id, "V2");
  EXPECT_EQ(p1.destination_station, "B");
  EXPECT_EQ(p1.revision, 2u);
  EXPECT_EQ(p1.issued_step, 1000u);
  EXPECT_EQ(p1.effective_step, 1200u);
  EXPECT_EQ(order_of(orders, "V1").formation_rear_id, "P1");
  EXPECT_EQ(order_of(orders, "V1").formation_size, 3);
  EXPECT_EQ(order_of(orders, "V2").formation_size, 3);
  EXPECT_EQ(order_of(orders, "P2").mode, Mode::inactive);
  EXPECT_EQ(r.changed.size(), 3u); // V1, V2, P1; P2 unchanged
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("P1 joins F1 behind V2"), std::string::npos) << r.notes[0];
}

TEST(Regrouping, AddingMoreThanAreParkedAddsWhatThereIsAndSaysSo) {
  const auto s = formation_v1_v2_scenario();
  auto orders = initial_orders(s);
  const auto r = Regrouper(s, 0.7, 20.0).regroup(+3, orders, at_rest(s), 0, 100);
  EXPECT_EQ(r.done, 2);
  EXPECT_EQ(order_of(orders, "P2").vehicle_ahead_id, "P1");
  EXPECT_EQ(order_of(orders, "V1").formation_rear_id, "P2");
  EXPECT_NE(r.notes.back().find("not added"), std::string::npos);
}

TEST(Regrouping, ARearMemberLeavesRunsAloneAndParksWhenItStands) {
  const auto s = formation_v1_v2_scenario();
  auto orders = initial_orders(s);
  auto views = at_rest(s);
  for (auto &[id, v] : views) {
    v.speed_mps = 15.0;
    v.front_m += 500.0; // between A (200 m) and B (1800 m)
  }
  const Regrouper regrouper(s, 0.7, 20.0);
  const auto r = regrouper.regroup(-1, orders, views, 5000, 5200);
  EXPECT_EQ(r.done, -1);
  const OperationOrder &v2 = order_of(orders, "V2");
  EXPECT_EQ(v2.mode, Mode::svom);
  EXPECT_EQ(v2.vehicle_ahead_id, "V1"); // keeps single-vehicle spacing to it
  EXPECT_EQ(v2.destination_station, "B");
  EXPECT_TRUE(v2.park_when_stopped);
  // The leader is alone now: SVOM, its journey unchanged.
  const OperationOrder &v1 = order_of(orders, "V1");
  EXPECT_EQ(v1.mode, Mode::svom);
  EXPECT_TRUE(v1.formation_rear_id.empty());
  EXPECT_EQ(v1.profile, config::DrivingProfile::speed_curve);
  // Still moving: not parked; standing: parked.
  EXPECT_TRUE(regrouper.park(orders, views, 5300, 5500).changed.empty());
  views["V2"].speed_mps = 0.0;
  const auto parked = regrouper.park(orders, views, 5400, 5600);
  ASSERT_EQ(parked.changed.size(), 1u);
  EXPECT_EQ(order_of(orders, "V2").mode, Mode::inactive);
  EXPECT_FALSE(order_of(orders, "V2").park_when_stopped);
  EXPECT_EQ(order_of(orders, "V2").revision, 3u);
  EXPECT_TRUE(order_of(orders, "V2").vehicle_ahead_id.empty());
}

TEST(Regrouping, ALeaverNeedsAStationItCanStopAt) {
  auto s = formation_v1_v2_scenario();
  auto orders = initial_orders(s);
  auto views = at_rest(s);
  views["V2"] = {5190.0, 20.0, 13.5, {}}; // D is at 5200 m and the last station
  views["V1"] = {5210.0, 20.0, 13.5, {}};
  const auto r = Regrouper(s, 0.7, 20.0).regroup(-1, orders, views, 0, 100);
  EXPECT_EQ(r.done, 0);
  EXPECT_NE(r.notes.front().find("no station ahead"), std::string::npos);
  EXPECT_EQ(order_of(orders, "V2").mode, Mode::ifom);
}

} // namespace
// The morning peak's jam (issue 15): at one stop V3 at D-up (2600 m, the up track) was
// given D4 and V4 at C-down (4080 m, the down track, 120 m before the junction into
// DEPOT-D at 4200 m) the nearer D5; V4 got there first and parked at D5, in V3's way.
// Ordered, the one ahead takes the point furthest in; a vehicle on the depot track already
// is ahead of both; each order that changes is issued again.
TEST(Regrouping, VehiclesHeadingForOneDepotTrackTakeItsPointsInTheOrderTheyArrive) {
  const config::Scenario s = config::load_scenario(IFOM_SOURCE_DIR "/scenarios/morning_peak.yaml");
  std::vector<OperationOrder> orders = initial_orders(s);
  std::map<std::string, VehicleView> views = at_rest(s);
  const auto heading = [&](const std::string &id, const std::string &point, double front_m,
                           const std::string &track) {
    for (auto &o : orders) {
      if (o.vehicle_id == id) {
        o.destination_station = point;
        o.park_when_stopped = true;
      }
    }
    views[id] = {front_m, 10.0, 13.5, track};
  };
  heading("V3", "D4", 2600.0, "");
  heading("V4", "D5", 4080.0, "");
  const Regrouper regrouper(s, 0.7, 20.0);
  const std::uint32_t revision = order_of(orders, "V3").revision;
  auto r = regrouper.order_stabling(orders, views, 7500, 7600);
  EXPECT_EQ(order_of(orders, "V4").destination_station, "D4");
  EXPECT_EQ(order_of(orders, "V3").destination_station, "D5");
  ASSERT_EQ(r.changed.size(), 2u);
  for (const auto &o : r.changed) {
    EXPECT_EQ(o.revision, revision + 1) << o.vehicle_id;
    EXPECT_EQ(o.effective_step, 7600u) << o.vehicle_id;
  }
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_NE(r.notes.front().find("the one ahead takes the point furthest in"), std::string::npos)
      << r.notes.front();
  // In order now: nothing changes; nor while V4 crosses the junction (its front 10 m past
  // the entry, still on the main track) and V3 runs round the loop.
  EXPECT_TRUE(regrouper.order_stabling(orders, views, 7501, 7601).changed.empty());
  views["V4"].front_m = 4210.0;
  views["V3"].front_m = 2900.0;
  EXPECT_TRUE(regrouper.order_stabling(orders, views, 7501, 7601).changed.empty());
  // V2 on DEPOT-D already (4300 m), heading for the nearest of the three: it is ahead of
  // both, so it takes the one furthest in.
  heading("V2", "D6", 4300.0, "DEPOT-D");
  r = regrouper.order_stabling(orders, views, 7502, 7602);
  EXPECT_EQ(order_of(orders, "V2").destination_station, "D4");
  EXPECT_EQ(order_of(orders, "V4").destination_station, "D5");
  EXPECT_EQ(order_of(orders, "V3").destination_station, "D6");
  EXPECT_EQ(r.changed.size(), 3u);
}

} // namespace ifom::ats
