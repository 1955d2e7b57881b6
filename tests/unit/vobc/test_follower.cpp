// The formation follower (follower.hpp): the APF law and its saturations, Eq. 9 against a
// hand calculation, the spacing protection's actions, and closed loops of point-mass
// vehicles (point_mass_vehicle.hpp) where the followers get the V2V of the vehicle
// ahead one period late, as in the lock-step.
#include "ifom/common/safe_distance.hpp"
#include "ifom/vobc/follower.hpp"
#include "ifom/vobc/vobc.hpp"

#include "point_mass_vehicle.hpp"
#include "vobc_test_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

namespace ifom::vobc {
namespace {

constexpr double kHandValueTolerance = 1e-9;
using test::kGravity_mps2;
using test::kPeriod_s;

// ------------------------------------------------------------------ Eq. 23

TEST(ApfLaw, IsZeroAtTheDesiredGapAndEqualSpeeds) {
  EXPECT_EQ(apf_acceleration_mps2(0.5, 1.0, 0.0, 0.0), 0.0);
}

TEST(ApfLaw, LinearNearZeroSaturatesAtK1PlusK2) {
  // 0.5 tanh(1) = 0.380797...; 0.5 tanh(2) + tanh(-0.5) = 0.019897 (worked in Python).
  EXPECT_NEAR(apf_acceleration_mps2(0.5, 1.0, 1.0, 0.0), 0.3807970779778824, kHandValueTolerance);
  EXPECT_NEAR(apf_acceleration_mps2(0.5, 1.0, 2.0, -0.5), 0.019896632777898715,
              kHandValueTolerance);
  EXPECT_NEAR(apf_acceleration_mps2(0.5, 1.0, 1e-4, 0.0), 0.5e-4, 1e-10);
  EXPECT_NEAR(apf_acceleration_mps2(0.5, 1.0, 500.0, 50.0), 1.5, kHandValueTolerance);
  EXPECT_NEAR(apf_acceleration_mps2(0.5, 1.0, -500.0, -50.0), -1.5, kHandValueTolerance);
}

// ------------------------------------------------------------------ Eq. 9 and actions

class FollowerProtection : public ::testing::Test {
protected:
  config::ControllerParams controller_ = test::make_controller();
  config::VehicleParams vehicle_ = test::make_vehicle(); // t_free 1 s, a_e 1.5 m/s^2
  LineGeometry geometry_{test::flat_line(3000.0, {})};   // level, straight
  Follower follower_{controller_, vehicle_, geometry_, kGravity_mps2};

