// The brakes at a vehicle's load (ifom/common/braking.hpp) and what that does to Eq. 9:
// the committed vehicle file with the reference run's loads, and hand-made limits.
#include "ifom/common/braking.hpp"
#include "ifom/common/safe_distance.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

namespace {

using namespace ifom;
using ifom::test::kSource;
constexpr double kTight = 1e-12;

TEST(BrakeCapability, WithForceLimitsTheReferenceRunsHeaviestVehicleBrakesLess) {
  const config::Scenario s =
      config::load_scenario(kSource / "scenarios" / "three_vehicle_ifom.yaml");
  // The reference vehicle sets no force limit (docs/evaluation.md, "Brakes at load"):
  // every vehicle has the asked rates, the adhesion (0.75 dry) does not bind.
  const auto capability = [&s](const std::string &id, std::optional<double> service_N,
                               std::optional<double> emergency_N) {
    const config::ScenarioVehicle &v = s.vehicle(id);
    config::VehicleParams p = v.params;
    p.service_brake_max_force_N = service_N;
    p.emergency_brake_max_force_N = emergency_N;
    return vehicle::brake_capability(p, p.empty_mass_kg + v.load_kg, s.environment);
  };
  for (const char *id : {"V1", "V2", "V3"}) {
    EXPECT_NEAR(capability(id, std::nullopt, std::nullopt).emergency_mps2, 1.4, kTight) << id;
    EXPECT_NEAR(capability(id, std::nullopt, std::nullopt).service_mps2, 1.2, kTight) << id;
  }
  // With equipment limits of 29 / 32 kN (rates 1.2 / 1.4 m/s^2, delta 1.08, 16 t empty):
  // V1 17.5 t, V2 20 t: delta M = 18.9 t, 21.6 t, both limits above the rates.
  EXPECT_NEAR(capability("V1", 29000.0, 32000.0).emergency_mps2, 1.4, kTight);
  EXPECT_NEAR(capability("V2", 29000.0, 32000.0).emergency_mps2, 1.4, kTight);
  EXPECT_NEAR(capability("V2", 29000.0, 32000.0).service_mps2, 1.2, kTight);
  // V3 24 t: delta M = 25.92 t, 32000 / 25920 and 29000 / 25920.
  EXPECT_NEAR(capability("V3", 29000.0, 32000.0).emergency_mps2, 32000.0 / 25920.0, kTight);
  EXPECT_NEAR(capability("V3", 29000.0, 32000.0).service_mps2, 29000.0 / 25920.0, kTight);
}

TEST(BrakeCapability, AdhesionOfTheWetSurfaceBindsWhenLowerThanTheEquipment) {
  config::VehicleParams p;
  p.empty_mass_kg = 20000.0;
  p.rotating_mass_factor = 1.1;
  p.service_brake_deceleration_mps2 = 1.2;
  p.emergency_brake_deceleration_mps2 = 1.4;
  p.tyre_adhesion_dry = 0.75;
  p.tyre_adhesion_wet = 0.12; // hypothetical: below the rates
  config::Environment dry;
  config::Environment wet;
  wet.surface = config::SurfaceCondition::wet;
  EXPECT_NEAR(vehicle::brake_capability(p, 20000.0, dry).emergency_mps2, 1.4, kTight);
  // mu g / delta = 0.12 x 9.81 / 1.1, whatever the mass
  const double wet_mps2 = 0.12 * 9.81 / 1.1;
  EXPECT_NEAR(vehicle::brake_capability(p, 20000.0, wet).emergency_mps2, wet_mps2, kTight);
  EXPECT_NEAR(vehicle::brake_capability(p, 28000.0, wet).service_mps2, wet_mps2, kTight);
  // The force is the capability on the effective mass.
  EXPECT_NEAR(vehicle::emergency_brake_force_N(p, 20000.0, wet), 22000.0 * wet_mps2, 1e-9);
  // at_mass replaces the rates, and nothing else.
  const config::VehicleParams loaded = vehicle::at_mass(p, 20000.0, wet);
  EXPECT_NEAR(loaded.emergency_brake_deceleration_mps2, wet_mps2, kTight);
  EXPECT_EQ(loaded.empty_mass_kg, p.empty_mass_kg);
}

TEST(BrakeCapability, WithoutLimitsTheRatesHoldAtEveryLoad) {
  config::VehicleParams p;
  p.empty_mass_kg = 16000.0;
  p.rotating_mass_factor = 1.08;
  p.service_brake_deceleration_mps2 = 1.2;
  p.emergency_brake_deceleration_mps2 = 1.4;
  for (const double mass_kg : {16000.0, 24000.0, 40000.0}) {
    EXPECT_EQ(vehicle::brake_capability(p, mass_kg, {}).emergency_mps2, 1.4);
    EXPECT_EQ(vehicle::brake_capability(p, mass_kg, {}).service_mps2, 1.2);
  }
}

TEST(BrakeCapability, Eq9DiffersPerVehicleByLoad) {
  const config::Scenario s =
      config::load_scenario(kSource / "scenarios" / "three_vehicle_ifom.yaml");
  const double g = s.environment.gravity_mps2;
  // The reference vehicles with equipment limits of 29 / 32 kN (the file sets none).
  const auto braking = [&s](const std::string &id, double speed_mps) {
    const config::ScenarioVehicle &v = s.vehicle(id);
    config::VehicleParams limited = v.params;
    limited.service_brake_max_force_N = 29000.0;
    limited.emergency_brake_max_force_N = 32000.0;
    const config::VehicleParams loaded =
        vehicle::at_mass(limited, limited.empty_mass_kg + v.load_kg, s.environment);
    return formation::BrakingState{speed_mps, loaded.emergency_brake_idle_time_s,
                                   loaded.emergency_brake_deceleration_mps2, 0.0};
  };
  const double l_safe_m = s.controller.safety_margin_m;
  const double v_mps = 20.0;
  // Same speeds, level track, same idle times: behind V1, V2 (same capability) needs
  // only L_safe; V3 (heavier, lower capability) needs v^2/2 (1/a_3 - 1/a_1) more.
  const double d12_m =
      formation::minimum_safe_distance_m(braking("V1", v_mps), braking("V2", v_mps), l_safe_m, g);
  const double d13_m =
      formation::minimum_safe_distance_m(braking("V1", v_mps), braking("V3", v_mps), l_safe_m, g);
  EXPECT_NEAR(d12_m, l_safe_m, 1e-9);
  const double a3_mps2 = 32000.0 / 25920.0;
  EXPECT_NEAR(d13_m, l_safe_m + 0.5 * v_mps * v_mps * (1.0 / a3_mps2 - 1.0 / 1.4), 1e-9);
  EXPECT_GT(d13_m - d12_m, 15.0); // 19.1 m at 20 m/s
  // The other way round the heavy vehicle ahead stops later: less distance is needed.
  const double d31_m =
      formation::minimum_safe_distance_m(braking("V3", v_mps), braking("V1", v_mps), l_safe_m, g);
  EXPECT_NEAR(d31_m, 2.0 * l_safe_m - d13_m, 1e-9);
}

} // namespace
