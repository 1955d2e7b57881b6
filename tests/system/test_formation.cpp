// System tier, formations (IFOM): the launcher runs real processes; the test reads what
// the run recorded and what went over the bus.
// - the paper's reference run: three loads behind a leader on the external speed curve,
//   every index of Table 1 within its limit, no collision, identical runs;
// - the leader's emergency stop: every follower stops with its gap above L_safe, then
//   the formation runs on to its destination;
// - eight vehicles from B to C over the line's curves and slopes;
// - the reference formation over a lossy, delayed V2V channel: deterministic and safe.
#include "process.hpp"
#include "system_run.hpp"

#include "ifom/common/braking.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/common/safe_distance.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ifom::test::ChildProcess;
using ifom::test::Csv;
using ifom::test::fresh_dir;
using ifom::test::kRunTimeout;
using ifom::test::kSource;
using ifom::test::launch;
using ifom::test::read_file;
using ifom::test::wait_for_line;

using ifom::test::kStopTolerance_m;

// The operation commands the ATS published, the latest per vehicle.
class CommandObserver {
public:
  explicit CommandObserver(int domain)
      : participant_("system_test_commands", domain, kSource / "config" / "qos_profiles.xml"),
        reader_(participant_, ifom::dds::kTopicOperationCommand, ifom::dds::QosKind::durable_state,
                [this](const ifom::msg::OperationCommand &command) {
                  const std::string id = command.vehicle_id().to_string();
                  if (id == ifom::dds::kOrdersCompleteId) {
                    return; // the ATS's marker, no vehicle's command (docs/design.md)
                  }
                  std::lock_guard lock(mutex_);
                  seen_[id] = command;
                },
                {ifom::dds::kEveryVehiclePartition}) {} // the ATS writes per vehicle
  ~CommandObserver() { participant_.close(); }
  std::map<std::string, ifom::msg::OperationCommand> seen() {
    std::lock_guard lock(mutex_);
    return seen_;
  }

private:
  ifom::dds::Participant participant_;
  std::mutex mutex_;
  std::map<std::string, ifom::msg::OperationCommand> seen_;
  ifom::dds::Reader<ifom::msg::OperationCommandPubSubType> reader_;
};

// Runs the scenario; returns the commands seen on the bus. Fails the test if the run
// does not complete.
std::map<std::string, ifom::msg::OperationCommand> run_observed(const fs::path &scenario,
                                                                const fs::path &run) {
  const fs::path log = run.string() + ".log";
  ChildProcess launcher(launch(scenario, run), log);
  const int domain =
      std::stoi(wait_for_line(log, std::regex("on DDS domain ([0-9]+)"), 60s, launcher));
  CommandObserver observer(domain);
  const auto status = launcher.wait_for(kRunTimeout);
  EXPECT_TRUE(status.has_value()) << "run did not finish";
  EXPECT_EQ(status.value_or(-1), 0) << read_file(log);
  return observer.seen();
}

// What the recordings say of one formation, independently of the report.
struct Recorded {
  double min_gap_m{1e9};                 // over every pair and row [m]
  double min_margin_m{1e9};              // D_v - D_vmin (Eq. 9) [m]
  std::vector<double> final_position_m;  // per member, front to back [m]
  std::vector<double> final_speed_mps;   // [m/s]
  std::vector<double> first_emergency_s; // first emergency brake request, -1 never [s]
  std::vector<double> stopped_after_s;   // first standstill after first_emergency_s, -1 [s]
};

Recorded read_formation(const fs::path &run, const ifom::config::Scenario &scenario,
                        const std::vector<std::string> &members) {
  std::vector<Csv> csv;
  for (const auto &id : members) {
    csv.emplace_back(run / "vehicles" / (id + ".csv"));
    EXPECT_EQ(csv.back().rows(), scenario.final_step()) << id;
  }
  Recorded r;
  const double g = scenario.environment.gravity_mps2;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const Csv &c = csv[k];
    r.final_position_m.push_back(c.at(c.rows() - 1, "position_m"));
    r.final_speed_mps.push_back(c.at(c.rows() - 1, "speed_mps"));
    double emergency_s = -1.0;
    double stopped_s = -1.0;
    for (std::size_t i = 0; i < c.rows(); ++i) {
      if (emergency_s < 0.0 && c.at(i, "cmd_emergency") != 0.0) {
        emergency_s = c.at(i, "time_s");
      }
      if (emergency_s >= 0.0 && stopped_s < 0.0 && c.at(i, "speed_mps") == 0.0) {
        stopped_s = c.at(i, "time_s");
      }
    }
    r.first_emergency_s.push_back(emergency_s);
    r.stopped_after_s.push_back(stopped_s);
    if (k == 0) {
      continue;
    }
    // Each vehicle's brakes at its load, as the VOBC and the report take them.
    const auto loaded = [&scenario](const std::string &id) {
      const auto &v = scenario.vehicle(id);
      return ifom::vehicle::at_mass(v.params, v.params.empty_mass_kg + v.load_kg,
                                    scenario.environment);
    };
    const auto front = loaded(members[k - 1]);
    const auto rear = loaded(members[k]);
    const Csv &f = csv[k - 1];
    for (std::size_t i = 0; i < std::min(f.rows(), c.rows()); ++i) {
      const double gap_m =
          ifom::formation::gap_m(f.at(i, "position_m"), front.length_m, c.at(i, "position_m"));
      const double dvmin_m = ifom::formation::minimum_safe_distance_m(
          {f.at(i, "speed_mps"), front.emergency_brake_idle_time_s,
           front.emergency_brake_deceleration_mps2, f.at(i, "grade")},
          {c.at(i, "speed_mps"), rear.emergency_brake_idle_time_s,
           rear.emergency_brake_deceleration_mps2, c.at(i, "grade")},
          scenario.controller.safety_margin_m, g);
      r.min_gap_m = std::min(r.min_gap_m, gap_m);
      r.min_margin_m = std::min(r.min_margin_m, gap_m - dvmin_m);
    }
  }
  return r;
}

