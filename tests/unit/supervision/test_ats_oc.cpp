// Unit tier: the ATS and OC cores, with hand-built lines.
#include "ifom/ats/supervision.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/oc/occupancy.hpp"
#include "ifom/oc/startup.hpp"

#include <gtest/gtest.h>

namespace {

ifom::config::Line two_station_line() {
  ifom::config::Line line;
  line.id = "test";
  line.main_track_id = "MAIN";
  line.length_m = 2000.0;
  line.line_speed_limit_mps = 20.0;
  line.stations = {{"A", "Alpha", 100.0, 40.0, 30.0}, {"B", "Beta", 1500.0, 40.0, 30.0}};
  line.sections = {
      {"S1", "MAIN", 0.0, 500.0}, {"S2", "MAIN", 500.0, 1000.0}, {"S3", "MAIN", 1000.0, 2000.0}};
  ifom::config::Switch s1;
  s1.id = "W1";
  s1.position_m = 600.0;
  s1.length_m = 30.0;
  s1.reverse_track = "DEPOT";
  line.switches = {s1};
  return line;
}

TEST(AtsInitialOrders, WithoutFormationsEveryVehicleGoesSvomToItsDestination) {
  ifom::config::Scenario scenario;
  scenario.controller.standstill_distance_m = 5.0;
  scenario.controller.time_gap_s = 0.25;
  ifom::config::ScenarioVehicle v1;
  v1.id = "V1";
  v1.destination_station = "B";
  v1.departure_time_s = 12.0;
  v1.profile = ifom::config::DrivingProfile::speed_curve;
  ifom::config::ScenarioVehicle v2 = v1;
  v2.id = "V2";
  v2.profile = ifom::config::DrivingProfile::ato;
  scenario.vehicles = {v1, v2};
  const auto orders = ifom::ats::initial_orders(scenario);
  ASSERT_EQ(orders.size(), 2u);
  EXPECT_EQ(orders[0].vehicle_id, "V1");
  EXPECT_EQ(orders[0].mode, ifom::ats::Mode::svom);
  EXPECT_EQ(orders[0].profile, ifom::config::DrivingProfile::speed_curve);
  EXPECT_EQ(orders[0].destination_station, "B");
  EXPECT_DOUBLE_EQ(orders[0].departure_time_s, 12.0);
  EXPECT_EQ(orders[0].formation_size, 1);
  EXPECT_TRUE(orders[0].vehicle_ahead_id.empty());
  EXPECT_DOUBLE_EQ(orders[0].standstill_distance_m, 5.0);
  EXPECT_EQ(orders[1].profile, ifom::config::DrivingProfile::ato);
}

// F1 = V3, V1, V2 (listed in another order than the vehicles); V4 runs alone.
TEST(AtsInitialOrders, FormationMembersGoIfomWithTheirPlaceAndTheLeadersJourney) {
  ifom::config::Scenario scenario;
  scenario.controller.standstill_distance_m = 5.0;
  scenario.controller.time_gap_s = 0.25;
  ifom::config::ScenarioVehicle leader;
  leader.id = "V3";
  leader.destination_station = "B";
  leader.departure_time_s = 4.0;
  leader.profile = ifom::config::DrivingProfile::speed_curve;
  ifom::config::ScenarioVehicle v1; // the followers' own journey fields are not used
  v1.id = "V1";
  ifom::config::ScenarioVehicle v2;
  v2.id = "V2";
  ifom::config::ScenarioVehicle alone;
  alone.id = "V4";
  alone.destination_station = "C";
  alone.profile = ifom::config::DrivingProfile::ato;
  scenario.vehicles = {v1, v2, leader, alone};
  scenario.formations = {{"F1", {"V3", "V1", "V2"}}};
  const auto orders = ifom::ats::initial_orders(scenario);
  ASSERT_EQ(orders.size(), 4u);
  const auto &lead = orders[2];
  EXPECT_EQ(lead.vehicle_id, "V3");
  EXPECT_EQ(lead.mode, ifom::ats::Mode::ifom);
  EXPECT_EQ(lead.formation_id, "F1");
  EXPECT_EQ(lead.position_in_formation, 0);
  EXPECT_EQ(lead.formation_size, 3);
  EXPECT_TRUE(lead.vehicle_ahead_id.empty());
  EXPECT_EQ(lead.formation_rear_id, "V2");
  const auto &middle = orders[0];
  EXPECT_EQ(middle.vehicle_id, "V1");
  EXPECT_EQ(middle.mode, ifom::ats::Mode::ifom);
  EXPECT_EQ(middle.position_in_formation, 1);
  EXPECT_EQ(middle.formation_size, 3);
  EXPECT_EQ(middle.vehicle_ahead_id, "V3");
  EXPECT_TRUE(middle.formation_rear_id.empty());
  const auto &rear = orders[1];
  EXPECT_EQ(rear.position_in_formation, 2);
  EXPECT_EQ(rear.vehicle_ahead_id, "V1");
  EXPECT_TRUE(rear.formation_rear_id.empty());
  for (const auto &member : {lead, middle, rear}) {
    EXPECT_EQ(member.profile, ifom::config::DrivingProfile::speed_curve) << member.vehicle_id;
    EXPECT_EQ(member.destination_station, "B") << member.vehicle_id;
    EXPECT_DOUBLE_EQ(member.departure_time_s, 4.0) << member.vehicle_id;
    EXPECT_DOUBLE_EQ(member.standstill_distance_m, 5.0) << member.vehicle_id;
    EXPECT_DOUBLE_EQ(member.time_gap_s, 0.25) << member.vehicle_id;
  }
  const auto &single = orders[3];
  EXPECT_EQ(single.mode, ifom::ats::Mode::svom);
  EXPECT_TRUE(single.formation_id.empty());
  EXPECT_EQ(single.formation_size, 1);
  EXPECT_TRUE(single.vehicle_ahead_id.empty());
  EXPECT_TRUE(single.formation_rear_id.empty());
  EXPECT_EQ(single.profile, ifom::config::DrivingProfile::ato);
  EXPECT_EQ(single.destination_station, "C");
}

TEST(AtsTrainDescriber, ReportsDepartureAndArrivalWithTheStoppingError) {
  ifom::ats::TrainDescriber describer(two_station_line());
  EXPECT_TRUE(describer.update("V1", 0, 100.0, 0.0).empty()); // standing at A
  const auto departed = describer.update("V1", 1, 100.1, 0.5);
  ASSERT_EQ(departed.size(), 1u);
  EXPECT_EQ(departed[0].kind, ifom::ats::DescriberEvent::Kind::departure);
  EXPECT_EQ(departed[0].station_id, "A");
  EXPECT_TRUE(describer.update("V1", 2, 800.0, 15.0).empty());
  EXPECT_TRUE(describer.update("V1", 3, 900.0, 0.0).empty()) << "a stop between stations";
  describer.update("V1", 4, 901.0, 2.0);
  const auto arrived = describer.update("V1", 5, 1499.8, 0.0);
  ASSERT_EQ(arrived.size(), 1u);
  EXPECT_EQ(arrived[0].kind, ifom::ats::DescriberEvent::Kind::arrival);
  EXPECT_EQ(arrived[0].station_id, "B");
  EXPECT_NEAR(arrived[0].stopping_error_m, -0.2, 1e-9);
  EXPECT_EQ(arrived[0].step, 5u);
}

TEST(OcOccupancy, SectionsAndSwitchesFollowTheVehicleExtents) {
  ifom::oc::Occupancy occupancy(two_station_line());
  const auto first = occupancy.update({{"V1", "MAIN", 86.0, 100.0}});
  ASSERT_EQ(first.sections.size(), 3u) << "everything is reported on the first update";
  EXPECT_TRUE(first.sections[0].occupied);
  EXPECT_FALSE(first.sections[1].occupied);
  ASSERT_EQ(first.switches.size(), 1u);
  EXPECT_FALSE(first.switches[0].occupied);

  EXPECT_TRUE(occupancy.update({{"V1", "MAIN", 90.0, 104.0}}).sections.empty()) << "no change";

  // Straddling the S1/S2 boundary: both occupied; only S2 changed.
  const auto across = occupancy.update({{"V1", "MAIN", 493.0, 507.0}});
  ASSERT_EQ(across.sections.size(), 1u);
  EXPECT_EQ(across.sections[0].section_id, "S2");
  EXPECT_TRUE(occupancy.sections()[0].occupied);
  EXPECT_TRUE(occupancy.sections()[1].occupied);

  // On the switch (600..630 m) with a second vehicle behind in S1.
  const auto on_switch =
      occupancy.update({{"V1", "MAIN", 605.0, 619.0}, {"V2", "MAIN", 10.0, 24.0}});
  ASSERT_EQ(on_switch.switches.size(), 1u);
  EXPECT_TRUE(on_switch.switches[0].occupied);
  EXPECT_EQ(occupancy.sections()[0].vehicles, std::vector<std::string>{"V2"});
  EXPECT_EQ(occupancy.sections()[1].vehicles, std::vector<std::string>{"V1"});

  // A vehicle on another track does not occupy main-track sections or the switch.
  const auto elsewhere = occupancy.update({{"V1", "DEPOT", 605.0, 619.0}});
  EXPECT_FALSE(occupancy.switches()[0].occupied);
  EXPECT_FALSE(occupancy.sections()[0].occupied);
  EXPECT_FALSE(occupancy.sections()[1].occupied);
  EXPECT_EQ(elsewhere.switches.size(), 1u);
}

TEST(OcStartup, MoreVehiclesThanARadarNeighbourSetHoldsIsAConfigurationError) {
  ifom::config::Scenario scenario;
  scenario.source_file = "fleet.yaml";
  scenario.vehicles.resize(ifom::oc::kMaxRadarNeighbours + 1);
  EXPECT_NO_THROW(ifom::oc::check_startup(scenario));
  scenario.vehicles.resize(ifom::oc::kMaxRadarNeighbours + 2);
  try {
    ifom::oc::check_startup(scenario);
    FAIL() << "130 vehicles accepted";
  } catch (const ifom::config::ConfigError &e) {
    EXPECT_EQ(e.file(), "fleet.yaml");
    EXPECT_EQ(e.field(), "vehicles");
  }
}

} // namespace
