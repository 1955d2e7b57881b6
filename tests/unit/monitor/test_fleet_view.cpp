// The monitor's core (tools/monitor/core): the fleet table from hand-made samples of the
// reference scenario (F1 = V1, V2, V3 on the reference line, straddle_short 16000 kg
// empty) and of the two-track day, without DDS.
#include "ifom/common/scenario_loader.hpp"
#include "ifom/monitor/fleet_view.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using namespace ifom;
using monitor::EventLine;
using monitor::FleetView;
using monitor::ParticipantStatus;
using monitor::RunState;
using monitor::VehicleReading;

const std::filesystem::path kScenarios = std::filesystem::path(IFOM_SOURCE_DIR) / "scenarios";

const config::Scenario &reference() {
  static const config::Scenario scenario =
      config::load_scenario(kScenarios / "three_vehicle_ifom.yaml");
  return scenario;
}

VehicleReading reading(const std::string &id, std::uint32_t step, double position_m,
                       double speed_mps, double mass_kg, const std::string &track = "MAIN",
                       std::uint32_t lap = 0) {
  return {id, step, step * 0.01, track, position_m, speed_mps, mass_kg, lap};
}

ats::OperationOrder order(const std::string &id, std::uint32_t revision, ats::Mode mode,
                          std::uint8_t place) {
  ats::OperationOrder o;
  o.vehicle_id = id;
  o.revision = revision;
  o.mode = mode;
  if (mode == ats::Mode::ifom) {
    o.formation_id = "F1";
    o.position_in_formation = place;
    o.formation_size = 3;
  }
  o.destination_station = "B";
  return o;
}

ParticipantStatus status(const std::string &name, ParticipantStatus::State state,
                         std::uint32_t step, const std::string &detail = "") {
  return {name, state, step, 13500, step * 0.01, detail};
}

TEST(FleetView, RowsShowModePlaceStationSpeedAndLoadFromTheLatestSamples) {
  FleetView view(reference());
  view.on_order(order("V2", 1, ats::Mode::ifom, 1));
  view.on_state(reading("V1", 2000, 812.25, 11.5, 17500.0));
  view.on_state(reading("V2", 0, 178.0, 0.0, 20000.0)); // on A's platform [160, 200] m
  view.on_state(reading("V2", 2000, 790.0, 11.4, 20000.0, "MAIN", 2));
  view.on_state(reading("V2", 1980, 780.0, 11.3, 20000.0)); // older: ignored

  const auto rows = view.rows();
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].vehicle_id, "V1");
  EXPECT_EQ(rows[0].mode, "-"); // no order yet
  EXPECT_DOUBLE_EQ(*rows[0].position_m, 812.25);
  EXPECT_DOUBLE_EQ(*rows[0].load_kg, 1500.0);
  const auto &v2 = rows[1];
  EXPECT_EQ(v2.mode, "IFOM");
  EXPECT_EQ(v2.formation, "F1 2/3");
  EXPECT_EQ(v2.destination, "B");
  EXPECT_EQ(v2.track, "MAIN");
  EXPECT_DOUBLE_EQ(*v2.position_m, 790.0);
  EXPECT_EQ(v2.station, "-");
  EXPECT_DOUBLE_EQ(*v2.speed_mps, 11.4);
  EXPECT_DOUBLE_EQ(*v2.load_kg, 4000.0);
  EXPECT_DOUBLE_EQ(*v2.sim_time_s, 20.0);
  EXPECT_EQ(v2.lap, "2");
  EXPECT_EQ(rows[2].lap, "-"); // no state yet
  EXPECT_FALSE(rows[2].position_m.has_value());
  EXPECT_EQ(view.unseen_vehicles(), std::vector<std::string>{"V3"});
  const auto missing = view.missing();
  EXPECT_NE(std::find(missing.begin(), missing.end(), "V3 state"), missing.end());
  EXPECT_NE(std::find(missing.begin(), missing.end(), "V1 order"), missing.end()); // no order yet
}

TEST(FleetView, StationIsThePlatformTheFrontStandsAtWithTheArrivalCapture) {
  FleetView view(reference());                             // B: platform [1760, 1800] m
  view.on_state(reading("V1", 100, 1803.0, 0.0, 17500.0)); // 3 m beyond: still at B
  view.on_state(reading("V2", 100, 1760.0, 0.0, 20000.0)); // the platform's start
  view.on_state(reading("V3", 100, 1759.0, 0.0, 24000.0)); // behind it
  const auto rows = view.rows();
  EXPECT_EQ(rows[0].station, "B");
  EXPECT_EQ(rows[1].station, "B");
  EXPECT_EQ(rows[2].station, "-");
}

TEST(FleetView, TheOrderWithTheHighestRevisionHoldsAndTheMarkerIsIgnored) {
  FleetView view(reference());
  view.on_order(order("V3", 2, ats::Mode::svom, 0));
  view.on_order(order("V3", 1, ats::Mode::ifom, 2)); // older revision
  view.on_order(order("*", 9, ats::Mode::inactive, 0));
  const auto rows = view.rows();
  EXPECT_EQ(rows[2].mode, "SVOM");
  EXPECT_EQ(rows[2].formation, "-");
  EXPECT_EQ(view.rows().size(), 3u);
}