// Table 1 of report.json: every judged row passes (the overturning coefficient against
// 0.8 among them).
void expect_table_1_passes(const fs::path &run) {
  const std::string json = read_file(run / "report.json");
  const auto begin = json.find("\"table_1\"");
  ASSERT_NE(begin, std::string::npos) << json;
  const auto end = json.find('}', json.find("\"j_v1\"", begin));
  const std::string table = json.substr(begin, end - begin);
  EXPECT_NE(table.find("\"d_v1_2_margin\""), std::string::npos) << table;
  const std::regex failed("\"([a-z0-9_]+)\": \\{[^}]*\"pass\": false");
  for (auto it = std::sregex_iterator(json.begin(), json.end(), failed);
       it != std::sregex_iterator(); ++it) {
    ADD_FAILURE() << "report.json: " << (*it)[1] << " fails its limit";
  }
}

// Where the member's front must stop: its destination's stopping point, behind the
// members ahead of it.
double stop_m(const ifom::config::Scenario &scenario, const std::string &id) {
  const ifom::LineGeometry line(scenario.line);
  return line.station(scenario.vehicle(id).destination_station)->stopping_point_m -
         scenario.stop_offset_m(id);
}

// A run without incident: Table 1 passes, Eq. 10 holds at every instant, no gap below
// L_safe, no emergency brake, every member stands at its place at the destination.
void expect_normal_run(const fs::path &run, const ifom::config::Scenario &scenario,
                       const std::vector<std::string> &members) {
  expect_table_1_passes(run);
  const Recorded r = read_formation(run, scenario, members);
  EXPECT_GT(r.min_margin_m, 0.0) << "Eq. 10 violated";
  EXPECT_GT(r.min_gap_m, scenario.controller.safety_margin_m);
  for (std::size_t k = 0; k < members.size(); ++k) {
    EXPECT_EQ(r.final_speed_mps[k], 0.0) << members[k];
    EXPECT_LT(r.first_emergency_s[k], 0.0) << members[k] << " emergency braked";
    EXPECT_NEAR(r.final_position_m[k], stop_m(scenario, members[k]), kStopTolerance_m)
        << members[k];
  }
}

std::vector<std::string> members_of(const ifom::config::Scenario &scenario) {
  EXPECT_EQ(scenario.formations.size(), 1u);
  return scenario.formations.front().members;
}

TEST(SystemFormation, ReferenceThreeLoadsHoldEveryIndexAndRunsAreIdentical) {
  const fs::path file = kSource / "scenarios" / "three_vehicle_ifom.yaml";
  const auto scenario = ifom::config::load_scenario(file);
  const auto members = members_of(scenario);
  ASSERT_EQ(members.size(), 3u);
  const fs::path run_a = fresh_dir("formation_reference_a");
  const fs::path run_b = fresh_dir("formation_reference_b");
  const auto commands = run_observed(file, run_a);
  ASSERT_EQ(ifom::test::run_command(launch(file, run_b), run_b.string() + ".log", kRunTimeout), 0)
      << read_file(run_b.string() + ".log");

  // On the bus: the ATS put the three in formation F1, in order.
  ASSERT_EQ(commands.size(), 3u);
  for (std::size_t k = 0; k < members.size(); ++k) {
    const auto &command = commands.at(members[k]);
    EXPECT_EQ(command.mode(), ifom::msg::OPERATION_MODE_IFOM) << members[k];
    EXPECT_EQ(command.formation_id().to_string(), "F1");
    EXPECT_EQ(command.position_in_formation(), k);
    EXPECT_EQ(command.vehicle_ahead_id().to_string(), k == 0 ? "" : members[k - 1]);
  }

  expect_normal_run(run_a, scenario, members);

  for (const auto &id : members) {
    const std::string csv = "vehicles/" + id + ".csv";
    EXPECT_EQ(read_file(run_a / csv), read_file(run_b / csv)) << id;
  }
  EXPECT_EQ(read_file(run_a / "report.json"), read_file(run_b / "report.json"));
}

