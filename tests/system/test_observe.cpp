// System tier, observers: a short run recorded through the launcher (--record) is
// replayed (ifom_replay) into a fresh domain and read back by a plain reader, sample for
// sample against the run's vehicles/<id>.csv; a run with --statistics yields Fast DDS
// latency samples for the lock-step topics (ifom_stats's statistics.csv).
#include "ifom/common/csv.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/common/vehicle_records.hpp"
#include "ifom/dds/domain_lock.hpp"
#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "process.hpp"
#include "system_run.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <gtest/gtest.h>

#include <map>
#include <mutex>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ifom::test::fresh_dir;
using ifom::test::kBuild;
using ifom::test::kRunTimeout;
using ifom::test::kSource;
using ifom::test::launch;
using ifom::test::read_file;
using ifom::test::run_command;

const fs::path kOneVehicle = kSource / "scenarios" / "one_vehicle.yaml";

// Where the states' steps do not follow one another (0, 1, 2, ...): "[42 expected, 97 came]"
// and so on, the first ten.
std::string step_gaps(const std::vector<ifom::msg::VehicleState> &states) {
  std::ostringstream out;
  int listed = 0;
  std::uint32_t expected = 0;
  for (const auto &s : states) {
    if (s.step() != expected && listed++ < 10) {
      out << "[" << expected << " expected, " << s.step() << " came] ";
    }
    expected = s.step() + 1;
  }
  return out.str();
}

TEST(SystemObserve, RecordedRunReplaysSampleForSampleIntoAFreshDomain) {
  const auto scenario = ifom::config::load_scenario(kOneVehicle);
  const fs::path run = fresh_dir("observe_record");
  const fs::path log = run.string() + ".log";
  ASSERT_EQ(run_command(launch(kOneVehicle, run, {"--record", "--no-report"}), log, kRunTimeout), 0)
      << read_file(log);
  const fs::path recording = run / "recording.db3";
  ASSERT_TRUE(fs::is_regular_file(recording)) << read_file(run / "logs" / "ifom_record.log");

  const fs::path info_log = run.string() + ".info.log";
  ASSERT_EQ(run_command({(kBuild / "tools" / "record" / "ifom_record").string(), "--info",
                         recording.string()},
                        info_log, 60s),
            0);
  const std::string info = read_file(info_log);
  for (const char *topic : {"ifom/vehicle/state", "ifom/vehicle/sensors", "ifom/vehicle/command",
                            "ifom/ats/operation_command", "ifom/sim/status", "ifom/events"}) {
    EXPECT_NE(info.find(topic), std::string::npos) << topic << " not recorded:\n" << info;
  }
  // The recorder missed no sample of the topics it read over the bus (its writers'
  // sequence numbers); the lock-step topics come from the nodes' taps (--record).
  EXPECT_NE(info.find("samples_lost: 0\n"), std::string::npos) << info;
  // ... merged from a tap of every node that writes them (plants, VOBCs, the OC, the ATS)
  const std::string record_log = read_file(run / "logs" / "ifom_record.log");
  std::smatch taps;
  ASSERT_TRUE(std::regex_search(record_log, taps, std::regex("from ([0-9]+) tap files")))
      << record_log;
  EXPECT_EQ(std::stoul(taps[1]), 2 * scenario.vehicles.size() + 2) << record_log;
  EXPECT_FALSE(fs::exists(run / "tap")) << "the merged taps are removed";
  // Every state the plants wrote is in the recording (one per row and the final one): a
  // shortfall here is the recorder's, one below only in the replay is the replay's.
  std::size_t written = 0;
  for (const auto &vehicle : scenario.vehicles) {
    written += ifom::csv::read_table(run / "vehicles" / (vehicle.id + ".csv")).rows.size() + 1;
  }
  std::smatch recorded;
  ASSERT_TRUE(std::regex_search(
      info, recorded, std::regex("ifom/vehicle/state +ifom::msg::VehicleState +[a-z_]+ +([0-9]+)")))
      << info;
  EXPECT_EQ(std::stoul(recorded[1]), written) << "states recorded, states the plants wrote\n"
                                              << info;

  // A plain reader of the vehicles' states on a domain of its own, then the replay.
  auto domain = ifom::dds::DomainLock::acquire();
  std::mutex mutex;
  std::map<std::string, std::vector<ifom::msg::VehicleState>> replayed;
  {
    ifom::dds::Participant participant("system_test_replay_reader", domain.id(),
                                       kSource / "config" / "qos_profiles.xml");
    ifom::dds::Reader<ifom::msg::VehicleStatePubSubType> reader(
        participant, ifom::dds::kTopicVehicleState, ifom::dds::QosKind::step_data,
        [&](const ifom::msg::VehicleState &s) {
          std::lock_guard lock(mutex);
          replayed[s.vehicle_id().to_string()].push_back(s);
        },
        ifom::dds::vehicle_ids(scenario));
    ASSERT_EQ(run_command({(kBuild / "tools" / "record" / "ifom_replay").string(),
                           recording.string(), "--domain", std::to_string(domain.id()), "--rate",
                           "0", "--topics", "ifom/vehicle/state", "--readers", "1"},
                          run.string() + ".replay.log", 120s),
              0)
        << read_file(run.string() + ".replay.log");
    participant.close(); // the replay waited for the acknowledgments: every sample is here
  }
  for (const auto &vehicle : scenario.vehicles) {
    const ifom::csv::Table csv = ifom::csv::read_table(run / "vehicles" / (vehicle.id + ".csv"));
    const auto column = [&csv](std::string_view name) {
      for (std::size_t i = 0; i < csv.columns.size(); ++i) {
        if (csv.columns[i] == name) {
          return i;
        }
      }
      throw std::runtime_error("no column " + std::string(name));
    };
    const std::size_t step = column(ifom::records::column::step);
    const std::size_t position = column(ifom::records::column::position);
    const std::size_t speed = column(ifom::records::column::speed);
    // one state per row (steps 0..K-1), and the state after the last step K, which the
    // plant writes at the end and has no row for
    const auto &states = replayed[vehicle.id];
    ASSERT_EQ(states.size(), csv.rows.size() + 1)
        << vehicle.id
        << ": replayed states, rows; steps missing or out of order: " << step_gaps(states);
    EXPECT_EQ(states.back().step(), csv.rows.size());
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
      const auto &row = csv.rows[i].fields;
      ASSERT_EQ(std::to_string(states[i].step()), row[step]) << vehicle.id << " row " << i;
      EXPECT_EQ(states[i].position_m(), std::stod(row[position])) << vehicle.id << " row " << i;
      EXPECT_EQ(states[i].speed_mps(), std::stod(row[speed])) << vehicle.id << " row " << i;
    }
  }
}

