// Unit tier: the ATS's route planner (which route it asks the OC for, when, how often)
// on a hand-built line, and in a closed loop with the OC's interlocking.
#include "ifom/ats/route_planner.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/oc/interlocking.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using ifom::ats::PlannedRequest;
using ifom::ats::PlannedRouteState;
using ifom::ats::PlannedVehicle;
using ifom::ats::RoutePlanner;
using ifom::ats::TrackedRoute;

constexpr double kDistance_m = 200.0; // request distance of the tests [m]
constexpr double kRetry_s = 2.0;      // retry time of the tests [s]

ifom::config::Track track(const std::string &id, ifom::config::TrackKind kind, double length_m,
                          const std::string &via_switch) {
  ifom::config::Track t;
  t.id = id;
  t.kind = kind;
  t.length_m = length_m;
  t.via_switch = via_switch;
  return t;
}

ifom::config::Route route(const std::string &id, const std::string &from, const std::string &to,
                          const std::string &switch_id, bool reverse, const std::string &section,
                          double entry_m, double leave_m, double join_m, double exit_m) {
  ifom::config::Route r;
  r.id = id;
  r.from_track = from;
  r.to_track = to;
  r.switches = {{switch_id, reverse}};
  r.sections = {section};
  r.entry_m = entry_m;
  r.leave_m = leave_m;
  r.join_m = join_m;
  r.exit_m = exit_m;
  return r;
}

// MAIN 0..2000 m. W1 at 1100 m (30 m): through W1-UP, diverging W1-DEPOT-U onto DEPOT-U
// (leaves MAIN at 1130, joins DEPOT-U at 1130: the depot track runs beside the main track
// on its chainage, 1130..1470). W2 at 1470 m (30 m): through W2-UP; W2-OUT from DEPOT-U
// (entry 1470) onto MAIN at 1500. Throw time 4 s, margin 5 m.
ifom::config::Line planner_line() {
  using namespace ifom::config;
  Line line;
  line.id = "test";
  line.main_track_id = "MAIN";
  line.length_m = 2000.0;
  line.tracks = {track("MAIN", TrackKind::main, 2000.0, ""),
                 track("DEPOT-U", TrackKind::depot, 1470.0, "W1")};
  Switch w1;
  w1.id = "W1";
  w1.position_m = 1100.0;
  w1.length_m = 30.0;
  w1.reverse_track = "DEPOT-U";
  w1.throw_time_s = 4.0;
  Switch w2 = w1;
  w2.id = "W2";
  w2.position_m = 1470.0;
  line.switches = {w1, w2};
  line.sections = {{"M1", "MAIN", 0.0, 1090.0},    {"M-W1", "MAIN", 1090.0, 1160.0},
                   {"M2", "MAIN", 1160.0, 1460.0}, {"M-W2", "MAIN", 1460.0, 1530.0},
                   {"M3", "MAIN", 1530.0, 2000.0}, {"D1", "DEPOT-U", 1130.0, 1470.0}};
  line.authority_margin_m = 5.0;
  line.routes = {
      route("W1-UP", "MAIN", "MAIN", "W1", false, "M-W1", 1100.0, 1100.0, 1100.0, 1160.0),
      route("W1-DEPOT-U", "MAIN", "DEPOT-U", "W1", true, "M-W1", 1100.0, 1130.0, 1130.0, 1150.0),
      route("W2-UP", "MAIN", "MAIN", "W2", false, "M-W2", 1470.0, 1470.0, 1470.0, 1530.0),
      route("W2-OUT", "DEPOT-U", "MAIN", "W2", true, "M-W2", 1470.0, 1500.0, 1500.0, 1530.0),
  };
  return line;
}

// A vehicle with a run on MAIN to 1900 m.
PlannedVehicle on_main(const std::string &id, double front_m) {
  PlannedVehicle v;
  v.id = id;
  v.track_id = "MAIN";
  v.front_m = front_m;
  v.speed_mps = 10.0;
  v.moving_on = true;
  v.destination_track = "MAIN";
  v.destination_m = 1900.0;
  return v;
}

PlannedVehicle to_depot(const std::string &id, double front_m) {
  PlannedVehicle v = on_main(id, front_m);
  v.destination_track = "DEPOT-U";
  v.destination_m = 1300.0;
  return v;
}

PlannedRequest request(const std::string &route_id, const std::string &vehicle_id,
                       const std::string &from, const std::string &to) {
  return {route_id, vehicle_id, from, to};
}

