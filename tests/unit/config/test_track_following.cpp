// Unit tier: a vehicle's front follows the switches as they lie (track_following.hpp).
#include "ifom/common/track_following.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace {

using ifom::follow_track;
using ifom::SwitchLie;

// MAIN with a depot track DEPOT beside it on the same chainage: W1 at 1100 m (30 m)
// leads into it (junction at 1130 m), W2 at 1470 m leads out of it back onto MAIN.
ifom::config::Line depot_line() {
  using namespace ifom::config;
  Line line;
  line.id = "test";
  line.main_track_id = "MAIN";
  line.length_m = 3000.0;
  line.tracks = {{"MAIN", TrackKind::main, 3000.0, ""}, {"DEPOT", TrackKind::depot, 340.0, "W1"}};
  line.routes = {
      {"W1-UP", "MAIN", "MAIN", {{"W1", false}}, {}, 1100.0, 1100.0, 1100.0, 1130.0},
      {"W1-DEPOT", "MAIN", "DEPOT", {{"W1", true}}, {}, 1100.0, 1130.0, 1130.0, 1130.0},
      {"W2-UP", "MAIN", "MAIN", {{"W2", false}}, {}, 1470.0, 1470.0, 1470.0, 1500.0},
      {"W2-OUT", "DEPOT", "MAIN", {{"W2", true}}, {}, 1470.0, 1470.0, 1470.0, 1500.0},
  };
  return line;
}

TEST(TrackFollowing, StaysOnTheMainTrackThroughSwitchesLyingNormal) {
  const auto line = depot_line();
  const auto move = follow_track(line, "MAIN", 1000.0, 1600.0, {});
  EXPECT_EQ(move.track_id, "MAIN");
  EXPECT_EQ(move.fault, "");
}

TEST(TrackFollowing, TakesTheDepotTrackAtTheJunctionWhenTheSwitchLiesReverse) {
  const auto line = depot_line();
  const std::map<std::string, SwitchLie> lies{{"W1", SwitchLie::reverse}};
  // In the switch area, before the junction: still on MAIN.
  auto move = follow_track(line, "MAIN", 1090.0, 1120.0, lies);
  EXPECT_EQ(move.track_id, "MAIN");
  EXPECT_EQ(move.fault, "");
  move = follow_track(line, "MAIN", 1120.0, 1130.5, lies);
  EXPECT_EQ(move.track_id, "DEPOT");
  EXPECT_EQ(move.fault, "");
  // On the depot track, W2 lying normal: it may not leave there (set against it).
  move = follow_track(line, "DEPOT", 1460.0, 1471.0, lies);
  EXPECT_EQ(move.track_id, "DEPOT");
  EXPECT_NE(move.fault.find("set against it"), std::string::npos) << move.fault;
}

TEST(TrackFollowing, LeavesTheDepotTrackThroughTheExitSwitch) {
  const auto line = depot_line();
  const std::map<std::string, SwitchLie> lies{{"W2", SwitchLie::reverse}};
  const auto move = follow_track(line, "DEPOT", 1460.0, 1480.0, lies);
  EXPECT_EQ(move.track_id, "MAIN");
  EXPECT_EQ(move.fault, "");
  // A main-line vehicle trailing W2 while it lies reverse: set against it.
  const auto trailing = follow_track(line, "MAIN", 1460.0, 1480.0, lies);
  EXPECT_EQ(trailing.track_id, "MAIN");
  EXPECT_NE(trailing.fault.find("set against it"), std::string::npos) << trailing.fault;
}

TEST(TrackFollowing, AMovingSwitchUnderTheFrontIsAFault) {
  const auto line = depot_line();
  const std::map<std::string, SwitchLie> lies{{"W1", SwitchLie::moving}};
  const auto move = follow_track(line, "MAIN", 1099.0, 1101.0, lies);
  EXPECT_EQ(move.track_id, "MAIN");
  EXPECT_EQ(move.fault, "passed switch W1 while it was moving");
}

TEST(TrackFollowing, ARouteThatChangesChainageCannotBeFollowed) {
  auto line = depot_line();
  line.routes[1].join_m = 0.0; // a side track with its own chainage from 0
  const std::map<std::string, SwitchLie> lies{{"W1", SwitchLie::reverse}};
  const auto move = follow_track(line, "MAIN", 1125.0, 1131.0, lies);
  EXPECT_EQ(move.track_id, "MAIN");
  EXPECT_NE(move.fault.find("W1-DEPOT"), std::string::npos) << move.fault;
}

} // namespace
