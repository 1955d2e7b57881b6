// The committed scenarios load and carry the values their files say.
#include "ifom/common/line_geometry.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace ifom::config;
using ifom::test::kSource;

Scenario load_repository_scenario(const std::string &name) {
  return load_scenario(kSource / "scenarios" / name);
}

TEST(GoodScenarios, OneVehicleLoadsWithDerivedValues) {
  const Scenario s = load_repository_scenario("one_vehicle.yaml");
  EXPECT_EQ(s.name, "one_vehicle");
  EXPECT_DOUBLE_EQ(s.period_s, 0.01);
  EXPECT_DOUBLE_EQ(s.duration_s, 180.0);
  EXPECT_EQ(s.final_step(), 18000U);
  EXPECT_EQ(s.seed, 1U);
  EXPECT_DOUBLE_EQ(s.environment.gravity_mps2, 9.81);
  ASSERT_EQ(s.vehicles.size(), 1U);
  const ScenarioVehicle &v = s.vehicle("V1");
  EXPECT_DOUBLE_EQ(v.load_kg, 4000.0);
  EXPECT_EQ(v.start_station, "A");
  EXPECT_EQ(v.destination_station, "B");
  EXPECT_DOUBLE_EQ(v.initial_position_m, 200.0); // A's stopping point
  EXPECT_EQ(v.profile, DrivingProfile::speed_curve);
  EXPECT_GT(v.speed_curve.time_s.size(), 100U);
  EXPECT_DOUBLE_EQ(v.params.empty_mass_kg, 16000.0);
  EXPECT_DOUBLE_EQ(v.params.emergency_brake_idle_time_s, 1.0);
  EXPECT_EQ(v.params.multibody.guide_wheels_per_bogie_side, 2);
  EXPECT_EQ(v.params.multibody.stabilizing_wheels_per_bogie_side, 1);
  EXPECT_DOUBLE_EQ(s.controller.safety_margin_m, 2.0);
  EXPECT_EQ(s.controller.max_formation_size, 8);
}

TEST(GoodScenarios, InjectedFaultHasItsStepAndEveryOtherScenarioNone) {
  const Scenario s = load_repository_scenario("fault_vobc_crash.yaml");
  ASSERT_EQ(s.faults.size(), 1U);
  EXPECT_EQ(s.faults[0].process, "vobc.V2");
  EXPECT_EQ(s.faults[0].kind, FaultKind::crash);
  EXPECT_DOUBLE_EQ(s.faults[0].at_s, 30.0);
  EXPECT_EQ(s.faults[0].step, 3000U);
  EXPECT_DOUBLE_EQ(s.vehicle("V2").params.command_deadline_s, 0.5);
  EXPECT_TRUE(load_repository_scenario("fault_vobc_kill.yaml").faults.empty());
  EXPECT_TRUE(load_repository_scenario("three_vehicle_ifom.yaml").faults.empty());
}

TEST(GoodScenarios, UnknownVehicleIdThrowsOutOfRange) {
  const Scenario s = load_repository_scenario("one_vehicle.yaml");
  EXPECT_THROW((void)s.vehicle("V9"), std::out_of_range);
}

TEST(GoodScenarios, ReferenceLineHasItsTracksStationsAndSections) {
  const Scenario s = load_repository_scenario("one_vehicle_ato.yaml");
  const Line &line = s.line;
  EXPECT_EQ(s.vehicles.at(0).profile, DrivingProfile::ato);
  EXPECT_TRUE(s.vehicles.at(0).speed_curve.time_s.empty());
  EXPECT_DOUBLE_EQ(line.length_m, 6500.0);
  EXPECT_NEAR(line.line_speed_limit_mps, 80.0 / 3.6, 1e-12);
  // The running surface: ISO 8608 class A on both wheel lines, isotropic coherence.
  EXPECT_DOUBLE_EQ(line.running_surface.psd_at_n0_m3, 16e-6);
  EXPECT_DOUBLE_EQ(line.running_surface.n_min_cpm, 0.011);
  EXPECT_DOUBLE_EQ(line.running_surface.n_max_cpm, 2.83);
  EXPECT_EQ(line.running_surface.harmonics, 512U);
  EXPECT_DOUBLE_EQ(line.running_surface.wheel_line_spacing_m, 0.46);
  EXPECT_EQ(line.running_surface.coherence, SurfaceCoherence::isotropic);
  ASSERT_EQ(line.stations.size(), 4U);
  EXPECT_DOUBLE_EQ(line.stations[3].stopping_point_m, 5200.0);
  ASSERT_EQ(line.tracks.size(), 3U);
  EXPECT_EQ(line.tracks[0].id, "MAIN");
  EXPECT_EQ(line.tracks[0].kind, TrackKind::main);
  EXPECT_EQ(line.tracks[1].kind, TrackKind::depot);
  EXPECT_EQ(line.tracks[1].via_switch, "S1");
  EXPECT_EQ(line.tracks[2].kind, TrackKind::turnback);
  EXPECT_EQ(line.sections.size(), 19U);
  EXPECT_NEAR(line.gradients[1].slope, -0.025, 1e-15);
  EXPECT_DOUBLE_EQ(line.vertical_curve_radius_m, 3000.0);
  EXPECT_EQ(line.curves[1].direction, -1);
  EXPECT_NEAR(line.speed_limits[2].limit_mps, 50.0 / 3.6, 1e-12);
}

