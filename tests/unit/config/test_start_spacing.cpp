// The scenario loader's checks of where the vehicles stand at the start (no two on one
// stretch of a track, none closer than L_safe to another on the same track; different
// tracks never meet) and of the run's length, on small scenarios written here.
#include "ifom/common/scenario_loader.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using ifom::config::ConfigError;
using ifom::config::load_scenario;

using ifom::test::kSource;

// A scenario on `line` (a file of data/lines) with the given duration and vehicles
// (YAML list items), written to a file of its own.
fs::path scenario_file(const std::string &name, const std::string &line,
                       const std::string &vehicles, const std::string &duration_s = "180") {
  const fs::path file = fs::temp_directory_path() /
                        ("ifom_start_spacing_" + std::to_string(::getpid()) + "_" + name + ".yaml");
  std::ofstream out(file);
  out << "name: " << name << "\n"
      << "description: \"start spacing\"\n"
      << "period_s: 0.01\n"
      << "duration_s: " << duration_s << "\n"
      << "seed: 1\n"
      << "environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}\n"
      << "line: " << kSource.string() << "/data/lines/" << line << "\n"
      << "controller: " << kSource.string() << "/data/controllers/vobc_default.yaml\n"
      << "vehicles:\n"
      << vehicles;
  return file;
}

std::string vehicle(const std::string &id, const std::string &where) {
  return "  - {id: " + id + ", vehicle: " + kSource.string() +
         "/data/vehicles/straddle_short.yaml, load_kg: 1000, " + where + "}\n";
}

const std::string kJourneyFromA =
    "start_station: A, destination_station: B, departure_time_s: 0, profile: ato";

// The loader's message for the scenario, empty if it loads.
std::string load_error(const fs::path &file) {
  try {
    (void)load_scenario(file);
  } catch (const ConfigError &error) {
    fs::remove(file);
    return error.what();
  }
  fs::remove(file);
  return {};
}

// Station A's stopping point on data/lines/reference_line.yaml, the vehicle 13.5 m long
// (data/vehicles/straddle_short.yaml), L_safe 2 m (data/controllers/vobc_default.yaml).
double stop_a_m() {
  return load_scenario(kSource.string() + "/scenarios/one_vehicle.yaml")
      .vehicles[0]
      .initial_position_m;
}

TEST(StartSpacing, TwoVehiclesAtOneStationAreRefused) {
  const std::string error =
      load_error(scenario_file("same_station", "reference_line.yaml",
                               vehicle("V1", kJourneyFromA) + vehicle("V2", kJourneyFromA)));
  EXPECT_NE(error.find("vehicles[1].start_station: vehicle 'V2' would stand on vehicle 'V1'"),
            std::string::npos)
      << error;
}