TEST(RoutePlanner, AsksAtTheRequestDistanceAndNotBefore) {
  RoutePlanner planner(planner_line(), kDistance_m, kRetry_s);
  EXPECT_TRUE(planner.step(0.0, {on_main("V1", 899.0)}).empty()); // 201 m before W1
  EXPECT_TRUE(planner.tracked().empty());
  const auto sent = planner.step(0.5, {on_main("V1", 900.0)}); // 200 m: at the distance
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0], request("W1-UP", "V1", "MAIN", "MAIN"));
  ASSERT_EQ(planner.tracked().size(), 1u);
  EXPECT_EQ(planner.tracked()[0].state, TrackedRoute::State::asked);
}

TEST(RoutePlanner, AFrontStandingAtTheEntryStillAsks) {
  RoutePlanner planner(planner_line(), kDistance_m, kRetry_s);
  EXPECT_EQ(planner.step(0.0, {on_main("V1", 1100.0)}),
            std::vector<PlannedRequest>{request("W1-UP", "V1", "MAIN", "MAIN")});
  RoutePlanner past(planner_line(), 1000.0, kRetry_s);
  // Just beyond W1's entry: the next entry ahead is W2.
  EXPECT_EQ(past.step(0.0, {on_main("V1", 1100.5)}),
            std::vector<PlannedRequest>{request("W2-UP", "V1", "MAIN", "MAIN")});
}

TEST(RoutePlanner, AsksForEveryEntryAlongItsWayWithinTheDistance) {
  RoutePlanner planner(planner_line(), 1000.0, kRetry_s); // both W1 and W2 within the distance
  EXPECT_EQ(planner.step(0.0, {on_main("V1", 900.0)}),
            (std::vector<PlannedRequest>{request("W1-UP", "V1", "MAIN", "MAIN"),
                                         request("W2-UP", "V1", "MAIN", "MAIN")}));
  EXPECT_TRUE(planner.step(0.5, {on_main("V1", 905.0)}).empty());
  // Into the depot: its way goes on along DEPOT-U, whose exit W2-OUT lies beyond its
  // stabling point (1300 m): W1-DEPOT-U only.
  RoutePlanner depot(planner_line(), 1000.0, kRetry_s);
  EXPECT_EQ(depot.step(0.0, {to_depot("V2", 900.0)}),
            std::vector<PlannedRequest>{request("W1-DEPOT-U", "V2", "MAIN", "DEPOT-U")});
  // Out of the depot onto MAIN and on through nothing else: W2-OUT only.
  PlannedVehicle out = on_main("V3", 1300.0);
  out.track_id = "DEPOT-U";
  EXPECT_EQ(depot.step(0.0, {out}),
            std::vector<PlannedRequest>{request("W2-OUT", "V3", "DEPOT-U", "MAIN")});
}

TEST(RoutePlanner, ChoosesTheThroughOrTheDivergingRouteByDestination) {
  RoutePlanner planner(planner_line(), kDistance_m, kRetry_s);
  const auto sent = planner.step(0.0, {on_main("V1", 1000.0), to_depot("V2", 1000.0)});
  EXPECT_EQ(sent, (std::vector<PlannedRequest>{request("W1-UP", "V1", "MAIN", "MAIN"),
                                               request("W1-DEPOT-U", "V2", "MAIN", "DEPOT-U")}));
}

TEST(RoutePlanner, AVehicleBehindOneGoingAnotherWayWaitsUntilThatOneHasPassedTheEntry) {
  RoutePlanner planner(planner_line(), kDistance_m, kRetry_s);
  // V2 runs through, V1 behind it goes into the depot: only V2 asks.
  EXPECT_EQ(planner.step(0.0, {to_depot("V1", 1000.0), on_main("V2", 1050.0)}),
            std::vector<PlannedRequest>{request("W1-UP", "V2", "MAIN", "MAIN")});
  EXPECT_TRUE(planner.step(0.5, {to_depot("V1", 1010.0), on_main("V2", 1099.0)}).empty());
  // V2's front past the entry: V1 asks.
  EXPECT_EQ(planner.step(1.0, {to_depot("V1", 1020.0), on_main("V2", 1101.0)}),
            std::vector<PlannedRequest>{request("W1-DEPOT-U", "V1", "MAIN", "DEPOT-U")});
  // Members of one formation taking the same route ask together.
  RoutePlanner together(planner_line(), kDistance_m, kRetry_s);
  EXPECT_EQ(together.step(0.0, {on_main("V1", 1000.0), on_main("V2", 1050.0)}),
            (std::vector<PlannedRequest>{request("W1-UP", "V1", "MAIN", "MAIN"),
                                         request("W1-UP", "V2", "MAIN", "MAIN")}));
}