TEST(GoodScenarios, ThreeVehicleSvomHasDifferentLoadsOnSeparateInterstations) {
  const Scenario s = load_repository_scenario("three_vehicle_svom.yaml");
  ASSERT_EQ(s.vehicles.size(), 3U);
  EXPECT_EQ(s.final_step(), 15000U);
  EXPECT_DOUBLE_EQ(s.vehicle("V1").initial_position_m, 200.0);
  EXPECT_DOUBLE_EQ(s.vehicle("V2").initial_position_m, 1800.0);
  EXPECT_DOUBLE_EQ(s.vehicle("V3").initial_position_m, 3500.0);
  EXPECT_LT(s.vehicle("V1").load_kg, s.vehicle("V2").load_kg);
  EXPECT_LT(s.vehicle("V2").load_kg, s.vehicle("V3").load_kg);
  EXPECT_DOUBLE_EQ(s.vehicle("V3").load_kg, s.vehicle("V3").params.max_payload_kg);
}

TEST(GoodScenarios, OneVehicleHasNoFormationAndNoEmergencyStop) {
  const Scenario s = load_repository_scenario("one_vehicle.yaml");
  EXPECT_TRUE(s.formations.empty());
  EXPECT_EQ(s.formation_of("V1"), nullptr);
  EXPECT_FALSE(s.vehicle("V1").emergency_stop_at_s);
}

// Followers take the leader's journey and stand d_stop (5 m) behind the member ahead
// (13.5 m long), wherever the leader is listed; lone vehicles keep their own.
TEST(GoodScenarios, FormationFollowersTakeTheLeadersJourneyBehindTheMemberAhead) {
  const Scenario s =
      load_scenario(std::filesystem::path(IFOM_TEST_DATA_DIR) / "scenario_formation_good.yaml");
  ASSERT_EQ(s.formations.size(), 2U);
  EXPECT_EQ(s.formations[0].id, "F1");
  EXPECT_EQ(s.formations[0].members, (std::vector<std::string>{"V1", "V2", "V3"}));
  EXPECT_EQ(s.formation_of("V3"), &s.formations[0]);
  EXPECT_EQ(s.formation_of("V6"), &s.formations[1]);
  EXPECT_EQ(s.formation_of("V4"), nullptr);
  ASSERT_EQ(s.vehicles.size(), 6U);
  EXPECT_EQ(s.vehicles[0].id, "V3") << "file order is kept";
  EXPECT_DOUBLE_EQ(s.vehicle("V1").initial_position_m, 200.0);
  EXPECT_DOUBLE_EQ(s.vehicle("V2").initial_position_m, 181.5);
  EXPECT_DOUBLE_EQ(s.vehicle("V3").initial_position_m, 163.0);
  EXPECT_DOUBLE_EQ(s.vehicle("V4").initial_position_m, 1800.0);
  EXPECT_DOUBLE_EQ(s.vehicle("V6").initial_position_m, 3481.5);
  for (const char *id : {"V2", "V3"}) {
    const ScenarioVehicle &v = s.vehicle(id);
    EXPECT_EQ(v.start_station, "A") << id;
    EXPECT_EQ(v.destination_station, "B") << id;
    EXPECT_DOUBLE_EQ(v.departure_time_s, 0.0) << id;
    EXPECT_EQ(v.profile, DrivingProfile::speed_curve) << id;
    EXPECT_TRUE(v.speed_curve.time_s.empty()) << id << ": a follower has no curve";
    EXPECT_FALSE(v.emergency_stop_at_s) << id;
  }
  EXPECT_FALSE(s.vehicle("V1").speed_curve.time_s.empty());
  EXPECT_DOUBLE_EQ(s.vehicle("V3").load_kg, 8000.0);
  EXPECT_EQ(s.vehicle("V6").destination_station, "D");
  EXPECT_DOUBLE_EQ(s.vehicle("V6").departure_time_s, 10.0);
  ASSERT_TRUE(s.vehicle("V1").emergency_stop_at_s);
  EXPECT_DOUBLE_EQ(*s.vehicle("V1").emergency_stop_at_s, 40.0);
}

