// Unit tier: the OC's interlocking (route locking rules, switch throws, movement
// authority) on a hand-built line, in simulated time.
#include "ifom/oc/interlocking.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using ifom::oc::Authority;
using ifom::oc::Interlocking;
using ifom::oc::RouteAction;
using ifom::oc::RouteEvent;
using ifom::oc::RouteRequest;
using ifom::oc::RouteState;
using ifom::oc::SwitchPosition;
using ifom::oc::SwitchReport;
using ifom::oc::VehicleExtent;

constexpr double kInterlockingVehicleLength_m = 20.0; // every test vehicle [m]
constexpr double kDt_s = 0.5;                         // step of the tests [s]

// MAIN 0..1000 m: W2 at 300 m (30 m) to DEPOT, W1 at 800 m (30 m) to TB; each switch in
// a section of its own (M2, M4). Throw times: W1 6 s, W2 4 s; margin 5 m.
ifom::config::Line interlocking_line() {
  using namespace ifom::config;
  Line line;
  line.id = "test";
  line.main_track_id = "MAIN";
  line.length_m = 1000.0;
  line.tracks = {{"MAIN", TrackKind::main, 1000.0, ""},
                 {"DEPOT", TrackKind::depot, 100.0, "W2"},
                 {"TB", TrackKind::turnback, 200.0, "W1"}};
  Switch w1;
  w1.id = "W1";
  w1.position_m = 800.0;
  w1.length_m = 30.0;
  w1.reverse_track = "TB";
  w1.throw_time_s = 6.0;
  Switch w2 = w1;
  w2.id = "W2";
  w2.position_m = 300.0;
  w2.reverse_track = "DEPOT";
  w2.throw_time_s = 4.0;
  line.switches = {w1, w2};
  line.sections = {{"M1", "MAIN", 0.0, 280.0},    {"M2", "MAIN", 280.0, 340.0},
                   {"M3", "MAIN", 340.0, 790.0},  {"M4", "MAIN", 790.0, 850.0},
                   {"M5", "MAIN", 850.0, 1000.0}, {"D1", "DEPOT", 0.0, 100.0},
                   {"TB1", "TB", 0.0, 200.0}};
  line.authority_margin_m = 5.0;
  line.routes = {
      {"W2-MAIN", "MAIN", "MAIN", {{"W2", false}}, {"M2"}, 300.0, 300.0, 300.0, 340.0},
      {"W2-DEPOT", "MAIN", "DEPOT", {{"W2", true}}, {"M2"}, 300.0, 330.0, 0.0, 0.0},
      {"W1-MAIN", "MAIN", "MAIN", {{"W1", false}}, {"M4"}, 800.0, 800.0, 800.0, 850.0},
      {"W1-TB", "MAIN", "TB", {{"W1", true}}, {"M4"}, 800.0, 830.0, 0.0, 0.0},
  };
  return line;
}

VehicleExtent on(const std::string &vehicle, const std::string &track, double front_m) {
  return {vehicle, track, front_m - kInterlockingVehicleLength_m, front_m};
}

RouteRequest set(const std::string &route, const std::string &vehicle) {
  return {route, vehicle, RouteAction::set, "", ""};
}

RouteRequest release(const std::string &route, const std::string &vehicle) {
  return {route, vehicle, RouteAction::release, "", ""};
}

const SwitchReport &switch_named(const Interlocking &il, const std::string &id) {
  for (const auto &sw : il.switches()) {
    if (sw.switch_id == id) {
      return sw;
    }
  }
  throw std::runtime_error("no switch " + id);
}

std::vector<RouteState> states(const std::vector<RouteEvent> &events) {
  std::vector<RouteState> out;
  for (const auto &e : events) {
    out.push_back(e.state);
  }
  return out;
}

class InterlockingTest : public testing::Test {
protected:
  InterlockingTest() : il(interlocking_line(), {"V1", "V2"}) {}

  // One step of kDt_s (0 for the first) with V1 (and V2 when given).
  Interlocking::Changes step(const std::vector<VehicleExtent> &extents,
                             const std::vector<RouteRequest> &requests = {}) {
    const double dt_s = first ? 0.0 : kDt_s;
    first = false;
    return il.step(dt_s, extents, requests);
  }

  Interlocking il;
  bool first{true};
};

