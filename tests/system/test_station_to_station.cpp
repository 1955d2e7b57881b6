// System tier: the launcher runs real processes (ats, oc, vehicle_plant, vobc), and the
// test observes the run over DDS as one more participant on the run's domain.
#include "process.hpp"
#include "system_run.hpp"

#include "ifom/common/line_geometry.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>
#include <sched.h>
#include <thread>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ifom::test::ChildProcess;

using ifom::test::fresh_dir;
using ifom::test::kBuild;
using ifom::test::kRunTimeout;
using ifom::test::kSource;
using ifom::test::kStopTolerance_m;
using ifom::test::launch;
using ifom::test::wait_for_line;
constexpr double kSpeedTolerance_mps = 1e-9; // "never exceeds": no tolerance beyond rounding

// Collects every VehicleState published on the run's domain.
class Observer {
public:
  // Vehicle V1's states (its partition).
  explicit Observer(int domain)
      : participant_("system_test_observer", domain, kSource / "config" / "qos_profiles.xml"),
        reader_(
            participant_, ifom::dds::kTopicVehicleState, ifom::dds::QosKind::step_data,
            [this](const ifom::msg::VehicleState &state) {
              std::lock_guard lock(mutex_);
              seen_[state.step()] = state;
            },
            std::vector<std::string>{"V1"}) {}
  ~Observer() { participant_.close(); }
  std::map<std::uint32_t, ifom::msg::VehicleState> seen() {
    std::lock_guard lock(mutex_);
    return seen_;
  }

private:
  ifom::dds::Participant participant_;
  std::mutex mutex_;
  std::map<std::uint32_t, ifom::msg::VehicleState> seen_;
  ifom::dds::Reader<ifom::msg::VehicleStatePubSubType> reader_;
};

struct RunCheck {
  double final_position_m;
  double max_speed_mps;
  double min_limit_margin_mps;
};

RunCheck check_run(const fs::path &run, const ifom::config::Scenario &scenario) {
  const auto &vehicle = scenario.vehicles.front();
  const ifom::test::Csv csv(run / "vehicles" / (vehicle.id + ".csv"));
  EXPECT_EQ(csv.rows(), scenario.final_step());
  const ifom::LineGeometry line(scenario.line);
  RunCheck result{0.0, 0.0, 1e9};
  const double length_m = vehicle.params.length_m;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    const double x = csv.at(i, "position_m");
    const double v = csv.at(i, "speed_mps");
    result.max_speed_mps = std::max(result.max_speed_mps, v);
    result.min_limit_margin_mps =
        std::min(result.min_limit_margin_mps, line.speed_limit_over(x - length_m, x) - v);
    result.final_position_m = x;
  }
  return result;
}

TEST(SystemStationToStation, VehicleStopsAtThePlatformWithinLimitsAndRunsAreIdentical) {
  const fs::path scenario_file = kSource / "scenarios" / "one_vehicle.yaml";
  const auto scenario = ifom::config::load_scenario(scenario_file);
  const fs::path run_a = fresh_dir("one_vehicle_a");
  const fs::path run_b = fresh_dir("one_vehicle_b");
  const fs::path log_a = run_a.string() + ".log";

  std::map<std::uint32_t, ifom::msg::VehicleState> observed;
  {
    ChildProcess launcher(launch(scenario_file, run_a), log_a);
    const auto domain =
        std::stoi(wait_for_line(log_a, std::regex("on DDS domain ([0-9]+)"), 60s, launcher));
    Observer observer(domain);
    const auto status = launcher.wait_for(kRunTimeout);
    ASSERT_TRUE(status.has_value()) << "run did not finish";
    ASSERT_EQ(*status, 0) << ifom::test::read_file(log_a);
    observed = observer.seen();
  }
  ASSERT_EQ(
      ifom::test::run_command(launch(scenario_file, run_b), run_b.string() + ".log", kRunTimeout),
      0)
      << ifom::test::read_file(run_b.string() + ".log");

  // The vehicle stops at B's stopping point and never exceeds a limit over its length.
  const auto &vehicle = scenario.vehicles.front();
  const double stop_m =
      ifom::LineGeometry(scenario.line).station(vehicle.destination_station)->stopping_point_m;
  const RunCheck check = check_run(run_a, scenario);
  EXPECT_NEAR(check.final_position_m, stop_m, kStopTolerance_m);
  EXPECT_GT(check.max_speed_mps, 5.0) << "the vehicle hardly moved";
  EXPECT_GE(check.min_limit_margin_mps, -kSpeedTolerance_mps);

  // Same scenario, same recordings and report, byte for byte.
  const std::string csv_name = "vehicles/" + vehicle.id + ".csv";
  EXPECT_EQ(ifom::test::read_file(run_a / csv_name), ifom::test::read_file(run_b / csv_name));
  EXPECT_EQ(ifom::test::read_file(run_a / "report.json"),
            ifom::test::read_file(run_b / "report.json"));

  // What went over the bus is what the plant recorded.
  const ifom::test::Csv csv(run_a / csv_name);
  ASSERT_GT(observed.size(), csv.rows() / 2) << "the observer saw too few states on the bus";
  std::size_t compared = 0;
  for (const auto &[step, state] : observed) {
    if (step < csv.rows()) {
      EXPECT_EQ(state.position_m(), csv.at(step, "position_m")) << "step " << step;
      EXPECT_EQ(state.speed_mps(), csv.at(step, "speed_mps")) << "step " << step;
      ++compared;
    }
  }
  EXPECT_GT(compared, 0u);
}

