// Traction curve, brake limits, blending and actuation, power flows.
#include "ifom/plant/brake.hpp"
#include "ifom/plant/power.hpp"
#include "ifom/plant/traction.hpp"

#include "test_params.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ifom::plant {
namespace {

using test::kLoadedMass_kg;

TEST(Traction, ForceLimitBelowBaseSpeedPowerLimitAbove) {
  const config::VehicleParams p = test::frictionless_vehicle();
  // F_max = P_max / v at v = 400000 / 40000 = 10 m/s
  EXPECT_DOUBLE_EQ(traction_base_speed_mps(p), 10.0);
  EXPECT_DOUBLE_EQ(traction_force_limit_N(p, 0.0), 40000.0);
  EXPECT_DOUBLE_EQ(traction_force_limit_N(p, 5.0), 40000.0);
  EXPECT_DOUBLE_EQ(traction_force_limit_N(p, 10.0), 40000.0);
  EXPECT_DOUBLE_EQ(traction_force_limit_N(p, 20.0), 20000.0); // 400000 / 20
  EXPECT_DOUBLE_EQ(traction_force_limit_N(p, 40.0), 10000.0); // no cut-off above v_max
}

TEST(Traction, DemandClampedToZeroAndLimit) {
  const config::VehicleParams p = test::frictionless_vehicle();
  EXPECT_DOUBLE_EQ(applied_traction_force_N(p, 10000.0, 5.0), 10000.0);
  EXPECT_DOUBLE_EQ(applied_traction_force_N(p, 30000.0, 20.0), 20000.0);
  EXPECT_DOUBLE_EQ(applied_traction_force_N(p, -5.0, 5.0), 0.0);
}

TEST(Brake, LimitsAreDecelerationTimesEffectiveMass) {
  const config::VehicleParams p = test::frictionless_vehicle();
  // delta M = 1.1 * 25000 = 27500 kg: service 27500 * 1.0, emergency 27500 * 1.2 = 33000 N
  BrakeActuation brakes(p, kLoadedMass_kg, {});
  brakes.update({1e6, false}, 0.0, 10.0);
  EXPECT_DOUBLE_EQ(brakes.forces_at(1.0).service_N, 27500.0);
  brakes.update({0.0, true}, 1.0, 10.0);
  EXPECT_DOUBLE_EQ(brakes.forces_at(3.0).emergency_N, 33000.0);
}

TEST(Brake, EquipmentLimitCapsTheForceOfAHeavyVehicle) {
  config::VehicleParams p = test::frictionless_vehicle();
  p.emergency_brake_max_force_N = 30000.0; // below delta M a_e = 33000 N
  BrakeActuation brakes(p, kLoadedMass_kg, {});
  brakes.update({0.0, true}, 0.0, 10.0);
  EXPECT_DOUBLE_EQ(brakes.forces_at(2.0).emergency_N, 30000.0);
}

TEST(Brake, BlendingElectricFirstWithinPowerLimit) {
  const config::VehicleParams p = test::frictionless_vehicle();
  // 20 m/s: electric limit min(40000, 300000 / 20 = 15000) = 15000; friction 12500 N
  BrakeSplit split = blend_service_brake(p, 27500.0, 20.0);
  EXPECT_DOUBLE_EQ(split.electric_N, 15000.0);
  EXPECT_DOUBLE_EQ(split.friction_N, 12500.0);
  // 5 m/s: electric limit min(40000, 60000) = 40000 covers all of it
  split = blend_service_brake(p, 27500.0, 5.0);
  EXPECT_DOUBLE_EQ(split.electric_N, 27500.0);
  EXPECT_DOUBLE_EQ(split.friction_N, 0.0);
  // below 1 m/s: friction only
  split = blend_service_brake(p, 27500.0, 0.5);
  EXPECT_DOUBLE_EQ(split.electric_N, 0.0);
  EXPECT_DOUBLE_EQ(split.friction_N, 27500.0);
}

TEST(BrakeActuation, ServiceActsAfterIdleTimeThenFollowsDemandAtOnce) {
  BrakeActuation brakes(test::frictionless_vehicle(), kLoadedMass_kg, {});
  brakes.update({10000.0, false}, 0.0, 10.0);
  EXPECT_EQ(brakes.forces_at(0.0).service_N, 0.0);
  EXPECT_DOUBLE_EQ(brakes.next_onset_after(0.0), 0.5); // idle time 0.5 s
  EXPECT_EQ(brakes.forces_at(0.5).service_N, 10000.0);
  brakes.update({20000.0, false}, 1.0, 9.0);
  EXPECT_EQ(brakes.forces_at(1.0).service_N, 20000.0);
  brakes.update({99999.0, false}, 1.1, 9.0);
  EXPECT_DOUBLE_EQ(brakes.forces_at(1.1).service_N, 27500.0); // clamped to the limit
  brakes.update({0.0, false}, 1.2, 9.0);                      // release
  EXPECT_EQ(brakes.forces_at(1.2).service_N, 0.0);
  brakes.update({10000.0, false}, 1.3, 9.0); // a new application waits again
  EXPECT_EQ(brakes.forces_at(1.3).service_N, 0.0);
  EXPECT_DOUBLE_EQ(brakes.next_onset_after(1.3), 1.8);
}

TEST(BrakeActuation, EmergencyCutsTractionAtOnceAndLatchesUntilStandstill) {
  BrakeActuation brakes(test::frictionless_vehicle(), kLoadedMass_kg, {});
  brakes.update({0.0, true}, 2.0, 10.0);
  BrakeForces f = brakes.forces_at(2.0);
  EXPECT_TRUE(f.traction_cut);
  EXPECT_FALSE(f.emergency_applied);
  EXPECT_EQ(f.emergency_N, 0.0);
  EXPECT_DOUBLE_EQ(brakes.next_onset_after(2.0), 3.0); // t_free 1 s
  f = brakes.forces_at(3.0);
  EXPECT_TRUE(f.emergency_applied);
  EXPECT_DOUBLE_EQ(f.emergency_N, 33000.0);
  brakes.update({0.0, false}, 4.0, 5.0); // withdrawn while moving: stays
  EXPECT_TRUE(brakes.emergency_latched());
  brakes.update({0.0, true}, 9.0, 0.0); // standstill, still requested: stays
  EXPECT_TRUE(brakes.emergency_latched());
  brakes.update({0.0, false}, 10.0, 0.0); // standstill and withdrawn: released
  EXPECT_FALSE(brakes.emergency_latched());
  EXPECT_FALSE(brakes.forces_at(10.0).traction_cut);
}

TEST(Power, TractionDrawsThroughEfficienciesPlusAuxiliary) {
  const config::VehicleParams p = test::frictionless_vehicle();
  // 10000 N at 10 m/s = 100000 W at the wheel; / (0.9 * 0.95 = 0.855) = 116959.0643 W;
  // + 10000 W auxiliary = 126959.0643 W
  const PowerFlows flows = power_flows(p, 10000.0, 0.0, 10.0);
  EXPECT_DOUBLE_EQ(flows.traction_mechanical_W, 100000.0);
  EXPECT_NEAR(flows.battery_W, 126959.0643, 1e-4);
  // 126959.0643 W / 750 V = 169.2787524 A
  EXPECT_NEAR(battery_current_A(p, flows.battery_W), 169.2787524, 1e-6);
}

TEST(Power, RegenerationReturnsThroughEfficiencies) {
  const config::VehicleParams p = test::frictionless_vehicle();
  // 15000 N * 20 m/s * 0.855 = 256500 W returned; net 10000 - 256500 = -246500 W
  const PowerFlows flows = power_flows(p, 0.0, 15000.0, 20.0);
  EXPECT_NEAR(flows.regenerated_W, 256500.0, 1e-6);
  EXPECT_NEAR(flows.battery_W, -246500.0, 1e-6);
}

TEST(Power, StateOfChargeFromNetEnergy) {
  // 0.9 - 1e8 J / 1e9 J = 0.8
  EXPECT_NEAR(battery_soc(test::frictionless_vehicle(), 1.0e8), 0.8, 1e-12);
}

} // namespace
} // namespace ifom::plant