TEST_F(InterlockingTest, FirstStepReportsEverySwitchAndTheAuthorityShortOfTheFirstSwitch) {
  const auto changes = step({on("V1", "MAIN", 100.0)});
  ASSERT_EQ(changes.switches.size(), 2u);
  for (const auto &sw : changes.switches) {
    EXPECT_EQ(sw.position, SwitchPosition::normal);
    EXPECT_FALSE(sw.locked);
    EXPECT_TRUE(sw.locked_for_route.empty());
    EXPECT_FALSE(sw.occupied);
  }
  ASSERT_EQ(changes.authorities.size(), 1u);
  EXPECT_EQ(changes.authorities[0], (Authority{"V1", "MAIN", 295.0})); // W2 at 300 m - 5 m
  EXPECT_TRUE(changes.routes.empty());
  // Nothing changed: nothing reported (the OC publishes on change only).
  const auto again = step({on("V1", "MAIN", 100.0)});
  EXPECT_TRUE(again.switches.empty());
  EXPECT_TRUE(again.authorities.empty());
}

TEST_F(InterlockingTest, RouteWithItsSwitchInPlaceIsSetAndLockedAtOnce) {
  step({on("V1", "MAIN", 100.0)});
  const auto changes = step({on("V1", "MAIN", 100.0)}, {set("W2-MAIN", "V1")});
  EXPECT_EQ(states(changes.routes),
            (std::vector<RouteState>{RouteState::requested, RouteState::set_and_locked}));
  EXPECT_EQ(changes.routes[1].vehicle_id, "V1");
  EXPECT_EQ(il.route_state("W2-MAIN"), RouteState::set_and_locked);
  EXPECT_EQ(il.route_vehicles("W2-MAIN"), std::vector<std::string>{"V1"});
  const auto &w2 = switch_named(il, "W2");
  EXPECT_EQ(w2.position, SwitchPosition::normal);
  EXPECT_TRUE(w2.locked);
  EXPECT_EQ(w2.locked_for_route, "W2-MAIN");
  ASSERT_EQ(changes.switches.size(), 1u);
  EXPECT_EQ(changes.switches[0].switch_id, "W2");
  // A repeated request answers the state in force and changes nothing.
  const auto repeat = step({on("V1", "MAIN", 100.0)}, {set("W2-MAIN", "V1")});
  EXPECT_EQ(states(repeat.routes), std::vector<RouteState>{RouteState::set_and_locked});
  EXPECT_TRUE(repeat.switches.empty());
}

TEST_F(InterlockingTest, SwitchMovesForItsThrowTimeThenTheRouteIsLocked) {
  step({on("V1", "MAIN", 100.0)});
  const auto requested = step({on("V1", "MAIN", 100.0)}, {set("W1-TB", "V1")});
  EXPECT_EQ(states(requested.routes), std::vector<RouteState>{RouteState::requested});
  EXPECT_EQ(switch_named(il, "W1").position, SwitchPosition::moving);
  EXPECT_FALSE(switch_named(il, "W1").locked);
  EXPECT_EQ(switch_named(il, "W1").locked_for_route, "W1-TB");
  // 6 s throw at 0.5 s per step: still moving after 11 steps (5.5 s), in place at 12.
  for (int k = 1; k <= 11; ++k) {
    const auto changes = step({on("V1", "MAIN", 100.0)});
    EXPECT_TRUE(changes.routes.empty()) << "step " << k;
    EXPECT_EQ(switch_named(il, "W1").position, SwitchPosition::moving) << "step " << k;
  }
  EXPECT_EQ(il.route_state("W1-TB"), RouteState::requested);
  const auto locked = step({on("V1", "MAIN", 100.0)});
  EXPECT_EQ(states(locked.routes), std::vector<RouteState>{RouteState::set_and_locked});
  const auto &w1 = switch_named(il, "W1");
  EXPECT_EQ(w1.position, SwitchPosition::reverse);
  EXPECT_TRUE(w1.locked);
  ASSERT_EQ(locked.switches.size(), 1u);
  EXPECT_EQ(locked.switches[0], w1);
}

TEST_F(InterlockingTest, OccupiedSwitchNeverStartsMoving) {
  // V2 stands on W1 (800..830 m).
  const std::vector<VehicleExtent> fleet{on("V1", "MAIN", 100.0), on("V2", "MAIN", 815.0)};
  step(fleet);
  EXPECT_TRUE(switch_named(il, "W1").occupied);
  const auto refused = step(fleet, {set("W1-TB", "V1")});
  ASSERT_EQ(refused.routes.size(), 1u);
  EXPECT_EQ(refused.routes[0].state, RouteState::refused);
  EXPECT_EQ(refused.routes[0].reason, "switch W1 is occupied by V2 and not reverse");
  for (int k = 0; k < 20; ++k) {
    step(fleet);
    EXPECT_EQ(switch_named(il, "W1").position, SwitchPosition::normal);
  }
  EXPECT_EQ(il.route_state("W1-TB"), RouteState::released);
  // Occupied but already in the position the route needs: nothing moves, so it is set.
  const auto in_place = step(fleet, {set("W1-MAIN", "V1")});
  EXPECT_EQ(states(in_place.routes),
            (std::vector<RouteState>{RouteState::requested, RouteState::set_and_locked}));
}