// --once prints only a complete snapshot: every vehicle's state and order and, with
// supervision (three_vehicle_ifom has it), the ATS's first capacity judgment.
TEST(FleetView, ASnapshotIsCompleteWithEveryStateOrderAndTheCapacity) {
  ASSERT_TRUE(reference().supervision.has_value());
  FleetView view(reference());
  EXPECT_EQ(view.missing().size(), 7u); // 3 states, 3 orders, the capacity
  for (const char *id : {"V1", "V2", "V3"}) {
    view.on_state(reading(id, 0, 200.0, 0.0, 17500.0));
    view.on_order(order(id, 1, ats::Mode::svom, 0));
  }
  EXPECT_EQ(view.missing(), std::vector<std::string>{"capacity"});
  ats::CapacityRecord up;
  up.direction = ats::Direction::up;
  view.on_capacity(up);
  EXPECT_TRUE(view.missing().empty());
}

TEST(FleetView, RenderShowsTheTableKpKcPerDirectionAndTheLatestEventsInTimeOrder) {
  FleetView view(reference(), 2);
  view.on_order(order("V1", 1, ats::Mode::ifom, 0));
  view.on_state(reading("V1", 1000, 412.5, 10.25, 17500.0));
  ats::CapacityRecord up;
  up.direction = ats::Direction::up;
  up.time_s = 10.0;
  up.kp = 1.3;
  up.kc = 0.95;
  up.kq = 0.2;
  up.fleet = {3, 1};
  view.on_capacity(up);
  ats::CapacityRecord down = up;
  down.direction = ats::Direction::down;
  down.kp.reset(); // no forecast in force
  down.kc = 0.0;
  down.fleet = {0, 0};
  view.on_capacity(down);
  up.time_s = 0.0; // an older judgment: ignored
  up.kp = 9.0;
  view.on_capacity(up);
  view.on_event({"ats", 2, 5.0, EventLine::Severity::info, "departure", "V1", "V1 left A"});
  view.on_event({"vobc.V3", 1, 7.5, EventLine::Severity::warning, "protection", "V3", "gap"});
  view.on_event({"ats", 1, 0.0, EventLine::Severity::info, "log", "", "orders written"});
  view.on_event({"ats", 2, 5.0, EventLine::Severity::info, "departure", "V1", "V1 left A"});

  ASSERT_EQ(view.latest_events().size(), 2u); // the two latest, oldest first, no repeat
  EXPECT_EQ(view.latest_events()[0].text, "V1 left A");
  EXPECT_EQ(view.latest_events()[1].source, "vobc.V3");
  const std::string text = view.render();
  EXPECT_NE(text.find("three_vehicle_ifom, simulated time 10.00 of 135.00 s, running (0/8"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("V1       IFOM  F1 1/3     B   MAIN        412.5  -            10.25     "
                      "1500  0    10.00"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("up         1.30  0.95  0.20         3           1  10.0"), std::string::npos)
      << text;
  EXPECT_NE(text.find("down          -  0.00  0.20         0           0  10.0"), std::string::npos)
      << text;
  EXPECT_NE(text.find("!      7.50 s  vobc.V3  protection V3: gap"), std::string::npos) << text;
  EXPECT_EQ(text.find("orders written"), std::string::npos) << text;
}

TEST(FleetView, TheRunFinishesWhenEveryParticipantHasAndFailsOnTheFirstFault) {
  FleetView view(reference());
  const auto names = monitor::run_participants(reference());
  ASSERT_EQ(names.size(), 8u);
  EXPECT_EQ(names[0], "oc");
  EXPECT_EQ(names[7], "vobc.V3");
  for (const auto &name : names) {
    view.on_status(status(name, ParticipantStatus::State::running, 100));
  }
  EXPECT_EQ(view.run_state().kind, RunState::Kind::running);
  for (const auto &name : names) {
    view.on_status(status(name, ParticipantStatus::State::finished, 13500));
  }
  view.on_status(status("ats", ParticipantStatus::State::running, 13400)); // older: ignored
  EXPECT_EQ(view.run_state().kind, RunState::Kind::finished);

  FleetView failing(reference());
  failing.on_status(status("plant.V2", ParticipantStatus::State::fault, 420, "no input"));
  const RunState run = failing.run_state();
  EXPECT_EQ(run.kind, RunState::Kind::fault);
  EXPECT_EQ(run.detail, "plant.V2: no input");
}

TEST(FleetView, OnTheTwoTrackLineTheMainTrackShowsItsPieceAndADepotTrackNoStation) {
  const config::Scenario day = config::load_scenario(kScenarios / "two_track_day.yaml");
  FleetView view(day);
  const auto &line = day.line;
  const config::Station &down = line.stations.back(); // a "-down" platform
  ASSERT_NE(down.id.find("-down"), std::string::npos);
  std::string depot;
  for (const auto &track : line.tracks) {
    if (track.kind == config::TrackKind::depot) {
      depot = track.id;
    }
  }
  ASSERT_FALSE(depot.empty());
  const std::string first = day.vehicles[0].id;
  const std::string second = day.vehicles[1].id;
  const double empty_kg = day.vehicles[0].params.empty_mass_kg;
  view.on_state(reading(first, 10, down.stopping_point_m, 0.0, empty_kg, line.main_track_id));
  view.on_state(reading(second, 10, down.stopping_point_m, 0.0, empty_kg, depot));
  const auto rows = view.rows();
  EXPECT_EQ(rows[0].track, line.main_track_id + " DOWN");
  EXPECT_EQ(rows[0].station, down.id);
  EXPECT_EQ(rows[1].track, depot);
  EXPECT_EQ(rows[1].station, "-");
}

} // namespace