TEST(GoodScenarios, FormationScenariosHaveTheirFormations) {
  const Scenario three = load_repository_scenario("three_vehicle_ifom.yaml");
  ASSERT_EQ(three.formations.size(), 1U);
  EXPECT_EQ(three.formations[0].members, (std::vector<std::string>{"V1", "V2", "V3"}));
  EXPECT_EQ(three.vehicle("V3").profile, DrivingProfile::speed_curve);
  EXPECT_DOUBLE_EQ(three.vehicle("V3").initial_position_m, 163.0);
  EXPECT_LT(three.vehicle("V1").load_kg, three.vehicle("V2").load_kg);
  EXPECT_LT(three.vehicle("V2").load_kg, three.vehicle("V3").load_kg);

  const Scenario emergency = load_repository_scenario("formation_leader_emergency.yaml");
  ASSERT_TRUE(emergency.vehicle("V1").emergency_stop_at_s);
  EXPECT_FALSE(emergency.vehicle("V2").emergency_stop_at_s);
  EXPECT_EQ(emergency.vehicle("V3").profile, DrivingProfile::ato);

  const Scenario eight = load_repository_scenario("eight_vehicle_ifom.yaml");
  ASSERT_EQ(eight.formations.size(), 1U);
  EXPECT_EQ(static_cast<int>(eight.formations[0].members.size()),
            eight.controller.max_formation_size);
  const ScenarioVehicle &rear = eight.vehicle("V8");
  EXPECT_EQ(rear.destination_station, "C");
  EXPECT_DOUBLE_EQ(rear.initial_position_m - rear.params.length_m, 1800.0 - 8 * 13.5 - 7 * 5.0);
}

// A vehicle entry's own controller file replaces the scenario's for that vehicle only;
// a follower stands its own controller's d_stop behind the member ahead.
TEST(GoodScenarios, AVehicleMayNameItsOwnController) {
  const Scenario s = load_repository_scenario("three_vehicle_ifom_cacc.yaml");
  EXPECT_FALSE(s.vehicle("V1").controller);
  ASSERT_TRUE(s.vehicle("V2").controller);
  ASSERT_TRUE(s.vehicle("V3").controller);
  EXPECT_EQ(s.controller.follower_law, FollowerLaw::ifom_apf);
  EXPECT_EQ(s.controller_of(s.vehicle("V1")).follower_law, FollowerLaw::ifom_apf);
  const ControllerParams &v3 = s.controller_of(s.vehicle("V3"));
  EXPECT_EQ(v3.follower_law, FollowerLaw::ploeg_cacc);
  EXPECT_DOUBLE_EQ(v3.time_gap_s, 0.7);
  ASSERT_TRUE(v3.cacc_kp_per_s2 && v3.cacc_kd_per_s && v3.cacc_actuator_lag_s);
  EXPECT_DOUBLE_EQ(*v3.cacc_kd_per_s, 0.7);
  EXPECT_NE(v3.source_file.find("vobc_ploeg_cacc.yaml"), std::string::npos);
  const ScenarioVehicle &v1 = s.vehicle("V1");
  const ScenarioVehicle &v2 = s.vehicle("V2");
  EXPECT_DOUBLE_EQ(v2.initial_position_m,
                   v1.initial_position_m - v1.params.length_m - v3.standstill_distance_m);
  EXPECT_DOUBLE_EQ(s.stop_offset_m("V3"), 2 * v1.params.length_m + 2 * v3.standstill_distance_m);
  const Scenario reference = load_repository_scenario("three_vehicle_ifom.yaml");
  EXPECT_FALSE(reference.vehicle("V2").controller);
  EXPECT_DOUBLE_EQ(reference.stop_offset_m("V3"), s.stop_offset_m("V3"));
}

// The leader's curve must run 3-8 % beyond B (the VOBC's station braking curve cuts
// it) and respect every speed limit over the whole vehicle length.
TEST(GoodScenarios, LeaderSpeedCurveOvershootsBAndRespectsEveryLimit) {
  const Scenario s = load_repository_scenario("one_vehicle.yaml");
  const ScenarioVehicle &v = s.vehicle("V1");
  const ifom::LineGeometry geometry(s.line);
  const SpeedCurve &c = v.speed_curve;
  double front_m = v.initial_position_m;
  for (std::size_t i = 1; i < c.time_s.size(); ++i) {
    front_m += 0.5 * (c.speed_mps[i - 1] + c.speed_mps[i]) * (c.time_s[i] - c.time_s[i - 1]);
    const double limit = geometry.speed_limit_over(front_m - v.params.length_m, front_m);
    EXPECT_LT(c.speed_mps[i], limit - 0.3) << "at t = " << c.time_s[i] << " s";
  }
  const double a_to_b_m = geometry.station("B")->stopping_point_m - v.initial_position_m;
  const double distance_m = front_m - v.initial_position_m;
  EXPECT_GT(distance_m, 1.03 * a_to_b_m);
  EXPECT_LT(distance_m, 1.08 * a_to_b_m);
  EXPECT_DOUBLE_EQ(c.speed_mps.front(), 0.0);
  EXPECT_DOUBLE_EQ(c.speed_mps.back(), 0.0);
}

} // namespace