TEST(StartSpacing, AVehicleCloserThanLSafeIsRefusedAndOneAtLSafeIsNot) {
  const double rear_m = stop_a_m() - 13.5;
  std::string error =
      load_error(scenario_file("too_close", "reference_line.yaml",
                               vehicle("V1", kJourneyFromA) +
                                   vehicle("P1", "parked_at_m: " + std::to_string(rear_m - 1.5))));
  EXPECT_NE(error.find("vehicles[1].parked_at_m: vehicle 'P1' would stand 1.5 m from vehicle "
                       "'V1'"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("closer than L_safe (safety_margin_m 2 m"), std::string::npos) << error;
  error =
      load_error(scenario_file("at_l_safe", "reference_line.yaml",
                               vehicle("V1", kJourneyFromA) +
                                   vehicle("P1", "parked_at_m: " + std::to_string(rear_m - 2.0))));
  EXPECT_EQ(error, "");
}

TEST(StartSpacing, VehiclesOnDifferentTracksAtOneChainageDoNotMeet) {
  // U1 stands on DEPOT-U at 1460 m, beside the main track's 1460 m.
  EXPECT_EQ(load_error(
                scenario_file("depot", "two_track_line.yaml",
                              vehicle("P1", "parked_at: U1") + vehicle("P2", "parked_at_m: 1460"))),
            "");
  const std::string error =
      load_error(scenario_file("depot_twice", "two_track_line.yaml",
                               vehicle("P1", "parked_at: U1") + vehicle("P2", "parked_at: U1")));
  EXPECT_NE(error.find("vehicles[1].parked_at: vehicle 'P2' would stand on vehicle 'P1' (1446.5 "
                       "to 1460 m on DEPOT-U)"),
            std::string::npos)
      << error;
}

TEST(StartSpacing, TheTwoTrackCircuitIsCheckedAcrossItsJoin) {
  // The main track's circuit closes (LOOP-A's end is UP's start): a vehicle with its
  // front at the end and one with its rear 1 m after the start stand 1 m apart.
  const ifom::config::Line line =
      ifom::config::load_line(kSource.string() + "/data/lines/two_track_line.yaml");
  const std::string error =
      load_error(scenario_file("join", "two_track_line.yaml",
                               vehicle("P1", "parked_at_m: " + std::to_string(line.length_m)) +
                                   vehicle("P2", "parked_at_m: 14.5")));
  EXPECT_NE(error.find("vehicle 'P2' would stand 1 m from vehicle 'P1'"), std::string::npos)
      << error;
}

std::string journey_from(double start_m, const std::string &destination = "B") {
  return "start_m: " + std::to_string(start_m) + ", destination_station: " + destination +
         ", departure_time_s: 0, profile: ato";
}

TEST(StartOnTrack, AVehicleStartsAtItsChainageWithAJourney) {
  const ifom::config::Scenario s = load_scenario(scenario_file(
      "start_m", "two_track_line.yaml",
      vehicle("V1", journey_from(1234.5, "C-up")) + vehicle("V2", journey_from(1219.0, "C-up"))));
  ASSERT_EQ(s.vehicles.size(), 2U);
  EXPECT_DOUBLE_EQ(s.vehicles[0].initial_position_m, 1234.5);
  EXPECT_EQ(s.vehicles[0].initial_track_id, "MAIN");
  EXPECT_EQ(s.vehicles[0].start_station, "");
  EXPECT_EQ(s.vehicles[1].destination_station, "C-up");
}

TEST(StartOnTrack, VehiclesInsideEachOtherOrCloserThanLSafeAreRefused) {
  // V1's rear at 1221 m: V2's front 1 m behind it overlaps by nothing but is 1 m from it.
  std::string error = load_error(scenario_file("start_m_close", "two_track_line.yaml",
                                               vehicle("V1", journey_from(1234.5, "C-up")) +
                                                   vehicle("V2", journey_from(1220.0, "C-up"))));
  EXPECT_NE(error.find("vehicles[1].start_m: vehicle 'V2' would stand 1 m from vehicle 'V1' "
                       "(1221 to 1234.5 m on MAIN), closer than L_safe"),
            std::string::npos)
      << error;
  error = load_error(scenario_file("start_m_inside", "two_track_line.yaml",
                                   vehicle("V1", journey_from(1234.5, "C-up")) +
                                       vehicle("V2", journey_from(1230.0, "C-up"))));
  EXPECT_NE(error.find("vehicles[1].start_m: vehicle 'V2' would stand on vehicle 'V1'"),
            std::string::npos)
      << error;
  error = load_error(
      scenario_file("start_m_station", "reference_line.yaml",
                    vehicle("V1", kJourneyFromA) + vehicle("V2", journey_from(stop_a_m() - 5.0))));
  EXPECT_NE(error.find("vehicles[1].start_m: vehicle 'V2' would stand on vehicle 'V1'"),
            std::string::npos)
      << error;
}

TEST(StartOnTrack, AChainageOffTheTrackOrBehindTheDestinationIsRefused) {
  const ifom::config::Line line =
      ifom::config::load_line(kSource.string() + "/data/lines/two_track_line.yaml");
  std::string error = load_error(scenario_file("start_m_beyond", "two_track_line.yaml",
                                               vehicle("V1", journey_from(line.length_m + 1.0))));
  EXPECT_NE(error.find("vehicles[0].start_m"), std::string::npos) << error;
  // The vehicle (13.5 m) must lie on the track: its front at 10 m would put its rear before 0.
  error = load_error(
      scenario_file("start_m_rear_off", "two_track_line.yaml", vehicle("V1", journey_from(10.0))));
  EXPECT_NE(error.find("vehicles[0].start_m"), std::string::npos) << error;
  // On the circuit every other place lies ahead (within a lap, across the wrap): only a
  // destination at the start itself is not ahead.
  error = load_error(scenario_file("start_m_at_destination", "two_track_line.yaml",
                                   vehicle("V1", journey_from(1800.0, "C-up"))));
  EXPECT_NE(error.find("vehicles[0].destination_station: station 'C-up' is not ahead of start "
                       "chainage 1800 m in the running direction"),
            std::string::npos)
      << error;
  EXPECT_EQ(load_error(scenario_file("start_m_lap_before", "two_track_line.yaml",
                                     vehicle("V1", journey_from(1900.0, "C-up")))),
            "");
  error = load_error(scenario_file("start_m_and_station", "two_track_line.yaml",
                                   vehicle("V1", "start_station: A-up, " + journey_from(300.0))));
  EXPECT_NE(error.find("vehicles[0].start_m: not allowed together with start_station"),
            std::string::npos)
      << error;
}

TEST(StartOnTrack, AParkedVehicleOrAFollowerHasNoStartChainage) {
  std::string error = load_error(scenario_file("start_m_parked", "two_track_line.yaml",
                                               vehicle("P1", "parked_at: U1, start_m: 300")));
  EXPECT_NE(error.find("vehicles[0].start_m: not allowed for a parked vehicle"), std::string::npos)
      << error;
  const fs::path file =
      scenario_file("start_m_follower", "two_track_line.yaml",
                    vehicle("V1", journey_from(300.0, "C-up")) + vehicle("V2", "start_m: 280") +
                        "formations:\n  - {id: F1, members: [V1, V2]}\n");
  error = load_error(file);
  EXPECT_NE(error.find("vehicles[1].start_m: not allowed for a formation follower"),
            std::string::npos)
      << error;
}

TEST(StartSpacing, ARunLongerThanADayIsRefused) {
  const std::string error =
      load_error(scenario_file("long", "reference_line.yaml", vehicle("V1", kJourneyFromA), "4e7"));
  EXPECT_NE(error.find("duration_s: must be at most 86400 s (one operating day, the longest "
                       "run), got 40000000"),
            std::string::npos)
      << error;
  EXPECT_EQ(load_error(
                scenario_file("day", "reference_line.yaml", vehicle("V1", kJourneyFromA), "86400")),
            "");
}

} // namespace