TEST(SystemFormation, LeaderEmergencyStopEveryFollowerStopsAboveLSafe) {
  const fs::path file = kSource / "scenarios" / "formation_leader_emergency.yaml";
  const auto scenario = ifom::config::load_scenario(file);
  const auto members = members_of(scenario);
  const double stop_at_s = scenario.vehicle(members.front()).emergency_stop_at_s.value();
  const fs::path run = fresh_dir("formation_leader_emergency");
  (void)run_observed(file, run);

  const Recorded r = read_formation(run, scenario, members);
  EXPECT_GT(r.min_gap_m, scenario.controller.safety_margin_m);
  for (std::size_t k = 0; k < members.size(); ++k) {
    // Every member braked at the leader's stop (the followers by the V2V cascade) and
    // came to a standstill.
    EXPECT_GE(r.first_emergency_s[k], stop_at_s) << members[k];
    EXPECT_LT(r.first_emergency_s[k], stop_at_s + 0.1) << members[k];
    EXPECT_GT(r.stopped_after_s[k], stop_at_s) << members[k] << " did not stop";
    // Then the formation ran on to its destination.
    EXPECT_EQ(r.final_speed_mps[k], 0.0) << members[k];
    EXPECT_NEAR(r.final_position_m[k], stop_m(scenario, members[k]), kStopTolerance_m)
        << members[k];
  }
}

// Issue 16, item 4: the reference formation over a V2V channel that loses 20 % of the
// samples and delays the rest by 100 ms (scenarios/three_vehicle_ifom_v2v_lossy.yaml,
// 40 s): the same recordings run after run (the losses are seeded), Eq. 10 and L_safe
// hold at every instant (from the CSVs), and the followers' VOBCs report their losses.
TEST(SystemFormation, LossyDelayedV2VIsDeterministicAndSafe) {
  const fs::path file = kSource / "scenarios" / "three_vehicle_ifom_v2v_lossy.yaml";
  const auto scenario = ifom::config::load_scenario(file);
  ASSERT_TRUE(scenario.v2v_channel);
  const auto members = members_of(scenario);
  const fs::path run_a = fresh_dir("formation_v2v_lossy_a");
  const fs::path run_b = fresh_dir("formation_v2v_lossy_b");
  for (const auto &run : {run_a, run_b}) {
    ASSERT_EQ(ifom::test::run_command(launch(file, run, {"--no-report"}), run.string() + ".log",
                                      kRunTimeout),
              0)
        << read_file(run.string() + ".log");
  }
  for (const auto &id : members) {
    const std::string csv = "vehicles/" + id + ".csv";
    EXPECT_EQ(read_file(run_a / csv), read_file(run_b / csv)) << id;
  }
  for (const auto *csv : {"operation/orders.csv", "operation/decisions.csv"}) {
    EXPECT_EQ(read_file(run_a / csv), read_file(run_b / csv)) << csv;
  }
  const Recorded r = read_formation(run_a, scenario, members);
  EXPECT_GT(r.min_margin_m, 0.0) << "Eq. 10 violated";
  EXPECT_GT(r.min_gap_m, scenario.controller.safety_margin_m);
  EXPECT_GT(r.final_speed_mps.back(), 15.0) << "the formation did not get going";
  // V2->V3 (and V1->V2): about 20 % of some 3990 samples due lost (5 sigma: 20 +- 3.2 %).
  const std::regex lost("V2V channel V1->V2: [0-9]+ samples arrived, ([0-9]+) lost \\([^)]* of "
                        "([0-9]+) due\\), [0-9]+ seen 10 periods late");
  const std::string log = read_file(run_a / "logs" / "vobc.V2.log");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, lost))
      << log.substr(log.size() - std::min<std::size_t>(log.size(), 2000));
  const double share = std::stod(m[1].str()) / std::stod(m[2].str());
  EXPECT_NEAR(share, 0.2, 0.032);
}

TEST(SystemFormation, EightVehiclesOverCurvesAndSlopesKeepEq10) {
  const fs::path file = kSource / "scenarios" / "eight_vehicle_ifom.yaml";
  const auto scenario = ifom::config::load_scenario(file);
  const auto members = members_of(scenario);
  ASSERT_EQ(members.size(), 8u);
  const fs::path run = fresh_dir("formation_eight");
  (void)run_observed(file, run);

  expect_normal_run(run, scenario, members);
}

} // namespace