  // A front vehicle 12 m long at 15 m/s on +1 %, its front at front_m, sent at t = 10 s.
  static FrontVehicle front_at(double front_m) {
    FrontVehicle f;
    f.sim_time_s = 10.0;
    f.position_m = front_m;
    f.speed_mps = 15.0;
    f.length_m = 12.0;
    f.idle_time_s = 1.0;
    f.emergency_deceleration_mps2 = 1.5;
    f.grade = 0.01;
    return f;
  }
};

TEST_F(FollowerProtection, MinimumSafeDistanceMatchesAHandCalculation) {
  // Front 15 m/s on +1 %: L_istop = 15 + 15^2 / (2 (1.5 + 0.0981)) = 85.396095 m.
  // Rear 15.5 m/s on -1 %: L_jstop = 15.5 + 15.5^2 / (2 (1.5 - 0.0981)) = 101.187282 m.
  // D_vmin = 101.187282 - 85.396095 + 2 = 17.791186 m.
  const SpacingStatus s =
      follower_.supervise({1000.0, 15.5, 0.0}, -0.01, 10.0, front_at(1040.0), {});
  EXPECT_NEAR(s.minimum_safe_gap_m, 17.791186183228803, 1e-6);
  EXPECT_NEAR(s.gap_m, 28.0, kHandValueTolerance);
  EXPECT_NEAR(s.desired_gap_m, 5.0 + 0.25 * 15.5, kHandValueTolerance);
  // The reference is the larger of d_ij and D_vmin at matched speeds + margin: the rear
  // at the front's 15 m/s, L_jstop = 15 + 15^2 / (2 (1.5 - 0.0981)) = 95.248230 m,
  // D_vmin = 95.248230 - 85.396095 + 2 = 11.852139 m, + 1.5 m.
  EXPECT_NEAR(s.matched_minimum_safe_gap_m, 11.852139175596307, 1e-6);
  EXPECT_NEAR(s.reference_gap_m, 11.852139175596307 + 1.5, 1e-6);
  EXPECT_EQ(s.action, SpacingAction::follow);
  // The same formula as the report's (shared code, ifom/common/safe_distance.hpp).
  EXPECT_NEAR(s.minimum_safe_gap_m,
              formation::minimum_safe_distance_m({15.0, 1.0, 1.5, 0.01}, {15.5, 1.0, 1.5, -0.01},
                                                 2.0, kGravity_mps2),
              kHandValueTolerance);
}

TEST_F(FollowerProtection, TheV2VPositionIsCarriedForwardOverItsAge) {
  FrontVehicle front = front_at(1040.0);
  front.acceleration_mps2 = -1.0;
  // 0.01 s later: 1040 + 0.15 - 0.00005.
  const SpacingStatus s = follower_.supervise({1000.0, 15.0, 0.0}, 0.0, 10.01, front, {});
  EXPECT_NEAR(s.gap_m, 28.0 + 0.15 - 0.00005, 1e-9);
  EXPECT_NEAR(s.front_speed_mps, 14.99, 1e-12);
}

TEST_F(FollowerProtection, BrakesBelowTheMarginEmergencyBelowDvmin) {
  // D_vmin = 17.791 m: a gap of 18.2 m is below D_vmin + 0.75 m -> service brake;
  // 17.5 m is below D_vmin -> emergency brake.
  EXPECT_EQ(
      follower_.supervise({1010.0 - 0.2, 15.5, 0.0}, -0.01, 10.0, front_at(1040.0), {}).action,
      SpacingAction::service_brake);
  EXPECT_EQ(follower_.supervise({1010.5, 15.5, 0.0}, -0.01, 10.0, front_at(1040.0), {}).action,
            SpacingAction::emergency_brake);
}

TEST_F(FollowerProtection, ServiceBrakeIsReleasedOnlyAboveTheFullMargin) {
  const FrontVehicle front = front_at(1040.0);
  EXPECT_EQ(follower_.supervise({1009.8, 15.5, 0.0}, -0.01, 10.0, front, {}).action,
            SpacingAction::service_brake); // gap 18.2 < 17.79 + 0.75
  EXPECT_EQ(follower_.supervise({1009.0, 15.5, 0.0}, -0.01, 10.0, front, {}).action,
            SpacingAction::service_brake); // gap 19.0 < 17.79 + 1.5: still latched
  EXPECT_EQ(follower_.supervise({1008.0, 15.5, 0.0}, -0.01, 10.0, front, {}).action,
            SpacingAction::follow); // gap 20.0
}

TEST_F(FollowerProtection, TheRadarSeeingLessGapCounts) {
  // V2V gap 28 m; the radar says 17 m: below D_vmin.
  const SpacingStatus s =
      follower_.supervise({1000.0, 15.5, 0.0}, -0.01, 10.0, front_at(1040.0), {true, 17.0, 0.5});
  EXPECT_NEAR(s.gap_m, 28.0, kHandValueTolerance);
  EXPECT_NEAR(s.protected_gap_m, 17.0, kHandValueTolerance);
  EXPECT_EQ(s.action, SpacingAction::emergency_brake);
}

TEST_F(FollowerProtection, RadarNoiseDoesNotChangeTheControl) {
  // The radar disagrees with V2V by 3 sigma of its noise (0.1 m) either way.
  const double own_speed_mps = 15.0;
  const FrontVehicle front = front_at(1040.0);
  Follower a(controller_, vehicle_, geometry_, kGravity_mps2);
  Follower b(controller_, vehicle_, geometry_, kGravity_mps2);
  const SpacingStatus low =
      a.supervise({1000.0, own_speed_mps, 0.0}, 0.01, 10.0, front, {true, 27.7, 0.0});
  const SpacingStatus high =
      b.supervise({1000.0, own_speed_mps, 0.0}, 0.01, 10.0, front, {true, 28.3, 0.0});
  EXPECT_EQ(low.action, SpacingAction::follow);
  EXPECT_EQ(high.action, SpacingAction::follow);
  EXPECT_EQ(a.demand_mps2(low, {own_speed_mps, 0.0, 22.0}),
            b.demand_mps2(high, {own_speed_mps, 0.0, 22.0}));
}

TEST_F(FollowerProtection, TheFrontsEmergencyBrakeCascades) {
  FrontVehicle front = front_at(1040.0);
  front.emergency_braking = true;
  EXPECT_EQ(follower_.supervise({900.0, 15.0, 0.0}, 0.01, 10.0, front, {}).action,
            SpacingAction::emergency_brake);
}

TEST_F(FollowerProtection, StaleV2VBrakesAndEmergencyBrakesCloseToTheRadarTarget) {
  const FrontVehicle front = front_at(1040.0); // sent at 10 s; the timeout is 0.5 s
  // Own stop at 15 m/s on level track: 15 + 225 / 3 = 90 m, + L_safe = 92 m.
  const SpacingStatus far =
      follower_.supervise({900.0, 15.0, 0.0}, 0.0, 10.6, front, {true, 120.0, 0.0});
  EXPECT_FALSE(far.v2v_fresh);
  EXPECT_NEAR(far.minimum_safe_gap_m, 92.0, 1e-9);
  EXPECT_EQ(far.action, SpacingAction::service_brake);
  EXPECT_EQ(follower_.supervise({900.0, 15.0, 0.0}, 0.0, 10.6, front, {true, 91.0, 0.0}).action,
            SpacingAction::emergency_brake);
  EXPECT_EQ(follower_.supervise({900.0, 15.0, 0.0}, 0.0, 10.6, std::nullopt, {}).action,
            SpacingAction::service_brake);
}

TEST_F(FollowerProtection, TheDemandNeverAimsAboveThePermittedSpeed) {
  FrontVehicle front = front_at(1060.0);
  front.demanded_acceleration_mps2 = 1.0;
  const SpacingStatus s = follower_.supervise({1000.0, 12.0, 0.0}, 0.0, 10.0, front, {});
  EXPECT_GT(follower_.demand_mps2(s, {12.0, 0.0, 22.0}), 1.0);
  // Permitted 12.4 m/s, limit margin 0.5 m/s: 0.8 (12.4 - 0.5 - 12) < 0.
  EXPECT_NEAR(follower_.demand_mps2(s, {12.0, 0.0, 12.4}), 0.8 * (12.4 - 0.5 - 12.0), 1e-12);
}

// ------------------------------------------------------------------ closed loop

struct Member {
  std::unique_ptr<Vobc> vobc;
  std::unique_ptr<test::PointMassVehicle> plant;
  OperationCommand command;
  std::vector<double> acceleration_mps2;
  bool emergency_braked{false};
  bool protection{false};
};

struct FormationRun {
  double min_margin_m{1e9};    // min over pairs and time of D_v - D_vmin (report's view) [m]
  double min_gap_m{1e9};       // [m]
  double max_k_plus_mps{-1e9}; // max of v_j - v_i [m/s]
  double min_k_minus_mps{1e9}; // min of v_j - v_i [m/s]
  double max_jerk_mps3{};      // filtered, every member [m/s^3]
  double max_abs_acceleration_mps2{};
  std::vector<double> final_gaps_m;
  std::vector<double> final_speeds_mps;
  bool follower_emergency{false};
};

FormationRun run_formation(const std::vector<double> &loads_kg,
                           std::optional<double> leader_stop_at_s, double duration_s) {
  const config::Line line = test::make_line();
  const config::VehicleParams vehicle = test::make_vehicle();
  const config::ControllerParams controller = test::make_controller();
  const config::Environment environment{kGravity_mps2, 1.225, 0.0};
  std::vector<Member> members(loads_kg.size());
  double front_m = test::kStationA_m;
  for (std::size_t i = 0; i < members.size(); ++i) {
    Member &m = members[i];
    m.vobc = std::make_unique<Vobc>(controller, vehicle, loads_kg[i], line, config::SpeedCurve{},
                                    environment);
    m.plant = std::make_unique<test::PointMassVehicle>(vehicle, loads_kg[i], environment,
                                                       m.vobc->geometry(), front_m);
    front_m -= vehicle.length_m + controller.standstill_distance_m;
    m.command.revision = 1;
    m.command.mode = OperationMode::ifom;
    m.command.profile = config::DrivingProfile::ato;
    m.command.destination_station = "B";
    m.command.departure_time_s = 1.0;
    m.command.formation_id = "F1";
    m.command.position_in_formation = static_cast<std::uint8_t>(i);
    m.command.formation_size = static_cast<std::uint8_t>(members.size());
    m.command.vehicle_ahead_id = i == 0 ? "" : "V" + std::to_string(i);
  }
  FormationRun run;
  std::vector<std::optional<FrontVehicle>> v2v(members.size()); // of the previous step
  const int steps = static_cast<int>(duration_s / kPeriod_s);
  for (int k = 0; k < steps; ++k) {
    const double time_s = k * kPeriod_s;
    std::vector<std::optional<FrontVehicle>> sent(members.size());
    std::vector<VobcOutput> outs;
    for (std::size_t i = 0; i < members.size(); ++i) {
      Member &m = members[i];
      VobcInputs in = test::inputs(time_s, m.plant->state(), m.command);
      in.own_grade = m.plant->grade();
      if (i > 0) {
        in.front = v2v[i - 1];
      } else if (members.size() > 1 && v2v.back()) {
        in.formation_rear_m = v2v.back()->position_m - vehicle.length_m;
      }
      in.emergency_stop_request =
          i == 0 && leader_stop_at_s && std::abs(time_s - *leader_stop_at_s) < 0.5 * kPeriod_s;
      const VobcOutput out = m.vobc->update(in, kPeriod_s);
      if (i > 0) {
        run.follower_emergency |= out.emergency_brake;
      }
      const MeasuredState s = m.plant->state();
      sent[i] = FrontVehicle{time_s,
                             s.position_m,
                             s.speed_mps,
                             s.acceleration_mps2,
                             out.demanded_acceleration_mps2,
                             vehicle.length_m,
                             vehicle.emergency_brake_idle_time_s,
                             vehicle.emergency_brake_deceleration_mps2,
                             m.plant->grade(),
                             out.emergency_brake};
      outs.push_back(out);
    }
    for (std::size_t i = 0; i < members.size(); ++i) {
      members[i].plant->step(outs[i], kPeriod_s);
      members[i].acceleration_mps2.push_back(members[i].plant->state().acceleration_mps2);
      run.max_abs_acceleration_mps2 = std::max(
          run.max_abs_acceleration_mps2, std::abs(members[i].plant->state().acceleration_mps2));
    }
    v2v = sent;
    for (std::size_t i = 1; i < members.size(); ++i) {
      const MeasuredState f = members[i - 1].plant->state();
      const MeasuredState r = members[i].plant->state();
      const double gap_m = formation::gap_m(f.position_m, vehicle.length_m, r.position_m);
      const double dvmin_m =
          formation::minimum_safe_distance_m({f.speed_mps, 1.0, 1.5, members[i - 1].plant->grade()},
                                             {r.speed_mps, 1.0, 1.5, members[i].plant->grade()},
                                             controller.safety_margin_m, kGravity_mps2);
      run.min_gap_m = std::min(run.min_gap_m, gap_m);
      run.min_margin_m = std::min(run.min_margin_m, gap_m - dvmin_m);
      run.max_k_plus_mps = std::max(run.max_k_plus_mps, r.speed_mps - f.speed_mps);
      run.min_k_minus_mps = std::min(run.min_k_minus_mps, r.speed_mps - f.speed_mps);
    }
  }
  for (std::size_t i = 0; i < members.size(); ++i) {
    run.max_jerk_mps3 =
        std::max(run.max_jerk_mps3,
                 test::max_filtered_jerk_mps3(members[i].acceleration_mps2, kPeriod_s).value);
    run.final_speeds_mps.push_back(members[i].plant->state().speed_mps);
    if (i > 0) {
      run.final_gaps_m.push_back(formation::gap_m(members[i - 1].plant->state().position_m,
                                                  vehicle.length_m,
                                                  members[i].plant->state().position_m));
    }
  }
  std::cout << "  min D_v - D_vmin " << run.min_margin_m << " m, min gap " << run.min_gap_m
            << " m, K+ " << run.max_k_plus_mps << " K- " << run.min_k_minus_mps << " m/s, max jerk "
            << run.max_jerk_mps3 << " m/s^3, max |a| " << run.max_abs_acceleration_mps2
            << " m/s^2, final gaps";
  for (double g : run.final_gaps_m) {
    std::cout << " " << g;
  }
  std::cout << " m\n";
  return run;
}

// The test line's A-B is harsh for a formation: the leader accelerates to 20 m/s and at
// once brakes for a 12 m/s curve, while the fully loaded third vehicle is still at its
// traction limit. The spacing protection's service brake intervenes there (below
// D_vmin + 0.75 m); Eq. 10 still holds at every instant and no emergency brake is needed.
// That intervention exceeds the comfort limits of Eq. 12 and 26, which this test
// therefore does not assert (the system tests judge them on the reference line).
TEST(FormationClosedLoop, ThreeLoadsFollowTheLeaderToTheStopKeepingEq10) {
  const config::ControllerParams controller = test::make_controller();
  const config::VehicleParams vehicle = test::make_vehicle();
  const FormationRun r = run_formation({0.0, 0.5 * vehicle.max_payload_kg, vehicle.max_payload_kg},
                                       std::nullopt, 150.0);
  EXPECT_GT(r.min_margin_m, 0.0); // Eq. 10 at every instant
  EXPECT_FALSE(r.follower_emergency);
  EXPECT_LT(r.max_k_plus_mps, controller.safety_margin_m / vehicle.emergency_brake_idle_time_s);
  EXPECT_GT(r.min_k_minus_mps, -vehicle.max_speed_mps / 7.0);
  EXPECT_LE(r.max_abs_acceleration_mps2, vehicle.service_brake_deceleration_mps2 + 0.01);
  for (double speed : r.final_speeds_mps) {
    EXPECT_EQ(speed, 0.0);
  }
  for (double gap : r.final_gaps_m) {
    EXPECT_NEAR(gap, controller.standstill_distance_m, 0.5);
  }
}

TEST(FormationClosedLoop, LeaderEmergencyBrakeEveryFollowerStopsAboveLSafe) {
  const config::ControllerParams controller = test::make_controller();
  const FormationRun r = run_formation({0.0, 4500.0, 9000.0}, 30.0, 70.0);
  EXPECT_TRUE(r.follower_emergency); // the cascade
  EXPECT_GT(r.min_gap_m, controller.safety_margin_m);
}

} // namespace
} // namespace ifom::vobc