TEST(RoutePlanner, FromTheDepotTrackAsksTheExitRoute) {
  RoutePlanner planner(planner_line(), kDistance_m, kRetry_s);
  PlannedVehicle out = on_main("V1", 1300.0); // dispatched from the depot to MAIN 1900
  out.track_id = "DEPOT-U";
  PlannedVehicle other = out; // a destination no route at W2 leads to: onto the main track
  other.id = "V2";
  other.destination_track = "TURNBACK";
  EXPECT_EQ(planner.step(0.0, {out, other}),
            (std::vector<PlannedRequest>{request("W2-OUT", "V1", "DEPOT-U", "MAIN"),
                                         request("W2-OUT", "V2", "DEPOT-U", "MAIN")}));
}

TEST(RoutePlanner, NoRequestWhenTheDestinationLiesBeforeTheEntry) {
  RoutePlanner planner(planner_line(), kDistance_m, kRetry_s);
  PlannedVehicle stops = on_main("V1", 950.0);
  stops.destination_m = 1050.0; // a stop on MAIN before W1
  PlannedVehicle in_depot = to_depot("V2", 1200.0);
  in_depot.track_id = "DEPOT-U"; // on DEPOT-U, stops at 1300 before W2-OUT's entry
  in_depot.front_m = 1290.0;
  EXPECT_TRUE(planner.step(0.0, {stops, in_depot}).empty());
  stops.destination_m = 1100.0; // at the entry itself: it must reach the switch's start
  EXPECT_EQ(planner.step(0.5, {stops, in_depot}),
            std::vector<PlannedRequest>{request("W1-UP", "V1", "MAIN", "MAIN")});
}

TEST(RoutePlanner, NoRequestWithoutARun) {
  RoutePlanner planner(planner_line(), kDistance_m, kRetry_s);
  PlannedVehicle parked = on_main("V1", 1000.0);
  parked.moving_on = false;
  EXPECT_TRUE(planner.step(0.0, {parked}).empty());
  parked.moving_on = true; // dispatched
  EXPECT_EQ(planner.step(0.5, {parked}),
            std::vector<PlannedRequest>{request("W1-UP", "V1", "MAIN", "MAIN")});
}

TEST(RoutePlanner, AsksOnceOnly) {
  RoutePlanner planner(planner_line(), kDistance_m, kRetry_s);
  EXPECT_EQ(planner.step(0.0, {on_main("V1", 950.0)}).size(), 1u);
  EXPECT_TRUE(planner.step(0.5, {on_main("V1", 955.0)}).empty()); // no answer yet
  planner.on_status("W1-UP", "V1", PlannedRouteState::requested, 0.5);
  EXPECT_TRUE(planner.step(10.0, {on_main("V1", 960.0)}).empty());
  planner.on_status("W1-UP", "V1", PlannedRouteState::set_and_locked, 10.0);
  EXPECT_TRUE(planner.step(20.0, {on_main("V1", 1000.0)}).empty());
  EXPECT_TRUE(planner.step(30.0, {on_main("V1", 1095.0)}).empty());
  ASSERT_EQ(planner.tracked().size(), 1u);
  EXPECT_EQ(planner.tracked()[0].state, TrackedRoute::State::set_and_locked);
}

TEST(RoutePlanner, RetriesAfterARefusalOnlyAfterTheRetryTime) {
  RoutePlanner planner(planner_line(), kDistance_m, kRetry_s);
  const PlannedVehicle v = to_depot("V1", 1095.0); // waiting at its authority
  EXPECT_EQ(planner.step(10.0, {v}).size(), 1u);
  planner.on_status("W1-DEPOT-U", "V1", PlannedRouteState::refused, 10.0);
  ASSERT_EQ(planner.tracked().size(), 1u);
  EXPECT_EQ(planner.tracked()[0].state, TrackedRoute::State::waiting_retry);
  EXPECT_DOUBLE_EQ(planner.tracked()[0].retry_at_s, 12.0);
  EXPECT_TRUE(planner.step(10.5, {v}).empty());
  EXPECT_TRUE(planner.step(11.99, {v}).empty());
  EXPECT_EQ(planner.step(12.0, {v}),
            std::vector<PlannedRequest>{request("W1-DEPOT-U", "V1", "MAIN", "DEPOT-U")});
  EXPECT_TRUE(planner.step(12.5, {v}).empty()); // asked again once
  EXPECT_TRUE(planner.step(20.0, {v}).empty()); // no new refusal: no new request
  planner.on_status("W1-DEPOT-U", "V1", PlannedRouteState::refused, 20.0);
  EXPECT_TRUE(planner.step(21.5, {v}).empty());
  EXPECT_EQ(planner.step(22.0, {v}).size(), 1u);
}