TEST(SystemStationToStation, InvalidScenarioStartsNoProcess) {
  const fs::path run = fresh_dir("invalid");
  const fs::path bad = kSource / "tests" / "unit" / "config" / "data" / "scenario_bad_vehicle.yaml";
  ASSERT_TRUE(fs::exists(bad));
  const int status = ifom::test::run_command(launch(bad, run), run.string() + ".log", 120s);
  EXPECT_EQ(status, 2);
  EXPECT_FALSE(fs::exists(run / "pids.txt"));
  const std::string log = ifom::test::read_file(run.string() + ".log");
  EXPECT_NE(log.find("vehicle_negative_mass.yaml"), std::string::npos) << log;
  EXPECT_NE(log.find("empty_mass_kg"), std::string::npos) << log;
}

TEST(SystemStationToStation, ParticipantThatStopsAnsweringIsReportedByName) {
  const fs::path scenario_file = kSource / "scenarios" / "one_vehicle.yaml";
  const fs::path run = fresh_dir("silent_vobc");
  const fs::path log = run.string() + ".log";
  // A stopped participant (state T) is seen by the launcher as hung and named; a hung
  // VOBC is survived like a dead one (docs/design.md, "Faults"): the run completes with
  // faults. (A participant silent for another reason is named by the process waiting for
  // it after the step timeout: ComponentPlantNode.ReportsTheSilentVobcAsAFault.)
  ChildProcess launcher(
      launch(scenario_file, run, {"--rate", "5", "--step-timeout", "2", "--startup-timeout", "10"}),
      log);
  const fs::path pids = run / "pids.txt";
  const int vobc_pid =
      std::stoi(wait_for_line(pids, std::regex("^vobc\\.V1 ([0-9]+)"), 60s, launcher));
  // Let the run get going (paced at 5x), then freeze the VOBC: it no longer answers.
  wait_for_line(run / "vehicles" / "V1.progress", std::regex("^[1-9]"), 60s, launcher);
  ASSERT_EQ(::kill(vobc_pid, SIGSTOP), 0);
  // Paced, the run lasts about 40 s; on a loaded machine its end takes longer (each of the
  // others' writers waits up to 5 s for the stopped VOBC's acknowledgment), so the bound
  // is the system tests' own, not a guess at the run's length (60 s was once too short).
  const auto status = launcher.wait_for(kRunTimeout);
  ::kill(vobc_pid, SIGCONT);
  ASSERT_TRUE(status.has_value()) << "the run hung";
  EXPECT_EQ(*status, 5) << "completed with faults";
  const std::string text = ifom::test::read_file(log);
  EXPECT_NE(text.find("FAULT: vobc.V1 status 147 (hung"), std::string::npos) << text;
  EXPECT_NE(text.find("completed with faults"), std::string::npos) << text;
}

} // namespace