TEST_F(InterlockingTest, LockedSwitchNeverMovesForAnotherRoute) {
  const std::vector<VehicleExtent> fleet{on("V1", "MAIN", 100.0), on("V2", "MAIN", 600.0)};
  step(fleet, {set("W1-MAIN", "V1")});
  const auto refused = step(fleet, {set("W1-TB", "V2")});
  ASSERT_EQ(refused.routes.size(), 1u);
  EXPECT_EQ(refused.routes[0].state, RouteState::refused);
  EXPECT_EQ(refused.routes[0].vehicle_id, "V2");
  EXPECT_EQ(refused.routes[0].reason, "switch W1 is locked for route W1-MAIN (V1)");
  for (int k = 0; k < 20; ++k) {
    step(fleet);
    EXPECT_EQ(switch_named(il, "W1").position, SwitchPosition::normal);
    EXPECT_TRUE(switch_named(il, "W1").locked);
  }
}

TEST_F(InterlockingTest, SwitchMovingForARequestedRouteIsHeldByIt) {
  const std::vector<VehicleExtent> fleet{on("V1", "MAIN", 100.0), on("V2", "MAIN", 600.0)};
  step(fleet, {set("W1-TB", "V1")});
  const auto refused = step(fleet, {set("W1-MAIN", "V2")});
  EXPECT_EQ(refused.routes[0].reason, "switch W1 is locked for route W1-TB (V1)");
}

TEST_F(InterlockingTest, RouteSharingASectionWithASetRouteIsRefused) {
  auto line = interlocking_line();
  line.routes[0].sections.push_back("M3"); // W2-MAIN and W1-MAIN both cover M3
  line.routes[2].sections.push_back("M3");
  Interlocking shared(line, {"V1", "V2"});
  const std::vector<VehicleExtent> fleet{on("V1", "MAIN", 100.0), on("V2", "MAIN", 600.0)};
  shared.step(0.0, fleet, {set("W2-MAIN", "V1")});
  const auto changes = shared.step(kDt_s, fleet, {set("W1-MAIN", "V2")});
  ASSERT_EQ(changes.routes.size(), 1u);
  EXPECT_EQ(changes.routes[0].state, RouteState::refused);
  EXPECT_EQ(changes.routes[0].reason, "conflicting route W2-MAIN (V1) holds section M3");
  EXPECT_EQ(shared.route_state("W1-MAIN"), RouteState::released);
}

TEST_F(InterlockingTest, ReleaseOnRequestFreesTheSwitch) {
  step({on("V1", "MAIN", 100.0)}, {set("W2-MAIN", "V1")});
  const auto changes = step({on("V1", "MAIN", 100.0)}, {release("W2-MAIN", "V1")});
  ASSERT_EQ(changes.routes.size(), 1u);
  EXPECT_EQ(changes.routes[0].state, RouteState::released);
  EXPECT_EQ(il.route_state("W2-MAIN"), RouteState::released);
  EXPECT_FALSE(switch_named(il, "W2").locked);
  EXPECT_TRUE(switch_named(il, "W2").locked_for_route.empty());
  ASSERT_EQ(changes.authorities.size(), 1u); // withdrawn to short of W2 again
  EXPECT_DOUBLE_EQ(changes.authorities[0].limit_m, 295.0);
}

TEST_F(InterlockingTest, ReleaseRefusedWhileTheVehicleIsInTheRouteOrForAnother) {
  step({on("V1", "MAIN", 290.0)}, {set("W2-MAIN", "V1")});
  const auto inside = step({on("V1", "MAIN", 290.0)}, {release("W2-MAIN", "V1")});
  ASSERT_EQ(inside.routes.size(), 1u);
  EXPECT_EQ(inside.routes[0].state, RouteState::refused);
  EXPECT_EQ(inside.routes[0].reason, "vehicle V1 occupies route section M2");
  const auto other = step({on("V1", "MAIN", 290.0)}, {release("W2-MAIN", "V2")});
  EXPECT_EQ(other.routes[0].reason, "route is held for V1, not V2");
  const auto free_route = step({on("V1", "MAIN", 290.0)}, {release("W1-MAIN", "V1")});
  EXPECT_EQ(free_route.routes[0].reason, "route is not set");
  EXPECT_EQ(il.route_state("W2-MAIN"), RouteState::set_and_locked);
}