TEST(RoutePlanner, AReleaseBeforePassingAsksAgainAfterTheRetryTime) {
  RoutePlanner planner(planner_line(), kDistance_m, kRetry_s);
  EXPECT_EQ(planner.step(0.0, {on_main("V1", 1000.0)}).size(), 1u);
  planner.on_status("W1-UP", "V1", PlannedRouteState::set_and_locked, 1.0);
  planner.on_status("W1-UP", "V1", PlannedRouteState::released, 5.0);
  EXPECT_TRUE(planner.step(6.5, {on_main("V1", 1050.0)}).empty());
  EXPECT_EQ(planner.step(7.0, {on_main("V1", 1060.0)}),
            std::vector<PlannedRequest>{request("W1-UP", "V1", "MAIN", "MAIN")});
}

TEST(RoutePlanner, ForgetsAfterPassingAndAsksAgainOnTheNextApproach) {
  RoutePlanner planner(planner_line(), kDistance_m, kRetry_s);
  EXPECT_EQ(planner.step(0.0, {on_main("V1", 1000.0)}).size(), 1u);
  planner.on_status("W1-UP", "V1", PlannedRouteState::set_and_locked, 0.5);
  EXPECT_TRUE(planner.step(10.0, {on_main("V1", 1101.0)}).empty()); // passed W1's entry
  EXPECT_TRUE(planner.tracked().empty());
  // The OC's automatic release after the pass is about a forgotten route: ignored.
  planner.on_status("W1-UP", "V1", PlannedRouteState::released, 12.0);
  EXPECT_TRUE(planner.tracked().empty());
  EXPECT_TRUE(planner.step(20.0, {on_main("V1", 1200.0)}).empty()); // 270 m before W2
  EXPECT_EQ(planner.step(30.0, {on_main("V1", 1300.0)}),
            std::vector<PlannedRequest>{request("W2-UP", "V1", "MAIN", "MAIN")});
  planner.on_status("W2-UP", "V1", PlannedRouteState::set_and_locked, 30.5);
  EXPECT_TRUE(planner.step(40.0, {on_main("V1", 1600.0)}).empty()); // no entry ahead
  EXPECT_TRUE(planner.tracked().empty());
  // Another lap: W1 again.
  EXPECT_EQ(planner.step(200.0, {on_main("V1", 1000.0)}),
            std::vector<PlannedRequest>{request("W1-UP", "V1", "MAIN", "MAIN")});
}

TEST(RoutePlanner, ADivergingVehicleBeforeItsJunctionAsksNothingBeyondIt) {
  RoutePlanner planner(planner_line(), 400.0, kRetry_s);
  EXPECT_EQ(planner.step(0.0, {to_depot("V1", 1000.0)}).size(), 1u);
  planner.on_status("W1-DEPOT-U", "V1", PlannedRouteState::set_and_locked, 0.5);
  // Past the entry, before the junction at 1130: still on MAIN, W2 is 360 m ahead. A
  // through vehicle there asks for W2-UP; the one leaving for the depot does not.
  EXPECT_EQ(planner.step(10.0, {to_depot("V1", 1110.0), on_main("V2", 1110.0)}),
            std::vector<PlannedRequest>{request("W2-UP", "V2", "MAIN", "MAIN")});
  ASSERT_EQ(planner.tracked().size(), 2u);
  EXPECT_EQ(planner.tracked()[0].route_id, "W1-DEPOT-U");
  PlannedVehicle joined = to_depot("V1", 1135.0);
  joined.track_id = "DEPOT-U"; // on the depot track, stops at 1300 before W2-OUT
  EXPECT_TRUE(planner.step(12.0, {joined}).empty());
  ASSERT_EQ(planner.tracked().size(), 1u); // V1's route forgotten, V2's W2-UP kept
  EXPECT_EQ(planner.tracked()[0].vehicle_id, "V2");
}