namespace {

// The launcher's pids.txt: process name -> PID.
std::map<std::string, int> started_processes(const fs::path &run) {
  std::map<std::string, int> pids;
  std::ifstream in(run / "pids.txt");
  std::string name;
  for (int pid = 0; in >> name >> pid;) {
    pids[name] = pid;
  }
  return pids;
}

std::vector<int> cpus_of(int pid) {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(pid, sizeof set, &set) != 0) {
    return {};
  }
  std::vector<int> cpus;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &set)) {
      cpus.push_back(cpu);
    }
  }
  return cpus;
}

TEST(SystemStationToStation, InterruptStopsEveryProcess) {
  const fs::path scenario_file = kSource / "scenarios" / "one_vehicle.yaml";
  const fs::path run = fresh_dir("interrupted");
  const fs::path log = run.string() + ".log";
  ChildProcess launcher(launch(scenario_file, run, {"--rate", "1"}), log);
  wait_for_line(run / "vehicles" / "V1.progress", std::regex("^[1-9]"), 60s, launcher);
  std::vector<int> pids;
  for (const auto &[name, pid] : started_processes(run)) {
    pids.push_back(pid);
    // --placement free (the default): the kernel's scheduling, the launcher's CPUs
    EXPECT_EQ(sched_getscheduler(pid), SCHED_OTHER) << name;
    EXPECT_EQ(cpus_of(pid), cpus_of(0)) << name;
  }
  ASSERT_EQ(pids.size(), 4u) << "oc, ats, plant.V1, vobc.V1";
  ASSERT_EQ(::kill(launcher.pid(), SIGINT), 0); // what Ctrl-C sends the launcher
  const auto status = launcher.wait_for(60s);
  ASSERT_TRUE(status.has_value()) << "the launcher did not stop";
  EXPECT_EQ(*status, 130);
  EXPECT_EQ(ifom::test::read_file(run / "status.txt"), "interrupted\n");
  for (const int pid : pids) {
    EXPECT_NE(::kill(pid, 0), 0) << "process " << pid << " is still running";
  }
}

// --placement paired: the vehicle's plant and VOBC on one CPU, every process SCHED_BATCH.
TEST(SystemStationToStation, PairedPlacementPutsAVehiclesProcessesOnOneCpu) {
  const fs::path scenario_file = kSource / "scenarios" / "one_vehicle.yaml";
  const fs::path bad = fresh_dir("placement_bad");
  EXPECT_EQ(ifom::test::run_command(launch(scenario_file, bad, {"--placement", "spread"}),
                                    bad.string() + ".log", 60s),
            64);
  EXPECT_FALSE(fs::exists(bad / "pids.txt"));

  const fs::path run = fresh_dir("placement_paired");
  ChildProcess launcher(launch(scenario_file, run, {"--rate", "5", "--placement", "paired"}),
                        run.string() + ".log");
  wait_for_line(run / "vehicles" / "V1.progress", std::regex("^[1-9]"), 60s, launcher);
  const auto pids = started_processes(run);
  ASSERT_EQ(pids.size(), 4u) << "oc, ats, plant.V1, vobc.V1";
  for (const auto &[name, pid] : pids) {
    EXPECT_EQ(sched_getscheduler(pid), SCHED_BATCH) << name;
  }
  const std::vector<int> plant_cpus = cpus_of(pids.at("plant.V1"));
  ASSERT_EQ(plant_cpus.size(), 1u);
  EXPECT_EQ(cpus_of(pids.at("vobc.V1")), plant_cpus);
  const std::vector<int> mine = cpus_of(0);
  EXPECT_NE(std::find(mine.begin(), mine.end(), plant_cpus[0]), mine.end())
      << "a CPU this process may use";
  EXPECT_EQ(cpus_of(pids.at("oc")), mine);
  EXPECT_EQ(cpus_of(pids.at("ats")), mine);
  ASSERT_EQ(::kill(launcher.pid(), SIGINT), 0);
  const auto status = launcher.wait_for(60s);
  ASSERT_TRUE(status.has_value()) << "the launcher did not stop";
  EXPECT_EQ(*status, 130);
}

} // namespace