TEST_F(InterlockingTest, RouteReleasesItselfOnceTheRearIsClearOfItsLastSection) {
  step({on("V1", "MAIN", 290.0)}, {set("W2-MAIN", "V1")});
  // Rear at 339.5 m: still inside M2 (280..340 m).
  auto changes = step({on("V1", "MAIN", 359.5)});
  EXPECT_TRUE(changes.routes.empty());
  EXPECT_EQ(il.route_state("W2-MAIN"), RouteState::set_and_locked);
  changes = step({on("V1", "MAIN", 360.0)});
  ASSERT_EQ(changes.routes.size(), 1u);
  EXPECT_EQ(changes.routes[0].state, RouteState::released);
  EXPECT_EQ(changes.routes[0].reason, "vehicle V1 passed (rear beyond 340 m on MAIN)");
  EXPECT_FALSE(switch_named(il, "W2").locked);
}

TEST_F(InterlockingTest, DivergingRouteHoldsItsSwitchUntilTheRearIsOnTheSideTrack) {
  step({on("V1", "MAIN", 700.0)}, {set("W1-TB", "V1")});
  for (int k = 0; k < 12; ++k) { // 6 s throw
    step({on("V1", "MAIN", 700.0)});
  }
  ASSERT_EQ(il.route_state("W1-TB"), RouteState::set_and_locked);
  // Front 5 m into TB: the rear 15 m is still on MAIN over the end of W1.
  auto changes = step({on("V1", "TB", 5.0)});
  EXPECT_TRUE(changes.routes.empty());
  EXPECT_TRUE(switch_named(il, "W1").occupied);
  const auto refused = step({on("V1", "TB", 5.0)}, {release("W1-TB", "V1")});
  EXPECT_EQ(refused.routes[0].reason, "vehicle V1 occupies route section M4");
  changes = step({on("V1", "TB", 20.0)});
  ASSERT_EQ(changes.routes.size(), 1u);
  EXPECT_EQ(changes.routes[0].state, RouteState::released);
  EXPECT_FALSE(switch_named(il, "W1").occupied);
  EXPECT_EQ(switch_named(il, "W1").position, SwitchPosition::reverse);
  EXPECT_FALSE(switch_named(il, "W1").locked);
}

TEST_F(InterlockingTest, AuthorityStopsShortOfEverySwitchNotLockedForTheVehicle) {
  step({on("V1", "MAIN", 100.0), on("V2", "MAIN", 50.0)});
  EXPECT_DOUBLE_EQ(il.authority("V1")->limit_m, 295.0);
  // W2 locked for V1: its authority reaches short of W1; V2's does not change.
  auto changes = step({on("V1", "MAIN", 100.0), on("V2", "MAIN", 50.0)}, {set("W2-MAIN", "V1")});
  ASSERT_EQ(changes.authorities.size(), 1u);
  EXPECT_EQ(changes.authorities[0], (Authority{"V1", "MAIN", 795.0}));
  EXPECT_DOUBLE_EQ(il.authority("V2")->limit_m, 295.0);
  // W1 reverse for V1: beyond the junction, to the end of TB less the margin, once the
  // switch is locked (not while it moves).
  step({on("V1", "MAIN", 100.0), on("V2", "MAIN", 50.0)}, {set("W1-TB", "V1")});
  EXPECT_DOUBLE_EQ(il.authority("V1")->limit_m, 795.0);
  for (int k = 0; k < 12; ++k) {
    step({on("V1", "MAIN", 100.0), on("V2", "MAIN", 50.0)});
  }
  const Authority into_tb{"V1", "TB", 195.0};
  EXPECT_EQ(*il.authority("V1"), into_tb);
  const auto line = interlocking_line();
  EXPECT_DOUBLE_EQ(*ifom::oc::distance_to_limit_m(line, "MAIN", 100.0, into_tb),
                   (830.0 - 100.0) + 195.0);
  EXPECT_FALSE(ifom::oc::distance_to_limit_m(line, "DEPOT", 10.0, into_tb).has_value());
  // Committed between the entry and the junction: still into TB.
  step({on("V1", "MAIN", 810.0), on("V2", "MAIN", 50.0)});
  EXPECT_EQ(*il.authority("V1"), into_tb);
}