TEST(RoutePlanner, SeveralVehiclesInOneStepComeInIdOrder) {
  RoutePlanner planner(planner_line(), kDistance_m, kRetry_s);
  PlannedVehicle v10 = on_main("V10", 1400.0);
  PlannedVehicle v2 = to_depot("V2", 1000.0); // beside V1 (rule 4 does not hold it)
  PlannedVehicle v1 = on_main("V1", 1000.0);
  PlannedVehicle far = on_main("V0", 100.0);    // too far from any entry
  PlannedVehicle twice = on_main("V1", 1300.0); // V1 listed again: its first entry counts
  const auto sent = planner.step(0.0, {v10, v2, far, v1, twice});
  EXPECT_EQ(sent, (std::vector<PlannedRequest>{request("W1-UP", "V1", "MAIN", "MAIN"),
                                               request("W2-UP", "V10", "MAIN", "MAIN"),
                                               request("W1-DEPOT-U", "V2", "MAIN", "DEPOT-U")}));
}

TEST(RoutePlanner, NotesAnEntryWithoutARouteToTakeOncePerApproach) {
  auto line = planner_line();
  line.routes.pop_back(); // no W2-OUT: nothing leads off DEPOT-U...
  line.routes.push_back(
      route("W2-X", "DEPOT-U", "SIDING", "W2", true, "M-W2", 1470.0, 1500.0, 0.0, 0.0));
  RoutePlanner planner(line, kDistance_m, kRetry_s);
  PlannedVehicle out = on_main("V1", 1300.0); // ...to MAIN
  out.track_id = "DEPOT-U";
  EXPECT_TRUE(planner.step(0.0, {out}).empty());
  ASSERT_EQ(planner.notes().size(), 1u);
  EXPECT_NE(planner.notes()[0].find("V1: no route at 1470 m on DEPOT-U"), std::string::npos);
  EXPECT_TRUE(planner.step(0.5, {out}).empty());
  EXPECT_TRUE(planner.notes().empty());
}

TEST(RoutePlanner, RefusesANegativeDistanceOrRetryTime) {
  EXPECT_THROW(RoutePlanner(planner_line(), -1.0, kRetry_s), std::invalid_argument);
  EXPECT_THROW(RoutePlanner(planner_line(), kDistance_m, -0.5), std::invalid_argument);
}