TEST(SystemObserve, StatisticsGiveLatencySamplesForTheLockStepTopics) {
  const fs::path run = fresh_dir("observe_statistics");
  const fs::path log = run.string() + ".log";
  ASSERT_EQ(
      run_command(launch(kOneVehicle, run, {"--statistics", "--no-report"}), log, kRunTimeout), 0)
      << read_file(log);
  ASSERT_TRUE(fs::is_regular_file(run / "statistics.csv"))
      << read_file(run / "logs" / "ifom_stats.log");
  const ifom::csv::Table table = ifom::csv::read_table(run / "statistics.csv");
  ASSERT_EQ(table.columns.at(0), "topic");
  ASSERT_EQ(table.columns.at(1), "latency_samples");
  ASSERT_EQ(table.columns.at(2), "latency_median_us");
  std::map<std::string, std::vector<std::string>> rows;
  for (const auto &row : table.rows) {
    rows[row.fields[0]] = row.fields;
  }
  // the every-step topics between a plant and its VOBC, and the wayside's cycle states
  for (const char *topic :
       {"ifom/vehicle/sensors", "ifom/vehicle/command", "ifom/vehicle/cycle_state"}) {
    ASSERT_TRUE(rows.count(topic)) << topic << " missing:\n" << read_file(run / "statistics.txt");
    EXPECT_GE(std::stoull(rows[topic][1]), 100U) << topic;
    EXPECT_GT(std::stod(rows[topic][2]), 0.0) << topic;
  }
}

} // namespace
