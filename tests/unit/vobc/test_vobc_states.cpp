#include "ifom/common/scenario_loader.hpp"
#include "ifom/vobc/vobc.hpp"

#include "vobc_test_fixtures.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ifom::vobc {
namespace {

using test::kPeriod_s;

class VobcStates : public ::testing::Test {
protected:
  config::ControllerParams controller_ = test::make_controller();
  config::VehicleParams vehicle_ = test::make_vehicle();
  config::Line line_ = test::make_line();
  Vobc vobc_{controller_, vehicle_, 0.0, line_, test::make_speed_curve()};
  const MeasuredState at_a_{test::kStationA_m, 0.0, 0.0};

  static OperationCommand command_to_b(std::uint32_t revision) {
    OperationCommand command;
    command.revision = revision;
    command.destination_station = "B";
    command.departure_time_s = 10.0;
    return command;
  }
};

TEST_F(VobcStates, WaitsHoldingBrakeWithoutCommand) {
  VobcOutput out;
  for (int i = 0; i < 200; ++i) {
    out = vobc_.update(test::inputs(i * kPeriod_s, at_a_, std::nullopt), kPeriod_s);
  }
  EXPECT_EQ(out.state, VobcState::waiting);
  EXPECT_EQ(out.source, ControlSource::none);
  EXPECT_EQ(out.traction_force_N, 0.0);
  EXPECT_GT(out.brake_force_N, 0.0);
  EXPECT_EQ(out.distance_to_stop_m, -1.0);
  EXPECT_EQ(out.speed_limit_mps, test::kLineSpeed_mps);
}

TEST_F(VobcStates, TakesANewMassWithinItsPayloadOnly) {
  EXPECT_DOUBLE_EQ(vobc_.mass_kg(), vehicle_.empty_mass_kg);
  vobc_.set_mass_kg(vehicle_.empty_mass_kg + vehicle_.max_payload_kg);
  EXPECT_DOUBLE_EQ(vobc_.mass_kg(), vehicle_.empty_mass_kg + vehicle_.max_payload_kg);
  EXPECT_THROW(vobc_.set_mass_kg(vehicle_.empty_mass_kg - 1.0), std::invalid_argument);
  EXPECT_THROW(vobc_.set_mass_kg(vehicle_.empty_mass_kg + vehicle_.max_payload_kg + 1.0),
               std::invalid_argument);
  EXPECT_DOUBLE_EQ(vobc_.mass_kg(), vehicle_.empty_mass_kg + vehicle_.max_payload_kg);
}

TEST_F(VobcStates, HoldsUntilDepartureTimeThenRuns) {
  const OperationCommand command = command_to_b(1);
  const VobcOutput before = vobc_.update(test::inputs(9.99, at_a_, command), kPeriod_s);
  EXPECT_EQ(before.state, VobcState::waiting);
  EXPECT_EQ(before.source, ControlSource::dwell);
  EXPECT_DOUBLE_EQ(before.distance_to_stop_m, test::kStationB_m - test::kStationA_m);
  ASSERT_TRUE(vobc_.command_status().accepted);

  const VobcOutput after = vobc_.update(test::inputs(10.0, at_a_, command), kPeriod_s);
  EXPECT_EQ(after.state, VobcState::running);
  EXPECT_EQ(after.source, ControlSource::ato);
  EXPECT_EQ(after.brake_force_N, 0.0);
  EXPECT_GT(after.target_speed_mps, 0.0);
}

TEST_F(VobcStates, FollowerWithoutVehicleAheadIsRefused) {
  OperationCommand command = command_to_b(1);
  command.mode = OperationMode::ifom;
  command.formation_id = "F1";
  command.position_in_formation = 1;
  command.formation_size = 2;
  const VobcOutput out = vobc_.update(test::inputs(20.0, at_a_, command), kPeriod_s);
  EXPECT_FALSE(vobc_.command_status().accepted);
  EXPECT_NE(vobc_.command_status().reason.find("vehicle ahead"), std::string::npos);
  EXPECT_EQ(out.state, VobcState::waiting);
  EXPECT_EQ(out.traction_force_N, 0.0);

  // A formation leader drives like a single vehicle.
  command.revision = 2;
  command.position_in_formation = 0;
  EXPECT_EQ(vobc_.update(test::inputs(20.01, at_a_, command), kPeriod_s).state, VobcState::running);
  EXPECT_TRUE(vobc_.command_status().accepted);
}

TEST_F(VobcStates, UnknownDestinationIsRefused) {
  OperationCommand command = command_to_b(1);
  command.destination_station = "Z";
  vobc_.update(test::inputs(20.0, at_a_, command), kPeriod_s);
  EXPECT_FALSE(vobc_.command_status().accepted);
  EXPECT_EQ(vobc_.state(), VobcState::waiting);
}

TEST_F(VobcStates, EmergencyBrakeOverridesAndCutsTraction) {
  vobc_.update(test::inputs(10.0, at_a_, command_to_b(1)), kPeriod_s);
  const VobcOutput out =
      vobc_.update(test::inputs(10.01, {300.0, 23.5, 0.0}, command_to_b(1)), kPeriod_s);
  EXPECT_TRUE(out.emergency_brake);
  EXPECT_EQ(out.source, ControlSource::protection);
  EXPECT_EQ(out.traction_force_N, 0.0);
}

TEST(VobcParameters, RejectsEmergencyCurveInsideTheServiceCurve) {
  config::VehicleParams late = test::make_vehicle();
  late.emergency_brake_idle_time_s = 10.0; // the EB would have to start long before the curve
  try {
    Vobc vobc(test::make_controller(), late, 0.0, test::make_line());
    FAIL() << "accepted";
  } catch (const config::ConfigError &e) {
    EXPECT_NE(std::string(e.what()).find("crosses"), std::string::npos) << e.what();
  }
  config::VehicleParams weak = test::make_vehicle();
  weak.emergency_brake_deceleration_mps2 = 0.6; // below its own service brake
  EXPECT_THROW(Vobc(test::make_controller(), weak, 0.0, test::make_line()), config::ConfigError);
  config::ControllerParams no_jerk = test::make_controller();
  no_jerk.max_jerk_mps3 = 0.0;
  EXPECT_THROW(Vobc(no_jerk, test::make_vehicle(), 0.0, test::make_line()), config::ConfigError);
}

TEST(VobcParameters, RejectsAServiceBrakeBelowTheComfortDeceleration) {
  config::ControllerParams hard = test::make_controller();
  hard.max_deceleration_mps2 = 1.4; // the vehicle's service brake gives 1.3 m/s^2
  try {
    Vobc vobc(hard, test::make_vehicle(), 0.0, test::make_line());
    FAIL() << "accepted";
  } catch (const config::ConfigError &e) {
    EXPECT_EQ(e.field(), "service_brake_deceleration_mps2.value");
    EXPECT_NE(std::string(e.what()).find("less than the controller's max_deceleration_mps2 1.4"),
              std::string::npos)
        << e.what();
  }
}

} // namespace
} // namespace ifom::vobc
