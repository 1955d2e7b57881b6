// The scenario loader's checks of where the vehicles stand at the start (no two on one
// stretch of a track, none closer than L_safe to another on the same track; different
// tracks never meet) and of the run's length, on small scenarios written here.
#include "ifom/common/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using ifom::config::ConfigError;
using ifom::config::load_scenario;

const std::string source_dir{IFOM_SOURCE_DIR};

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
      << "line: " << source_dir << "/data/lines/" << line << "\n"
      << "controller: " << source_dir << "/data/controllers/vobc_default.yaml\n"
      << "vehicles:\n"
      << vehicles;
  return file;
}

std::string vehicle(const std::string &id, const std::string &where) {
  return "  - {id: " + id + ", vehicle: " + source_dir +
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
  return load_scenario(source_dir + "/scenarios/one_vehicle.yaml").vehicles[0].initial_position_m;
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
      ifom::config::load_line(source_dir + "/data/lines/two_track_line.yaml");
  const std::string error =
      load_error(scenario_file("join", "two_track_line.yaml",
                               vehicle("P1", "parked_at_m: " + std::to_string(line.length_m)) +
                                   vehicle("P2", "parked_at_m: 14.5")));
  EXPECT_NE(error.find("vehicle 'P2' would stand 1 m from vehicle 'P1'"), std::string::npos)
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