TEST_F(InterlockingTest, AuthorityReachesTheTrackEndLessTheMarginWhenEverySwitchIsLocked) {
  step({on("V1", "MAIN", 100.0)}, {set("W2-MAIN", "V1"), set("W1-MAIN", "V1")});
  EXPECT_EQ(*il.authority("V1"), (Authority{"V1", "MAIN", 995.0}));
  // In W2's section (from 280 m) the route cannot be taken away: release refused, the
  // authority stays; short of the section it is released and the authority withdrawn.
  auto changes = step({on("V1", "MAIN", 297.0)}, {release("W2-MAIN", "V1")});
  EXPECT_EQ(changes.routes[0].state, RouteState::refused);
  EXPECT_DOUBLE_EQ(il.authority("V1")->limit_m, 995.0);
  changes = step({on("V1", "MAIN", 275.0)}, {release("W2-MAIN", "V1")});
  EXPECT_EQ(changes.routes[0].state, RouteState::released);
  EXPECT_DOUBLE_EQ(il.authority("V1")->limit_m, 295.0);
}

TEST_F(InterlockingTest, BadRequestsAreRefusedWithAReason) {
  step({on("V1", "MAIN", 100.0)});
  const auto changes =
      step({on("V1", "MAIN", 100.0)}, {set("W9-MAIN", "V1"),
                                       set("W1-MAIN", "V9"),
                                       {"W1-TB", "V1", RouteAction::set, "MAIN", "DEPOT"}});
  ASSERT_EQ(changes.routes.size(), 3u);
  EXPECT_EQ(changes.routes[0].state, RouteState::refused);
  EXPECT_EQ(changes.routes[0].reason, "unknown route 'W9-MAIN'");
  EXPECT_EQ(changes.routes[1].state, RouteState::refused);
  EXPECT_EQ(changes.routes[1].reason, "unknown vehicle 'V9'");
  EXPECT_EQ(changes.routes[2].state, RouteState::refused);
  EXPECT_EQ(changes.routes[2].reason, "route runs MAIN to TB, not MAIN to DEPOT");
  EXPECT_TRUE(changes.switches.empty());
  EXPECT_EQ(il.route_state("W1-MAIN"), RouteState::released);
  EXPECT_EQ(il.route_state("W1-TB"), RouteState::released);
}

TEST_F(InterlockingTest, ReleasedSwitchFinishesItsThrowBeforeAnotherRouteMayMoveIt) {
  const std::vector<VehicleExtent> fleet{on("V1", "MAIN", 100.0), on("V2", "MAIN", 600.0)};
  step(fleet, {set("W1-TB", "V1")});
  const auto released = step(fleet, {release("W1-TB", "V1")});
  EXPECT_EQ(released.routes[0].state, RouteState::released);
  EXPECT_EQ(switch_named(il, "W1").position, SwitchPosition::moving);
  EXPECT_TRUE(switch_named(il, "W1").locked_for_route.empty());
  const auto refused = step(fleet, {set("W1-MAIN", "V2")});
  EXPECT_EQ(refused.routes[0].reason, "switch W1 is moving to reverse");
  for (int k = 0; k < 10; ++k) { // 0.5 s + 0.5 s + 10 x 0.5 s = 6 s
    step(fleet);
  }
  EXPECT_EQ(switch_named(il, "W1").position, SwitchPosition::reverse);
  const auto back = step(fleet, {set("W1-MAIN", "V2")});
  EXPECT_EQ(states(back.routes), std::vector<RouteState>{RouteState::requested});
  EXPECT_EQ(switch_named(il, "W1").position, SwitchPosition::moving);
}

