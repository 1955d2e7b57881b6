// Unit tier: the wayside across the wrap of a two-track line's circuit
// (data/lines/two_track_line.yaml, 6080 m): the OC's section occupancy of a vehicle
// whose rear is still in LOOP-A, its movement authority beyond the last switch of a lap
// (on to the first switch of the next), route setting on the next lap, and the ATS's
// train describer at a station just beyond the wrap.
#include "ifom/ats/supervision.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/oc/interlocking.hpp"
#include "ifom/oc/occupancy.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace ifom;
using ifom::test::kSource;
constexpr double kWaysideVehicleLength_m = 13.5;

class Wayside : public testing::Test {
protected:
  Wayside() : line(config::load_line(kSource / "data/lines/two_track_line.yaml")) {}
  config::Line line;
};

bool occupied_by(const std::vector<oc::SectionStatus> &sections, const std::string &id,
                 const std::string &vehicle) {
  const auto s = std::find_if(sections.begin(), sections.end(),
                              [&](const oc::SectionStatus &x) { return x.section_id == id; });
  return s != sections.end() &&
         std::find(s->vehicles.begin(), s->vehicles.end(), vehicle) != s->vehicles.end();
}

TEST_F(Wayside, AVehicleAcrossTheWrapOccupiesLoopAAndTheFirstSection) {
  oc::Occupancy occupancy(line);
  occupancy.update({{"V1", "MAIN", 5.0 - kWaysideVehicleLength_m, 5.0}});
  EXPECT_TRUE(occupied_by(occupancy.sections(), "MAIN-01", "V1"));
  EXPECT_TRUE(occupied_by(occupancy.sections(), "MAIN-LOOP-A", "V1"));
  occupancy.update({{"V1", "MAIN", 20.0 - kWaysideVehicleLength_m, 20.0}});
  EXPECT_TRUE(occupied_by(occupancy.sections(), "MAIN-01", "V1"));
  EXPECT_FALSE(occupied_by(occupancy.sections(), "MAIN-LOOP-A", "V1"));
}

TEST_F(Wayside, AuthorityBeyondTheLastSwitchReachesTheFirstSwitchOfTheNextLap) {
  oc::Interlocking interlocking(line, {"V1"});
  // Past W4 on DOWN: the next danger point is W1 (entry 1100 m) on the next lap.
  const auto changes =
      interlocking.step(0.2, {{"V1", "MAIN", 4700.0 - kWaysideVehicleLength_m, 4700.0}}, {});
  ASSERT_EQ(changes.authorities.size(), 1u);
  const oc::Authority &a = changes.authorities[0];
  EXPECT_EQ(a.track_id, "MAIN");
  EXPECT_DOUBLE_EQ(a.limit_m, 6080.0 + 1100.0 - line.authority_margin_m);
  // The VOBC's distance to it, from a front in LOOP-A and from one beyond the wrap.
  EXPECT_DOUBLE_EQ(*oc::distance_to_limit_m(line, "MAIN", 6000.0, a), 1180.0 - 5.0);
  EXPECT_DOUBLE_EQ(*oc::distance_to_limit_m(line, "MAIN", 100.0, a), 1000.0 - 5.0);
  // Into the depot from the second lap (the front's running chainage is lifted by a lap):
  // to W1-DEPOT-U's junction at 1130 m, then along DEPOT-U from its start to the limit.
  const oc::Authority into_depot{"V1", "DEPOT-U", 1465.0};
  EXPECT_DOUBLE_EQ(
      oc::distance_to_limit_m(line, "MAIN", 6080.0 + 1000.0, into_depot).value_or(-1.0),
      (1130.0 - 1000.0) + (1465.0 - 1130.0));
  EXPECT_DOUBLE_EQ(*oc::distance_to_limit_m(line, "MAIN", 1000.0, into_depot), 465.0);
  // Past the junction on the main track: the way in is a lap ahead.
  EXPECT_DOUBLE_EQ(
      oc::distance_to_limit_m(line, "MAIN", 6080.0 + 1200.0, into_depot).value_or(-1.0),
      (6080.0 - 70.0) + (1465.0 - 1130.0));
  // Before W4 the limit is W4's entry on this lap.
  oc::Interlocking before(line, {"V1"});
  const auto first =
      before.step(0.2, {{"V1", "MAIN", 4500.0 - kWaysideVehicleLength_m, 4500.0}}, {});
  EXPECT_DOUBLE_EQ(first.authorities[0].limit_m, 4570.0 - 5.0);
}

TEST_F(Wayside, ARouteSetAndPassedOnOneLapIsSetAgainOnTheNext) {
  oc::Interlocking interlocking(line, {"V1"});
  const double dt_s = 0.2;
  auto changes = interlocking.step(dt_s, {{"V1", "MAIN", 900.0 - kWaysideVehicleLength_m, 900.0}},
                                   {{"W1-UP", "V1", oc::RouteAction::set, "MAIN", "MAIN"}});
  EXPECT_EQ(interlocking.route_state("W1-UP"), oc::RouteState::set_and_locked);
  // The rear clear of W1's section: released.
  interlocking.step(dt_s, {{"V1", "MAIN", 1140.0, 1140.0 + kWaysideVehicleLength_m}}, {});
  EXPECT_EQ(interlocking.route_state("W1-UP"), oc::RouteState::released);
  // A lap on, in front of W1 again: the authority ends short of it until it is set.
  changes = interlocking.step(dt_s, {{"V1", "MAIN", 900.0 - kWaysideVehicleLength_m, 900.0}}, {});
  ASSERT_FALSE(changes.authorities.empty());
  EXPECT_DOUBLE_EQ(changes.authorities.back().limit_m, 1100.0 - 5.0);
  changes = interlocking.step(dt_s, {{"V1", "MAIN", 900.0 - kWaysideVehicleLength_m, 900.0}},
                              {{"W1-UP", "V1", oc::RouteAction::set, "MAIN", "MAIN"}});
  EXPECT_EQ(interlocking.route_state("W1-UP"), oc::RouteState::set_and_locked);
  EXPECT_GT(interlocking.authority("V1")->limit_m, 1100.0);
}

TEST_F(Wayside, TheDescriberSeesAnArrivalJustBeyondTheWrapAndItsStoppingError) {
  config::Line near_wrap = line;
  // A station whose stopping point is 1 m beyond chainage 0; the vehicle stops 1.5 m
  // short of it, still in LOOP-A.
  near_wrap.stations.insert(near_wrap.stations.begin(), {"Z", "Zero", 1.0, 1.0, 30.0});
  ats::TrainDescriber describer(near_wrap);
  describer.update("V1", 0, 5000.0, 10.0);
  const auto events = describer.update("V1", 1, 6079.5, 0.0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].station_id, "Z");
  EXPECT_NEAR(events[0].stopping_error_m, -1.5, 1e-9);
}

} // namespace
