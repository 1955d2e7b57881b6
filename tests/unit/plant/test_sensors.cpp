// Radar and odometry: geometry with zero noise, determinism of the noise.
#include "ifom/plant/sensors.hpp"

#include "test_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace ifom::plant {
namespace {

constexpr std::uint64_t kNoiseSeed = 42;
constexpr double kNoClosingSpeedNoise_mps = 0.0;

config::VehicleParams noisy_vehicle() {
  config::VehicleParams p = test::frictionless_vehicle();
  p.radar_noise_m = 0.1;
  p.odometry_noise_mps = 0.05;
  return p;
}

TEST(Radar, NearestVehicleAheadWithinRange) {
  Sensors sensors(test::frictionless_vehicle(), kNoiseSeed, kNoClosingSpeedNoise_mps);
  const std::vector<OtherVehicle> others = {
      {200.0, 9.0, 20.0}, // rear 180: gap 80
      {150.0, 8.0, 20.0}, // rear 130: gap 30, the nearest
      {90.0, 12.0, 20.0}, // behind
  };
  const RadarMeasurement m = sensors.radar(100.0, 10.0, others);
  EXPECT_TRUE(m.target);
  EXPECT_DOUBLE_EQ(m.gap_m, 30.0);
  EXPECT_DOUBLE_EQ(m.closing_speed_mps, 2.0); // 10 - 8
  EXPECT_DOUBLE_EQ(m.range_m, 150.0);
}

TEST(Radar, NoTargetBeyondRange) {
  Sensors sensors(test::frictionless_vehicle(), kNoiseSeed, kNoClosingSpeedNoise_mps);
  const RadarMeasurement m = sensors.radar(100.0, 10.0, {{300.0, 8.0, 20.0}}); // gap 180
  EXPECT_FALSE(m.target);
  EXPECT_EQ(m.gap_m, 0.0);
  EXPECT_EQ(m.closing_speed_mps, 0.0);
}

TEST(Radar, OverlapGivesNegativeGap) {
  Sensors sensors(test::frictionless_vehicle(), kNoiseSeed, kNoClosingSpeedNoise_mps);
  const RadarMeasurement m = sensors.radar(100.0, 10.0, {{110.0, 8.0, 20.0}}); // rear 90
  EXPECT_TRUE(m.target);
  EXPECT_DOUBLE_EQ(m.gap_m, -10.0);
}

TEST(Odometry, ExactWithoutNoiseAndZeroAtStandstill) {
  Sensors sensors(test::frictionless_vehicle(), kNoiseSeed, kNoClosingSpeedNoise_mps);
  OdometryMeasurement m = sensors.odometry(123.0, 4.5, 0.01);
  EXPECT_DOUBLE_EQ(m.position_m, 123.0);
  EXPECT_DOUBLE_EQ(m.speed_mps, 4.5);
  Sensors noisy(noisy_vehicle(), kNoiseSeed);
  m = noisy.odometry(123.0, 0.0, 0.01);
  EXPECT_EQ(m.speed_mps, 0.0);
  EXPECT_EQ(m.position_m, 123.0);
}

TEST(SensorNoise, SameSeedSameSequence) {
  Sensors a(noisy_vehicle(), kNoiseSeed);
  Sensors b(noisy_vehicle(), kNoiseSeed);
  const std::vector<OtherVehicle> others = {{150.0, 8.0, 20.0}};
  for (int i = 0; i < 100; ++i) {
    const RadarMeasurement ra = a.radar(100.0, 10.0, others);
    const RadarMeasurement rb = b.radar(100.0, 10.0, others);
    EXPECT_EQ(ra.gap_m, rb.gap_m);
    EXPECT_EQ(ra.closing_speed_mps, rb.closing_speed_mps);
    EXPECT_EQ(a.odometry(100.0, 10.0, 0.01).speed_mps, b.odometry(100.0, 10.0, 0.01).speed_mps);
  }
}

TEST(SensorNoise, DrawsDoNotDependOnTargetPresence) {
  Sensors with_target(noisy_vehicle(), kNoiseSeed);
  Sensors without_target(noisy_vehicle(), kNoiseSeed);
  for (int i = 0; i < 10; ++i) {
    with_target.radar(100.0, 10.0, {{150.0, 8.0, 20.0}});
    without_target.radar(100.0, 10.0, {});
  }
  EXPECT_EQ(with_target.odometry(100.0, 10.0, 0.01).speed_mps,
            without_target.odometry(100.0, 10.0, 0.01).speed_mps);
}

TEST(SensorNoise, DifferentVehiclesGetDifferentStreams) {
  EXPECT_NE(sensor_seed(7, 0), sensor_seed(7, 1));
  EXPECT_NE(sensor_seed(7, 0), sensor_seed(8, 0));
  EXPECT_EQ(sensor_seed(7, 3), sensor_seed(7, 3));
  Sensors a(noisy_vehicle(), sensor_seed(7, 0));
  Sensors b(noisy_vehicle(), sensor_seed(7, 1));
  EXPECT_NE(a.radar(100.0, 10.0, {{150.0, 8.0, 20.0}}).gap_m,
            b.radar(100.0, 10.0, {{150.0, 8.0, 20.0}}).gap_m);
}

TEST(SensorNoise, GapNoiseHasTheConfiguredSigma) {
  config::VehicleParams p = test::frictionless_vehicle();
  p.radar_noise_m = 1.0;
  Sensors sensors(p, kNoiseSeed);
  constexpr int kSamples = 20000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double e = sensors.radar(100.0, 10.0, {{150.0, 8.0, 20.0}}).gap_m - 30.0;
    sum += e;
    sum_sq += e * e;
  }
  const double mean = sum / kSamples;
  // standard error of the mean 1/sqrt(20000) = 0.007; of the sigma about 0.005
  EXPECT_NEAR(mean, 0.0, 0.03);
  EXPECT_NEAR(std::sqrt(sum_sq / kSamples - mean * mean), 1.0, 0.03);
}

// F1 = V1, V2, V3 and F2 = V5, V6; V4 runs alone.
TEST(RadarTargets, FollowerReadsTheMemberAheadOthersEveryVehicleOutsideTheirFormation) {
  config::Scenario scenario;
  for (const char *id : {"V1", "V2", "V3", "V4", "V5", "V6"}) {
    config::ScenarioVehicle v;
    v.id = id;
    scenario.vehicles.push_back(v);
  }
  scenario.formations = {{"F1", {"V1", "V2", "V3"}}, {"F2", {"V5", "V6"}}};
  using Ids = std::vector<std::string>;
  EXPECT_EQ(radar_targets(scenario, "V2"), Ids{"V1"});
  EXPECT_EQ(radar_targets(scenario, "V3"), Ids{"V2"});
  EXPECT_EQ(radar_targets(scenario, "V6"), Ids{"V5"});
  EXPECT_EQ(radar_targets(scenario, "V1"), (Ids{"V4", "V5", "V6"}));
  EXPECT_EQ(radar_targets(scenario, "V5"), (Ids{"V1", "V2", "V3", "V4"}));
  EXPECT_EQ(radar_targets(scenario, "V4"), (Ids{"V1", "V2", "V3", "V5", "V6"}));
  scenario.vehicles.resize(3);
  scenario.formations.resize(1);
  EXPECT_TRUE(radar_targets(scenario, "V1").empty()) << "a formation alone: no radar input";
}

} // namespace
} // namespace ifom::plant