// A formation's members (or vehicles following each other) share a route: each asks
// for it, and it stays locked until the last of them has passed.
TEST_F(InterlockingTest, RouteHeldForSeveralVehiclesIsReleasedWhenTheLastHasPassed) {
  step({on("V1", "MAIN", 290.0), on("V2", "MAIN", 265.0)}, {set("W2-MAIN", "V1")});
  EXPECT_DOUBLE_EQ(il.authority("V2")->limit_m, 295.0);
  auto changes = step({on("V1", "MAIN", 290.0), on("V2", "MAIN", 265.0)}, {set("W2-MAIN", "V2")});
  ASSERT_EQ(changes.routes.size(), 1u);
  EXPECT_EQ(changes.routes[0].vehicle_id, "V2");
  EXPECT_EQ(changes.routes[0].state, RouteState::set_and_locked);
  EXPECT_EQ(il.route_vehicles("W2-MAIN"), (std::vector<std::string>{"V1", "V2"}));
  EXPECT_DOUBLE_EQ(il.authority("V2")->limit_m, 795.0);
  // V1 has passed: released for V1 only; W2 stays locked for V2, which is on it.
  changes = step({on("V1", "MAIN", 365.0), on("V2", "MAIN", 340.0)});
  ASSERT_EQ(changes.routes.size(), 1u);
  EXPECT_EQ(changes.routes[0].vehicle_id, "V1");
  EXPECT_EQ(changes.routes[0].state, RouteState::released);
  EXPECT_EQ(il.route_state("W2-MAIN"), RouteState::set_and_locked);
  EXPECT_TRUE(switch_named(il, "W2").locked);
  EXPECT_DOUBLE_EQ(il.authority("V1")->limit_m, 795.0); // past W2: short of W1
  const auto refused =
      step({on("V1", "MAIN", 365.0), on("V2", "MAIN", 340.0)}, {set("W2-DEPOT", "V1")});
  EXPECT_EQ(refused.routes[0].reason, "switch W2 is locked for route W2-MAIN (V2)");
  changes = step({on("V1", "MAIN", 385.0), on("V2", "MAIN", 360.0)});
  ASSERT_EQ(changes.routes.size(), 1u);
  EXPECT_EQ(changes.routes[0].vehicle_id, "V2");
  EXPECT_EQ(il.route_state("W2-MAIN"), RouteState::released);
  EXPECT_FALSE(switch_named(il, "W2").locked);
}

// A front at a switch's start without a route there: the limit is behind it (stop).
TEST_F(InterlockingTest, FrontAtASwitchWithoutItsRouteHasItsLimitBehindIt) {
  step({on("V1", "MAIN", 300.0)});
  EXPECT_EQ(*il.authority("V1"), (Authority{"V1", "MAIN", 295.0}));
  step({on("V1", "MAIN", 300.0)}, {set("W2-MAIN", "V1")});
  EXPECT_EQ(*il.authority("V1"), (Authority{"V1", "MAIN", 795.0}));
}

} // namespace

// A depot track beside the main track in the main track's chainage (start_m 330, to
// 430 m), entered through W2: the authority on it ends at its end (start_m + length_m)
// less the margin, and a route out of it at its end is a danger point like any other.
TEST(InterlockingSideTrack, AuthorityOnASideTrackWithItsOwnChainageEndsAtItsEnd) {
  auto line = interlocking_line();
  line.tracks[1].start_m = 330.0; // DEPOT [330, 430]
  line.sections[5] = {"D1", "DEPOT", 330.0, 430.0};
  for (auto &route : line.routes) {
    if (route.id == "W2-DEPOT") {
      route.join_m = route.exit_m = 330.0;
    }
  }
  Interlocking il(line, {"V1"});
  il.step(0.0, {on("V1", "MAIN", 100.0)}, {set("W2-DEPOT", "V1")});
  for (int k = 0; k < 8; ++k) { // W2 throws in 4 s
    il.step(kDt_s, {on("V1", "MAIN", 100.0)}, {});
  }
  EXPECT_EQ(il.route_state("W2-DEPOT"), RouteState::set_and_locked);
  const Authority into_depot{"V1", "DEPOT", 425.0};
  EXPECT_EQ(*il.authority("V1"), into_depot);
  EXPECT_DOUBLE_EQ(*ifom::oc::distance_to_limit_m(line, "MAIN", 100.0, into_depot),
                   (330.0 - 100.0) + (425.0 - 330.0));
  // On the depot track (its chainage alongside the main track's) it stays there.
  il.step(kDt_s, {on("V1", "DEPOT", 360.0)}, {});
  EXPECT_EQ(*il.authority("V1"), into_depot);

  // A route out of the depot track at its end (the exit switch on MAIN at join_m):
  // not set, the authority ends the margin before its entry.
  line.routes.push_back(
      {"W1-OUT", "DEPOT", "MAIN", {{"W1", true}}, {"M4"}, 420.0, 430.0, 800.0, 850.0});
  Interlocking out(line, {"V1"});
  out.step(0.0, {on("V1", "DEPOT", 360.0)}, {});
  EXPECT_EQ(*out.authority("V1"), (Authority{"V1", "DEPOT", 415.0}));
}
