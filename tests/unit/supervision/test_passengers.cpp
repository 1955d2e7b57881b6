// The passenger model on the shipped service plan and two-track line: arrivals by Kp and
// station weights, alighting by the destination split, boarding up to the free capacity
// and the doors' flow, dwell within the plan's bounds, loads, waiting times, and the two
// conservation laws at every step of a long randomised sequence.
#include "ifom/ats/passengers.hpp"

#include "ifom/common/scenario_loader.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

namespace ifom::ats {
namespace {

using ifom::test::kSource;

struct Fixture {
  config::Line line = config::load_line(kSource / "data/lines/two_track_line.yaml");
  config::ServicePlan plan =
      config::load_service_plan(kSource / "data/service/two_track_morning.yaml", line);
  static constexpr double c_ref_pph = 1000.0; // data/supervision/ats_default.yaml
};

double as_double(std::int64_t passengers) {
  return static_cast<double>(passengers);
}

// Arrivals over `seconds` of 1 s steps from t = 0, up only.
void arrivals_up(PassengerModel &model, double kp_up, int seconds) {
  for (int k = 1; k <= seconds; ++k) {
    model.arrive(k * 1.0, 1.0, kp_up, std::nullopt);
  }
}

// Bounds that do not bind: the passengers' own dwell.
config::ServiceBandDirection wide_bounds() {
  return {180.0, 0.0, 10000.0};
}

TEST(Passengers, ArrivalsFollowKpAndTheStationWeights) {
  const Fixture f;
  PassengerModel model(f.plan, f.line, Fixture::c_ref_pph);
  constexpr double dt_s = 0.01;
  for (int k = 1; k <= 360000; ++k) { // one hour
    model.arrive(k * dt_s, dt_s, 1.0, 0.5);
  }
  // Kp 1 x 1000 passengers/h over one hour, up weights A 4, B 3, C 2, D 0 (of 9); down
  // Kp 0.5: D 2, C 3, B 1, A 0 (of 6). A whole passenger at most per platform is still
  // accumulating.
  EXPECT_NEAR(as_double(model.waiting("A-up")), 1000.0 * 4 / 9, 1.0);
  EXPECT_NEAR(as_double(model.waiting("B-up")), 1000.0 * 3 / 9, 1.0);
  EXPECT_NEAR(as_double(model.waiting("C-up")), 1000.0 * 2 / 9, 1.0);
  EXPECT_EQ(model.waiting("D-up"), 0);
  EXPECT_NEAR(as_double(model.waiting("C-down")), 500.0 * 3 / 6, 1.0);
  EXPECT_EQ(model.waiting("A-down"), 0);
  EXPECT_EQ(model.arrived(), model.waiting());
}

TEST(Passengers, NoForecastNoArrivals) {
  const Fixture f;
  PassengerModel model(f.plan, f.line, Fixture::c_ref_pph);
  for (int k = 1; k <= 1000; ++k) {
    model.arrive(k * 1.0, 1.0, std::nullopt, 0.0);
  }
  EXPECT_EQ(model.arrived(), 0);
}

TEST(Passengers, AlightingFollowsTheDestinationSplit) {
  const Fixture f;
  PassengerModel model(f.plan, f.line, Fixture::c_ref_pph);
  arrivals_up(model, 0.5, 3600); // 222 at A-up
  const std::int64_t at_a = model.waiting("A-up");
  const auto a = model.stop("A-up", 3600.0, {"V1", "V2"}, wide_bounds());
  ASSERT_EQ(a.left_behind, 0);
  EXPECT_EQ(a.vehicles[0].boarded + a.vehicles[1].boarded, at_a);
  EXPECT_LE(std::abs(a.vehicles[0].boarded - a.vehicles[1].boarded), 1); // the most room first
  const std::int64_t v1 = model.on_board("V1");
  // B-up: alighting weights B 1, C 3, D 4: 1/8 of those on board alight.
  const auto b = model.stop("B-up", 3700.0, {"V1"}, wide_bounds());
  EXPECT_EQ(b.vehicles[0].alighted, std::llround(as_double(v1) / 8.0));
  // C-up: 3 / (3 + 4); D-up, the direction's last station: everybody.
  const std::int64_t at_c = model.on_board("V1");
  const auto c = model.stop("C-up", 3800.0, {"V1"}, wide_bounds());
  EXPECT_EQ(c.vehicles[0].alighted, std::llround(as_double(at_c) * 3.0 / 7.0));
  (void)model.stop("D-up", 3900.0, {"V1", "V2"}, wide_bounds());
  EXPECT_EQ(model.on_board("V1"), 0);
  EXPECT_EQ(model.on_board("V2"), 0);
  EXPECT_EQ(model.alighted(), model.boarded()); // with those who boarded at B and C
}

TEST(Passengers, AUnitLeavingServiceEmptiesAndTakesNobody) {
  const Fixture f;
  PassengerModel model(f.plan, f.line, Fixture::c_ref_pph);
  arrivals_up(model, 0.5, 3600);
  (void)model.stop("A-up", 3600.0, {"V1"}, wide_bounds());
  const std::int64_t aboard = model.on_board("V1");
  ASSERT_GT(aboard, 0);
  arrivals_up(model, 0.5, 60); // more wait at B-up
  const std::int64_t waiting_b = model.waiting("B-up");
  ASSERT_GT(waiting_b, 0);
  // B-up, the depot-side platform: every passenger off (not 1/8), none on.
  const auto b = model.stop("B-up", 3700.0, {"V1"}, wide_bounds(), true);
  EXPECT_EQ(b.vehicles[0].alighted, aboard);
  EXPECT_EQ(b.vehicles[0].boarded, 0);
  EXPECT_EQ(b.vehicles[0].on_board, 0);
  EXPECT_DOUBLE_EQ(b.vehicles[0].load_kg, 0.0);
  EXPECT_EQ(model.waiting("B-up"), waiting_b); // they wait for the next unit
  EXPECT_EQ(b.left_behind, waiting_b);
  // Conserved: arrived = boarded + waiting, boarded = alighted + on board.
  EXPECT_EQ(model.arrived(), model.boarded() + model.waiting());
  EXPECT_EQ(model.boarded(), model.alighted() + model.on_board());
  // The doors' flow: the dwell of a full alighting.
  EXPECT_DOUBLE_EQ(b.dwell_s, f.plan.params.door_overhead_s +
                                  as_double(aboard) / (f.plan.params.door_flow_pax_per_s *
                                                       f.plan.params.doors_per_vehicle));
}

TEST(Passengers, BoardingStopsAtTheFreeCapacityAndTheDoorsFlow) {
  const Fixture f;
  PassengerModel model(f.plan, f.line, Fixture::c_ref_pph);
  arrivals_up(model, 1.0, 3600); // 444 at A-up
  const std::int64_t before = model.waiting("A-up");
  // Capacity: 12 seated + 102 standing per vehicle.
  const auto full = model.stop("A-up", 3600.0, {"V1"}, wide_bounds());
  EXPECT_EQ(full.vehicles[0].boarded, 114);
  EXPECT_EQ(full.left_behind, before - 114);
  EXPECT_DOUBLE_EQ(full.vehicles[0].load_kg, 114 * 70.0);
  EXPECT_DOUBLE_EQ(full.dwell_s, 8.0 + 114 / 1.2); // overhead + 114 at 2 doors x 0.6/s
  // The peak band's dwell_max_s 50 s: 2 doors x 0.6/s x (50 - 8) s = 50.4, 50 per vehicle.
  const config::ServiceBandDirection peak = f.plan.bands[1].up;
  const auto limited = model.stop("A-up", 3700.0, {"V2", "V3"}, peak);
  EXPECT_EQ(limited.vehicles[0].boarded, 50);
  EXPECT_EQ(limited.vehicles[1].boarded, 50);
  EXPECT_EQ(limited.left_behind, before - 214);
  EXPECT_NEAR(limited.dwell_s, 8.0 + 50 / 1.2, 1e-12);
  EXPECT_EQ(model.record("A-up").left_behind, (before - 114) + (before - 214));
  // A full vehicle takes nobody; an empty stop dwells dwell_min_s.
  const auto none = model.stop("A-up", 3800.0, {"V1"}, peak);
  EXPECT_EQ(none.vehicles[0].boarded, 0);
  EXPECT_DOUBLE_EQ(none.dwell_s, peak.dwell_min_s);
}

TEST(Passengers, WaitingTimesAreRecordedPerStation) {
  const Fixture f;
  PassengerModel model(f.plan, f.line, Fixture::c_ref_pph);
  // 444 passengers/h at A-up: one about every 8.1 s over 100 s, all boarding at 100 s.
  arrivals_up(model, 1.0, 100);
  (void)model.stop("A-up", 100.0, {"V1"}, wide_bounds());
  const auto &waits = model.record("A-up").waits_s;
  ASSERT_EQ(static_cast<std::int64_t>(waits.size()), model.record("A-up").boarded);
  ASSERT_GE(waits.size(), 12u);
  EXPECT_NEAR(mean_wait_s(waits), 50.0, 5.0); // uniform arrivals over 100 s
  EXPECT_GT(percentile_95_wait_s(waits), 85.0);
  EXPECT_LE(percentile_95_wait_s(waits), 100.0);
  EXPECT_DOUBLE_EQ(
      percentile_95_wait_s({1.0,  2.0,  3.0,  4.0,  5.0,  6.0,  7.0,  8.0,  9.0,  10.0,
                            11.0, 12.0, 13.0, 14.0, 15.0, 16.0, 17.0, 18.0, 19.0, 20.0}),
      19.0);
  EXPECT_DOUBLE_EQ(mean_wait_s({}), 0.0);
}

TEST(Passengers, AnEarlyUnitIsHeldWithinTheBounds) {
  const config::ServiceBandDirection b{180.0, 20.0, 50.0};
  EXPECT_DOUBLE_EQ(held_dwell_s(25.0, 10.0, b), 35.0);
  EXPECT_DOUBLE_EQ(held_dwell_s(25.0, 60.0, b), 50.0);
  EXPECT_DOUBLE_EQ(held_dwell_s(25.0, -30.0, b), 25.0); // late: not held
}

TEST(Passengers, AreConservedAtEveryStepOfARandomisedDay) {
  const Fixture f;
  PassengerModel model(f.plan, f.line, Fixture::c_ref_pph);
  std::mt19937 random(15);
  std::uniform_real_distribution<double> kp(0.0, 3.0);
  std::uniform_real_distribution<double> dt_s(0.01, 20.0);
  std::uniform_int_distribution<std::size_t> station(0, f.line.stations.size() - 1);
  std::uniform_int_distribution<int> unit_size(1, 4);
  std::uniform_int_distribution<int> first_vehicle(0, 7);
  std::bernoulli_distribution stops(0.3);
  double now_s = 0.0;
  for (int step = 0; step < 20000; ++step) {
    const double dt = dt_s(random);
    now_s += dt;
    model.arrive(now_s, dt, kp(random), kp(random));
    if (stops(random)) {
      const config::ServiceBand &band = f.plan.bands[static_cast<std::size_t>(step) % 3];
      std::vector<std::string> unit;
      const int first = first_vehicle(random);
      for (int k = 0, n = unit_size(random); k < n; ++k) {
        unit.push_back("V" + std::to_string((first + k) % 8));
      }
      const auto result = model.stop(f.line.stations[station(random)].id, now_s, unit, band.up);
      ASSERT_GE(result.dwell_s, band.up.dwell_min_s);
      ASSERT_LE(result.dwell_s, band.up.dwell_max_s);
      for (const auto &v : result.vehicles) {
        ASSERT_LE(v.on_board, f.plan.params.capacity_pax()) << "step " << step;
        ASSERT_GE(v.on_board, 0) << "step " << step;
        ASSERT_DOUBLE_EQ(v.load_kg, as_double(v.on_board) * f.plan.params.mass_per_passenger_kg);
      }
    }
    ASSERT_EQ(model.arrived(), model.boarded() + model.waiting()) << "step " << step;
    ASSERT_EQ(model.boarded(), model.alighted() + model.on_board()) << "step " << step;
    for (const auto &s : f.line.stations) {
      const PlatformRecord &r = model.record(s.id);
      ASSERT_EQ(r.arrived, r.boarded + model.waiting(s.id)) << s.id << " step " << step;
      ASSERT_EQ(static_cast<std::int64_t>(r.waits_s.size()), r.boarded);
    }
  }
  EXPECT_GT(model.alighted(), 10000); // the sequence moved many passengers
  EXPECT_GT(model.record("A-up").left_behind, 0);
}

TEST(Passengers, RefusesWhatItCannotModel) {
  const Fixture f;
  EXPECT_THROW(PassengerModel(f.plan, f.line, 0.0), std::invalid_argument);
  config::ServicePlan missing = f.plan;
  missing.stations.pop_back();
  EXPECT_THROW(PassengerModel(missing, f.line, Fixture::c_ref_pph), std::invalid_argument);
  PassengerModel model(f.plan, f.line, Fixture::c_ref_pph);
  EXPECT_THROW(model.stop("Z-up", 0.0, {"V1"}, wide_bounds()), std::invalid_argument);
  EXPECT_THROW(model.stop("A-up", 0.0, {}, wide_bounds()), std::invalid_argument);
  EXPECT_THROW(model.arrive(0.0, 0.0, 1.0, 1.0), std::invalid_argument);
}

} // namespace
} // namespace ifom::ats