// Closed loop with the OC's interlocking: V1 runs into the depot, V2 behind it runs
// through both switches. V2's request for W1-UP is refused while W1 is locked for V1's
// W1-DEPOT-U; it waits at its authority and asks again until V1 has passed. Without the
// planner's requests both would stand 5 m before W1.
TEST(RoutePlanner, WithTheInterlockingEveryVehicleReachesItsDestination) {
  const auto line = planner_line();
  constexpr double kOcStep_s = 0.5;
  constexpr double kVehicleLength_m = 20.0;
  RoutePlanner planner(line, 150.0, 1.0);
  ifom::oc::Interlocking oc(line, {"V1", "V2", "V3"});
  // V3 leaves the depot through W2 (once V2 has passed it) for 1800 m on MAIN: its
  // authority must reach beyond W2, whose through route begins where it joins MAIN.
  PlannedVehicle v3 = on_main("V3", 1460.0);
  v3.track_id = "DEPOT-U";
  v3.destination_m = 1800.0;
  std::vector<PlannedVehicle> fleet = {to_depot("V1", 900.0), on_main("V2", 850.0), v3};
  int refusals = 0;
  std::map<std::string, int> asked; // requests per vehicle
  for (int k = 0; k < 1200; ++k) {
    const double t_s = k * kOcStep_s;
    for (auto &v : fleet) {
      v.moving_on = !(v.track_id == v.destination_track && v.front_m >= v.destination_m - 1e-9);
    }
    const auto sent = planner.step(t_s, fleet);
    std::vector<ifom::oc::RouteRequest> requests;
    for (const auto &r : sent) {
      requests.push_back(
          {r.route_id, r.vehicle_id, ifom::oc::RouteAction::set, r.from_track, r.to_track});
      ++asked[r.vehicle_id];
    }
    std::vector<ifom::oc::VehicleExtent> extents;
    for (const auto &v : fleet) {
      extents.push_back({v.id, v.track_id, v.front_m - kVehicleLength_m, v.front_m});
    }
    const auto changes = oc.step(k == 0 ? 0.0 : kOcStep_s, extents, requests);
    for (const auto &event : changes.routes) {
      using ifom::oc::RouteState;
      const PlannedRouteState state =
          event.state == RouteState::requested        ? PlannedRouteState::requested
          : event.state == RouteState::set_and_locked ? PlannedRouteState::set_and_locked
          : event.state == RouteState::refused        ? PlannedRouteState::refused
                                                      : PlannedRouteState::released;
      refusals += event.state == RouteState::refused ? 1 : 0;
      planner.on_status(event.route_id, event.vehicle_id, state, t_s);
    }
    for (auto &v : fleet) { // move on, within the authority and up to the destination
      const auto authority = oc.authority(v.id);
      ASSERT_TRUE(authority.has_value());
      const auto to_go = ifom::oc::distance_to_limit_m(line, v.track_id, v.front_m, *authority);
      ASSERT_TRUE(to_go.has_value());
      double step_m = std::clamp(*to_go, 0.0, v.speed_mps * kOcStep_s);
      if (v.track_id == v.destination_track) {
        step_m = std::min(step_m, std::max(0.0, v.destination_m - v.front_m));
      }
      v.front_m += step_m;
      for (const auto &r : line.routes) { // over a junction onto the authority's track
        if (authority->track_id != v.track_id && r.from_track == v.track_id &&
            r.to_track == authority->track_id && v.front_m > r.leave_m) {
          v.track_id = r.to_track;
          v.front_m = r.join_m + (v.front_m - r.leave_m);
          break;
        }
      }
    }
  }
  EXPECT_EQ(fleet[0].track_id, "DEPOT-U");
  EXPECT_DOUBLE_EQ(fleet[0].front_m, 1300.0);
  EXPECT_EQ(fleet[1].track_id, "MAIN");
  EXPECT_DOUBLE_EQ(fleet[1].front_m, 1900.0);
  EXPECT_EQ(fleet[2].track_id, "MAIN");
  EXPECT_DOUBLE_EQ(fleet[2].front_m, 1800.0);
  EXPECT_GE(refusals, 1);             // V2 waited for W1
  EXPECT_EQ(asked["V1"], 1);          // W1-DEPOT-U, granted at once
  EXPECT_GE(asked["V2"], 3);          // W1-UP (refused, asked again) and W2-UP
  for (const auto &r : line.routes) { // every route released after its pass
    EXPECT_EQ(oc.route_state(r.id), ifom::oc::RouteState::released) << r.id;
  }
  EXPECT_TRUE(planner.tracked().empty());
}

// On the two-track line the route out of a depot track joins the main track where the
// through route over the same switch begins (W2-OUT and W2-UP at 1470 m): the vehicle's
// way and its authority go on beyond that switch, not to its own through route.
TEST(RoutePlanner, OutOfTheDepotTheWayAndTheAuthorityGoOnBeyondTheExitSwitch) {
  const auto line = ifom::config::load_line(IFOM_SOURCE_DIR "/data/lines/two_track_line.yaml");
  PlannedVehicle p1 = on_main("P1", 1460.0);
  p1.track_id = "DEPOT-U";
  p1.destination_m = 1800.0;
  RoutePlanner planner(line, 600.0, kRetry_s);
  EXPECT_EQ(planner.step(0.0, {p1}),
            std::vector<PlannedRequest>{request("W2-OUT", "P1", "DEPOT-U", "MAIN")});
  ifom::oc::Interlocking oc(line, {"P1"});
  const std::vector<ifom::oc::VehicleExtent> at_rest{{"P1", "DEPOT-U", 1446.5, 1460.0}};
  oc.step(0.0, at_rest, {{"W2-OUT", "P1", ifom::oc::RouteAction::set, "DEPOT-U", "MAIN"}});
  for (int k = 0; k < 40; ++k) { // the 15 s throw
    oc.step(0.5, at_rest, {});
  }
  ASSERT_EQ(oc.route_state("W2-OUT"), ifom::oc::RouteState::set_and_locked);
  const auto authority = oc.authority("P1");
  ASSERT_TRUE(authority.has_value());
  EXPECT_EQ(authority->track_id, "MAIN");
  EXPECT_DOUBLE_EQ(authority->limit_m, 4200.0 - 5.0); // before W3, the next switch
}

} // namespace
