// Joining, splitting, single-vehicle spacing and the movement authority in closed loops
// of point-mass vehicles (fleet_loop.hpp) on a flat straight line, in simulated time,
// with the operation commands changing during the run as the ATS would send them.
//
// For every manoeuvre, at every step: Eq. 10 (D_v > D_vmin, the shared formula) for every
// vehicle and the one ahead of it; no emergency brake, no protection brake; the vehicles'
// accelerations within Eq. 26 (1.0 m/s^2); the demand's jerk within the controller's
// 0.6 m/s^3 (data/controllers/vobc_default.yaml); the vehicles' jerk after the report's
// filter (a 0.1 s centred moving average, then differences) within 0.6 m/s^3 plus the
// tolerance of test_closed_loop.cpp.
#include "ifom/vobc/vobc.hpp"

#include "fleet_loop.hpp"
#include "vobc_test_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace ifom::vobc {
namespace {

using test::CarSpec;
using test::Fleet;
using test::FleetRun;
using test::Order;

constexpr double kControllerJerk_mps3 = 0.6;
constexpr double kDemandJerkTolerance_mps3 = 1e-9;
using test::kStopTolerance_m;
using test::kVehicleJerkTolerance_mps3;
constexpr double kStation1_m = 400.0;
constexpr double kFormationStep_m = 17.0; // vehicle length 12 m + d_stop 5 m

config::ControllerParams controller() {
  config::ControllerParams c = test::make_controller();
  c.max_jerk_mps3 = kControllerJerk_mps3;
  return c;
}

// 0 -> 15 m/s at 0.5 m/s^2, 15 m/s, -0.5 m/s^2 to rest after 5190 m.
config::SpeedCurve cruise_15() {
  config::SpeedCurve curve;
  curve.source_file = "test";
  curve.time_s = {0.0, 30.0, 346.0, 376.0};
  curve.speed_mps = {0.0, 15.0, 15.0, 0.0};
  return curve;
}

OperationCommand single(std::uint32_t revision, double effective_s, const std::string &ahead,
                        config::DrivingProfile profile, const std::string &destination,
                        double departure_s) {
  OperationCommand c;
  c.revision = revision;
  c.effective_time_s = effective_s;
  c.mode = OperationMode::svom;
  c.profile = profile;
  c.destination_station = destination;
  c.departure_time_s = departure_s;
  c.vehicle_ahead_id = ahead;
  return c;
}

OperationCommand member(std::uint32_t revision, double effective_s, int position, int size,
                        const std::string &ahead, const std::string &rear,
                        config::DrivingProfile profile, const std::string &destination,
                        double departure_s) {
  OperationCommand c = single(revision, effective_s, ahead, profile, destination, departure_s);
  c.mode = OperationMode::ifom;
  c.formation_id = "F1";
  c.position_in_formation = static_cast<std::uint8_t>(position);
  c.formation_size = static_cast<std::uint8_t>(size);
  c.formation_rear_id = rear;
  return c;
}

CarSpec car(const std::string &id, double load_kg, double start_m, std::vector<Order> orders) {
  CarSpec spec;
  spec.id = id;
  spec.load_kg = load_kg;
  spec.start_m = start_m;
  spec.curve = cruise_15();
  spec.orders = std::move(orders);
  return spec;
}

// The comfort and safety checks every manoeuvre must pass, for the vehicles named.
void expect_safe_and_comfortable(const FleetRun &run, const std::vector<std::string> &ids) {
  const config::ControllerParams c = controller();
  EXPECT_GT(run.min_margin_m, 0.0) << "Eq. 10 violated at t = " << run.min_margin_time_s;
  for (const std::string &id : ids) {
    const test::CarRecord &r = run.cars.at(id);
    EXPECT_FALSE(r.emergency_brake) << id;
    EXPECT_FALSE(r.protection) << id;
    EXPECT_LE(r.max_acceleration_mps2, c.max_acceleration_mps2) << id;
    EXPECT_LE(r.max_deceleration_mps2, c.max_deceleration_mps2) << id;
    EXPECT_LE(r.max_demand_jerk_mps3, kControllerJerk_mps3 + kDemandJerkTolerance_mps3) << id;
    EXPECT_LE(run.max_filtered_jerk_mps3(id), kControllerJerk_mps3 + kVehicleJerkTolerance_mps3)
        << id;
  }
}

void print(const char *what, const FleetRun &run, const std::vector<std::string> &ids) {
  std::cout << "  " << what << ": min D_v - D_vmin " << run.min_margin_m
            << " m at t = " << run.min_margin_time_s << " s";
  for (const std::string &id : ids) {
    const test::CarRecord &r = run.cars.at(id);
    std::cout << "; " << id << " a [" << -r.max_deceleration_mps2 << ", " << r.max_acceleration_mps2
              << "] m/s^2, demand jerk " << r.max_demand_jerk_mps3 << ", filtered jerk "
              << run.max_filtered_jerk_mps3(id) << " m/s^3";
    if (r.manoeuvre_began_s) {
      std::cout << ", manoeuvre " << *r.manoeuvre_began_s << " - "
                << (r.manoeuvre_ended_s ? std::to_string(*r.manoeuvre_ended_s) : "open")
                << " s, min D_v - D_vmin in it " << r.min_manoeuvre_margin_m << " m";
    }
    if (r.separating_ended_s) {
      std::cout << ", alone from " << *r.separating_ended_s << " s at gap "
                << r.separation_end_gap_m << " m, " << r.separation_end_speed_mps << " m/s";
    }
  }
  std::cout << "\n";
}

// ------------------------------------------------------------------ topology change

TEST(TopologyChange, TheCommandIsAppliedAtItsEffectiveStep) {
  const config::Line line = test::flat_line(3000.0, {kStation1_m, 2500.0});
  Vobc vobc(controller(), test::make_vehicle(), 0.0, line);
  const MeasuredState at_s1{kStation1_m, 0.0, 0.0};
  const OperationCommand first = single(1, 0.0, "", config::DrivingProfile::ato, "S2", 100.0);
  const OperationCommand second =
      member(2, 12.5, 1, 2, "V1", "", config::DrivingProfile::ato, "S2", 100.0);
  vobc.update(test::inputs(0.0, at_s1, first), test::kPeriod_s);
  EXPECT_EQ(vobc.command_status().revision, 1U);
  // Issued at 10 s, effective at 12.5 s: the step before runs on the first command.
  vobc.update(test::inputs(12.49, at_s1, second), test::kPeriod_s);
  EXPECT_EQ(vobc.command_status().revision, 1U);
  EXPECT_FALSE(vobc.following());
  vobc.update(test::inputs(12.5, at_s1, second), test::kPeriod_s);
  EXPECT_EQ(vobc.command_status().revision, 2U);
  EXPECT_TRUE(vobc.following());
}

// ------------------------------------------------------------------ joining

// V1 and V2 run at 15 m/s as a formation; V3, alone 300 m behind V2 at the same speed,
// is told at order_s + 2 s to join as the rear member, gap_m (+- 5 m) behind V2. On
// flat track the formation brakes for S2 from 346 s on and stands there from 376 s.
void join_as_rear_on_the_move(const config::Line &line, double order_s, double gap_m,
                              const char *what) {
  const double v3_start_m = kStation1_m - kFormationStep_m - 12.0 - 300.0;
  const double effective_s = order_s + 2.0;
  const auto sc = config::DrivingProfile::speed_curve;
  std::vector<CarSpec> cars = {
      car("V1", 0.0, kStation1_m,
          {{0.0, member(1, 0.0, 0, 2, "", "V2", sc, "S2", 1.0)},
           {order_s, member(2, effective_s, 0, 3, "", "V3", sc, "S2", 1.0)}}),
      car("V2", 4500.0, kStation1_m - kFormationStep_m,
          {{0.0, member(1, 0.0, 1, 2, "V1", "", sc, "S2", 1.0)},
           {order_s, member(2, effective_s, 1, 3, "V1", "", sc, "S2", 1.0)}}),
      car("V3", 9000.0, v3_start_m,
          {{0.0, single(1, 0.0, "V2", sc, "S2", 1.0)},
           {order_s, member(2, effective_s, 2, 3, "V2", "", sc, "S2", 1.0)}}),
  };
  Fleet fleet(line, controller(), test::make_vehicle(), cars);
  const FleetRun &before = fleet.run_until(effective_s);
  EXPECT_NEAR(fleet.gap_m("V2", "V3"), gap_m, 5.0);
  EXPECT_GT(fleet.state("V3").speed_mps, 11.0); // on the move
  EXPECT_FALSE(before.cars.at("V1").protection);
  EXPECT_FALSE(before.cars.at("V3").manoeuvre_began_s);
  const FleetRun &run = fleet.run_until(600.0);
  print(what, run, {"V1", "V2", "V3"});
  expect_safe_and_comfortable(run, {"V1", "V2", "V3"});
  const test::CarRecord &v3 = run.cars.at("V3");
  ASSERT_TRUE(v3.manoeuvre_began_s);
  EXPECT_NEAR(*v3.manoeuvre_began_s, effective_s, 0.5 * test::kPeriod_s);
  ASSERT_TRUE(v3.manoeuvre_ended_s);
  for (const char *id : {"V1", "V2", "V3"}) {
    EXPECT_EQ(run.final_state.at(id).speed_mps, 0.0) << id;
  }
  EXPECT_NEAR(fleet.state("V1").position_m, 5590.0, kStopTolerance_m);
  const double d_stop_m = controller().standstill_distance_m;
  EXPECT_NEAR(fleet.gap_m("V1", "V2"), d_stop_m, 0.5);
  EXPECT_NEAR(fleet.gap_m("V2", "V3"), d_stop_m, 0.5);
}

config::Line join_line() {
  return test::flat_line(6000.0, {kStation1_m, 5590.0});
}

TEST(Joining, AsRearFromFarBehindOnTheMove) {
  // 300 m less the gap V2 has opened to V1 (3.75 m at 15 m/s).
  join_as_rear_on_the_move(join_line(), 38.0, 296.25, "join as rear, 300 m, 15 m/s cruise");
}

// The same join ordered late: the formation brakes for its station and stops while V3
// is still closing in.
TEST(Joining, AsRearFromFarBehindWhileTheFormationStopsAtAStation) {
  join_as_rear_on_the_move(join_line(), 298.0, 296.25, "join as rear, 300 m, formation stopping");
}

// A 12 m/s limit on [1000, 1400] m: when the join is ordered (100 s) the formation has
// cleared it and accelerates back to 15 m/s, V3 is still in it, 229 m behind V2 (the
// formation, slower through the limit for its whole length, lost time on the speed
// curve V3 also tracks, and its stop at S2 ends at the creep speed). The leader's permitted
// speed over its formation now reaches back to V3: it slows to it with its driving
// function (no service brake intervention at the topology change) and speeds up again
// once V3 has cleared the limit.
TEST(Joining, AsRearWhileTheJoinerIsInALowerSpeedLimit) {
  config::Line line = join_line();
  line.speed_limits = {{1000.0, 1400.0, 12.0}};
  join_as_rear_on_the_move(line, 98.0, 229.0, "join as rear, joiner in a 12 m/s limit");
}

// The same join over a 3 % climb and a 2.5 % descent (vertical curves of 3000 m): the
// formation reference moves with the grades under the pair (Eq. 9, previewed) while
// the joiner closes in.
TEST(Joining, AsRearOverGrades) {
  config::Line line = join_line();
  line.gradients = {{1500.0, 2500.0, 0.03}, {3000.0, 4200.0, -0.025}};
  line.vertical_curve_radius_m = 3000.0;
  join_as_rear_on_the_move(line, 38.0, 296.25, "join as rear over grades");
}

// V1 and V2 stand at S1 until 100 s; V3 stands 150 m behind V2 (a turnback or depot
// exit), inactive, and is told at 5 s to join as the rear member.
TEST(Joining, FromStandstillBehindAFormationAtAStation) {
  const auto ato = config::DrivingProfile::ato;
  OperationCommand parked = single(1, 0.0, "", ato, "S2", 0.0);
  parked.mode = OperationMode::inactive;
  std::vector<CarSpec> cars = {
      car("V1", 0.0, kStation1_m,
          {{0.0, member(1, 0.0, 0, 2, "", "V2", ato, "S2", 100.0)},
           {5.0, member(2, 5.0, 0, 3, "", "V3", ato, "S2", 100.0)}}),
      car("V2", 4500.0, kStation1_m - kFormationStep_m,
          {{0.0, member(1, 0.0, 1, 2, "V1", "", ato, "S2", 100.0)},
           {5.0, member(2, 5.0, 1, 3, "V1", "", ato, "S2", 100.0)}}),
      car("V3", 9000.0, kStation1_m - kFormationStep_m - 12.0 - 150.0,
          {{0.0, parked}, {5.0, member(2, 5.0, 2, 3, "V2", "", ato, "S2", 0.0)}}),
  };
  Fleet fleet(test::flat_line(3000.0, {kStation1_m, 2500.0}), controller(), test::make_vehicle(),
              cars);
  const FleetRun &joined = fleet.run_until(99.0);
  const double d_stop_m = controller().standstill_distance_m;
  EXPECT_EQ(fleet.state("V3").speed_mps, 0.0);
  EXPECT_NEAR(fleet.gap_m("V2", "V3"), d_stop_m, 0.15); // standing at d_stop behind V2
  ASSERT_TRUE(joined.cars.at("V3").manoeuvre_ended_s);
  EXPECT_EQ(fleet.vobc("V3").state(), VobcState::waiting);
  const FleetRun &run = fleet.run_until(320.0);
  print("join from standstill, 150 m", run, {"V3"});
  expect_safe_and_comfortable(run, {"V1", "V2", "V3"});
  EXPECT_NEAR(fleet.state("V1").position_m, 2500.0, kStopTolerance_m);
  EXPECT_NEAR(fleet.gap_m("V1", "V2"), d_stop_m, 0.5);
  EXPECT_NEAR(fleet.gap_m("V2", "V3"), d_stop_m, 0.5);
}

// V0 runs alone 200 m ahead of the formation V1-V2 at the same 15 m/s; at 40 s it becomes
// the formation's leader: V1, the old leader, joins it as a follower (the same join as
// a rear member's, from V1's side), V2 keeps following V1.
TEST(Joining, AsFrontMember) {
  const auto sc = config::DrivingProfile::speed_curve;
  const double v1_start_m = kStation1_m - 12.0 - 200.0;
  std::vector<CarSpec> cars = {
      car("V0", 4500.0, kStation1_m,
          {{0.0, single(1, 0.0, "", sc, "S2", 1.0)},
           {38.0, member(2, 40.0, 0, 3, "", "V2", sc, "S2", 1.0)}}),
      car("V1", 0.0, v1_start_m,
          {{0.0, member(1, 0.0, 0, 2, "", "V2", sc, "S2", 1.0)},
           {38.0, member(2, 40.0, 1, 3, "V0", "", sc, "S2", 1.0)}}),
      car("V2", 9000.0, v1_start_m - kFormationStep_m,
          {{0.0, member(1, 0.0, 1, 2, "V1", "", sc, "S2", 1.0)},
           {38.0, member(2, 40.0, 2, 3, "V1", "", sc, "S2", 1.0)}}),
  };
  Fleet fleet(test::flat_line(6000.0, {kStation1_m, 5590.0}), controller(), test::make_vehicle(),
              cars);
  const FleetRun &run = fleet.run_until(420.0);
  print("join as front, 200 m", run, {"V0", "V1", "V2"});
  expect_safe_and_comfortable(run, {"V0", "V1", "V2"});
  ASSERT_TRUE(run.cars.at("V1").manoeuvre_ended_s);
  EXPECT_FALSE(run.cars.at("V2").manoeuvre_began_s); // its vehicle ahead did not change
  const double d_stop_m = controller().standstill_distance_m;
  EXPECT_NEAR(fleet.state("V0").position_m, 5590.0, kStopTolerance_m);
  EXPECT_NEAR(fleet.gap_m("V0", "V1"), d_stop_m, 0.5);
  EXPECT_NEAR(fleet.gap_m("V1", "V2"), d_stop_m, 0.5);
}

// ------------------------------------------------------------------ splitting

// V1-V2-V3 run at 15 m/s; at 60 s V3 is told to run alone (behind V2): it opens the gap
// to single-vehicle spacing, then drives alone and stops behind V2 at S2 by the
// single-vehicle rule.
TEST(Splitting, RearMemberReachesSingleVehicleSpacing) {
  const auto sc = config::DrivingProfile::speed_curve;
  const auto ato = config::DrivingProfile::ato;
  std::vector<CarSpec> cars = {
      car("V1", 0.0, kStation1_m,
          {{0.0, member(1, 0.0, 0, 3, "", "V3", sc, "S2", 1.0)},
           {58.0, member(2, 60.0, 0, 2, "", "V2", sc, "S2", 1.0)}}),
      car("V2", 4500.0, kStation1_m - kFormationStep_m,
          {{0.0, member(1, 0.0, 1, 3, "V1", "", sc, "S2", 1.0)},
           {58.0, member(2, 60.0, 1, 2, "V1", "", sc, "S2", 1.0)}}),
      car("V3", 9000.0, kStation1_m - 2.0 * kFormationStep_m,
          {{0.0, member(1, 0.0, 2, 3, "V2", "", sc, "S2", 1.0)},
           {58.0, single(2, 60.0, "V2", ato, "S2", 1.0)}}),
  };
  Fleet fleet(test::flat_line(6000.0, {kStation1_m, 5590.0}), controller(), test::make_vehicle(),
              cars);
  const FleetRun &run = fleet.run_until(420.0);
  print("rear member splits", run, {"V3"});
  expect_safe_and_comfortable(run, {"V1", "V2", "V3"});
  const test::CarRecord &v3 = run.cars.at("V3");
  ASSERT_TRUE(v3.manoeuvre_began_s);
  EXPECT_NEAR(*v3.manoeuvre_began_s, 60.0, 0.5 * test::kPeriod_s);
  ASSERT_TRUE(v3.separating_ended_s);
  EXPECT_LT(*v3.separating_ended_s, 346.0); // alone while the formation still cruises
  EXPECT_GE(v3.separation_end_gap_m,
            fleet.vobc("V3").single_vehicle_gap_m(v3.separation_end_speed_mps));
  EXPECT_FALSE(fleet.vobc("V3").following());
  // At S2: the formation at its stopping point, V3 standing behind V2 by the
  // single-vehicle rule (its separation, within the stopping tolerance).
  for (const char *id : {"V1", "V2", "V3"}) {
    EXPECT_EQ(run.final_state.at(id).speed_mps, 0.0) << id;
  }
  EXPECT_NEAR(fleet.state("V1").position_m, 5590.0, kStopTolerance_m);
  EXPECT_NEAR(fleet.gap_m("V2", "V3"), controller().standstill_distance_m, 0.15);
}

// The rear member leaves 340 m before a station it is sent to (the ATS's withdrawal):
// it reaches it before it could have single-vehicle spacing, so it brakes for it with
// the station curve while it separates, and stops there; the formation runs through.
TEST(Splitting, ALeaverSentToANearStationStopsThereWhileItSeparates) {
  const auto sc = config::DrivingProfile::speed_curve;
  const auto ato = config::DrivingProfile::ato;
  constexpr double kNearStation_m = 1400.0;
  std::vector<CarSpec> cars = {
      car("V1", 0.0, kStation1_m,
          {{0.0, member(1, 0.0, 0, 3, "", "V3", sc, "S3", 1.0)},
           {58.0, member(2, 60.0, 0, 2, "", "V2", sc, "S3", 1.0)}}),
      car("V2", 4500.0, kStation1_m - kFormationStep_m,
          {{0.0, member(1, 0.0, 1, 3, "V1", "", sc, "S3", 1.0)},
           {58.0, member(2, 60.0, 1, 2, "V1", "", sc, "S3", 1.0)}}),
      car("V3", 9000.0, kStation1_m - 2.0 * kFormationStep_m,
          {{0.0, member(1, 0.0, 2, 3, "V2", "", sc, "S3", 1.0)},
           {58.0, single(2, 60.0, "V2", ato, "S2", 1.0)}}),
  };
  Fleet fleet(test::flat_line(6000.0, {kStation1_m, kNearStation_m, 5590.0}), controller(),
              test::make_vehicle(), cars);
  const FleetRun &run = fleet.run_until(420.0);
  print("rear member leaves for a near station", run, {"V3"});
  expect_safe_and_comfortable(run, {"V1", "V2", "V3"});
  EXPECT_EQ(run.final_state.at("V3").speed_mps, 0.0);
  EXPECT_NEAR(fleet.state("V3").position_m, kNearStation_m, kStopTolerance_m);
  EXPECT_NEAR(fleet.state("V1").position_m, 5590.0, kStopTolerance_m);
}

// V1-V2-V3 run at 15 m/s; at 60 s the middle member V2 leaves with V3: V1 runs alone, V2
// leads the formation V2-V3 and opens its gap to V1 to single-vehicle spacing while V3
// keeps following it. (After V2 has diverted, V3 following V1 again would be a join from
// the larger gap, as in Joining.AsRearFromFarBehindOnTheMove.)
TEST(Splitting, MiddleMemberLeavesWithTheRearOne) {
  const auto sc = config::DrivingProfile::speed_curve;
  const auto ato = config::DrivingProfile::ato;
  std::vector<CarSpec> cars = {
      car("V1", 0.0, kStation1_m,
          {{0.0, member(1, 0.0, 0, 3, "", "V3", sc, "S2", 1.0)},
           {58.0, single(2, 60.0, "", sc, "S2", 1.0)}}),
      car("V2", 4500.0, kStation1_m - kFormationStep_m,
          {{0.0, member(1, 0.0, 1, 3, "V1", "", sc, "S2", 1.0)},
           {58.0, member(2, 60.0, 0, 2, "V1", "V3", ato, "S2", 1.0)}}),
      car("V3", 9000.0, kStation1_m - 2.0 * kFormationStep_m,
          {{0.0, member(1, 0.0, 2, 3, "V2", "", sc, "S2", 1.0)},
           {58.0, member(2, 60.0, 1, 2, "V2", "", sc, "S2", 1.0)}}),
  };
  Fleet fleet(test::flat_line(6000.0, {kStation1_m, 5590.0}), controller(), test::make_vehicle(),
              cars);
  const FleetRun &run = fleet.run_until(420.0);
  print("middle member splits", run, {"V2", "V3"});
  expect_safe_and_comfortable(run, {"V1", "V2", "V3"});
  const test::CarRecord &v2 = run.cars.at("V2");
  ASSERT_TRUE(v2.separating_ended_s);
  EXPECT_GE(v2.separation_end_gap_m,
            fleet.vobc("V2").single_vehicle_gap_m(v2.separation_end_speed_mps));
  EXPECT_TRUE(fleet.vobc("V2").leading());
  EXPECT_FALSE(run.cars.at("V3").manoeuvre_began_s);
  EXPECT_NEAR(fleet.state("V1").position_m, 5590.0, kStopTolerance_m);
  EXPECT_NEAR(fleet.gap_m("V1", "V2"), controller().standstill_distance_m, 0.15);
  EXPECT_NEAR(fleet.gap_m("V2", "V3"), controller().standstill_distance_m, 0.5);
}

// ------------------------------------------------------------------ single vehicle, authority

// V1 and V2 run alone (ATO), V2 starting 200 m behind V1. V1's driver stops it at 50 s
// with the emergency brake; later V1 stands at an end of movement authority at 2000 m
// until 200 s. V2 keeps single-vehicle spacing: it stops short of V1 both times by the
// rule, by its service braking curve, never by protection.
TEST(SingleVehicleSpacing, StopsShortOfABrakingAndAStandingVehicle) {
  const auto ato = config::DrivingProfile::ato;
  CarSpec v1 = car("V1", 0.0, kStation1_m, {{0.0, single(1, 0.0, "", ato, "S2", 1.0)}});
  v1.emergency_stop_at_s = 50.0;
  constexpr double kAuthority_m = 2000.0;
  constexpr double kAuthorityUntil_s = 200.0;
  v1.authority = [](double time_s) -> std::optional<double> {
    if (time_s < kAuthorityUntil_s) {
      return kAuthority_m;
    }
    return std::nullopt;
  };
  CarSpec v2 =
      car("V2", 9000.0, kStation1_m - 12.0 - 200.0, {{0.0, single(1, 0.0, "V1", ato, "S2", 1.0)}});
  Fleet fleet(test::flat_line(3000.0, {kStation1_m, 2800.0}), controller(), test::make_vehicle(),
              {v1, v2});
  const FleetRun &held = fleet.run_until(kAuthorityUntil_s - 1.0);
  const double separation_m = controller().standstill_distance_m;
  // V1 stands at its end of authority, V2 at the separation behind it.
  EXPECT_EQ(fleet.state("V1").speed_mps, 0.0);
  EXPECT_NEAR(fleet.state("V1").position_m, kAuthority_m, kStopTolerance_m);
  EXPECT_LE(held.cars.at("V1").max_position_m, kAuthority_m + kStopTolerance_m);
  EXPECT_EQ(fleet.state("V2").speed_mps, 0.0);
  EXPECT_NEAR(fleet.gap_m("V1", "V2"), separation_m, 0.15);
  EXPECT_EQ(fleet.vobc("V1").state(), VobcState::waiting);
  const FleetRun &run = fleet.run_until(400.0);
  print("single-vehicle spacing", run, {"V2"});
  EXPECT_TRUE(run.cars.at("V1").emergency_brake); // the driver's
  expect_safe_and_comfortable(run, {"V2"});
  // Both drove on when the authority extended.
  EXPECT_NEAR(fleet.state("V1").position_m, 2800.0, kStopTolerance_m);
  EXPECT_EQ(fleet.vobc("V1").state(), VobcState::dwelling);
  EXPECT_NEAR(fleet.gap_m("V1", "V2"), separation_m, 0.15);
}

TEST(MovementAuthority, StopsBeforeItAndDrivesOnWhenItExtends) {
  const auto ato = config::DrivingProfile::ato;
  CarSpec v1 = car("V1", 4500.0, kStation1_m, {{0.0, single(1, 0.0, "", ato, "S2", 1.0)}});
  v1.authority = [](double time_s) { return time_s < 90.0 ? 1200.0 : 2600.0; };
  Fleet fleet(test::flat_line(3000.0, {kStation1_m, 2800.0}), controller(), test::make_vehicle(),
              {v1});
  const FleetRun &first = fleet.run_until(89.0);
  EXPECT_EQ(fleet.state("V1").speed_mps, 0.0);
  EXPECT_NEAR(fleet.state("V1").position_m, 1200.0, kStopTolerance_m);
  EXPECT_LE(first.cars.at("V1").max_position_m, 1200.0 + kStopTolerance_m);
  const FleetRun &second = fleet.run_until(200.0);
  EXPECT_NEAR(fleet.state("V1").position_m, 2600.0, kStopTolerance_m);
  EXPECT_EQ(fleet.vobc("V1").state(), VobcState::waiting); // held, not at its destination
  print("movement authority", second, {"V1"});
  expect_safe_and_comfortable(second, {"V1"});
}

// V1-V2 run at 15 m/s; V2 alone has an end of authority at 1500 m until 120 s (a switch
// between the two not yet locked for it). V2 stops before it while V1 runs on, then
// closes up again by a join and stops behind V1 at S2.
TEST(MovementAuthority, AFollowerStopsBeforeItAndClosesUpAgain) {
  const auto sc = config::DrivingProfile::speed_curve;
  CarSpec v1 = car("V1", 0.0, kStation1_m, {{0.0, member(1, 0.0, 0, 2, "", "V2", sc, "S2", 1.0)}});
  CarSpec v2 = car("V2", 9000.0, kStation1_m - kFormationStep_m,
                   {{0.0, member(1, 0.0, 1, 2, "V1", "", sc, "S2", 1.0)}});
  constexpr double kAuthority_m = 1500.0;
  v2.authority = [](double time_s) -> std::optional<double> {
    if (time_s < 120.0) {
      return kAuthority_m;
    }
    return std::nullopt;
  };
  Fleet fleet(test::flat_line(6000.0, {kStation1_m, 5590.0}), controller(), test::make_vehicle(),
              {v1, v2});
  const FleetRun &held = fleet.run_until(119.0);
  EXPECT_EQ(fleet.state("V2").speed_mps, 0.0);
  EXPECT_NEAR(fleet.state("V2").position_m, kAuthority_m, kStopTolerance_m);
  EXPECT_LE(held.cars.at("V2").max_position_m, kAuthority_m + kStopTolerance_m);
  EXPECT_GT(fleet.gap_m("V1", "V2"), 400.0);
  const FleetRun &run = fleet.run_until(600.0);
  print("follower held at an authority", run, {"V2"});
  expect_safe_and_comfortable(run, {"V1", "V2"});
  ASSERT_TRUE(run.cars.at("V2").manoeuvre_ended_s);
  EXPECT_NEAR(fleet.state("V1").position_m, 5590.0, kStopTolerance_m);
  EXPECT_NEAR(fleet.gap_m("V1", "V2"), controller().standstill_distance_m, 0.5);
}

TEST(MovementAuthority, AnAuthorityShortenedUnderTheVehicleTripsTheEmergencyBrake) {
  const config::Line line = test::flat_line(3000.0, {kStation1_m, 2800.0});
  Vobc vobc(controller(), test::make_vehicle(), 0.0, line);
  const OperationCommand command = single(1, 0.0, "", config::DrivingProfile::ato, "S2", 0.0);
  VobcInputs in = test::inputs(10.0, {1000.0, 15.0, 0.0}, command);
  EXPECT_FALSE(vobc.update(in, test::kPeriod_s).emergency_brake);
  // 15 m/s needs 15 + 15^2 / 3 = 90 m with t_free = 1 s and a_e = 1.5 m/s^2: an end of
  // authority 80 m ahead (supervised location 82 m) is inside the EB curve.
  in.sim_time_s = 10.01;
  in.end_of_authority_m = 1080.0;
  EXPECT_TRUE(vobc.update(in, test::kPeriod_s).emergency_brake);
}

} // namespace
} // namespace ifom::vobc
