// System tier, faults (docs/design.md, "Faults"): the middle vehicle's VOBC of the
// reference formation dies in cruise and the run goes on to its end:
// - injected by the scenario (a crash, a hang or a stall, at 30 s): the same bytes run
//   after run;
// - killed from outside with SIGKILL: the same safe outcome;
// - with --on-fault stop the first death ends the run, as before;
// - a plant's crash ends the run as failed;
// - the OC's and the ATS's crashes (injected, or SIGKILL from outside) are restarted by
//   the launcher, and the restarted node resumes from its journal: injected, the run
//   records the same bytes as without the faults.
// Safe outcome: V2's plant stops on its own emergency brake, no two vehicles closer
// than L_safe, the launcher's status names the fault and says "completed with faults".
#include "process.hpp"
#include "system_run.hpp"

#include "ifom/common/csv.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/common/vehicle_records.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstdint>
#include <fstream>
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
using ifom::test::recording_files;
using ifom::test::wait_for_line;

constexpr int kCompletedWithFaults = 5; // launch_scripts/run_scenario.sh
constexpr int kRunFailed = 3;
const std::vector<std::string> kMembers{"V1", "V2", "V3"}; // front to back

const std::string kCrashed = "vobc.V2 status 137 (killed by signal 9)";
const std::string kHung = "vobc.V2 status 147 (hung: stopped, not answering)";

// The safe outcome of a run in which vobc.V2 failed (`fault`, as status.txt names it) at
// or after `fault_after_s`.
void expect_safe_outcome(const fs::path &run, const ifom::config::Scenario &scenario,
                         double fault_after_s, const std::string &fault = kCrashed) {
  std::vector<Csv> csv;
  for (const auto &id : kMembers) {
    csv.emplace_back(run / "vehicles" / (id + ".csv"));
    ASSERT_EQ(csv.back().rows(), scenario.final_step()) << id << ": the run went on to its end";
  }
  const Csv &v2 = csv[1];
  const std::size_t last = v2.rows() - 1;
  EXPECT_EQ(v2.at(last, "speed_mps"), 0.0) << "V2 stands";
  EXPECT_EQ(v2.at(last, "cmd_emergency"), 1.0) << "on its plant's emergency brake";
  double first_emergency_s = -1.0;
  for (std::size_t i = 0; i < v2.rows() && first_emergency_s < 0.0; ++i) {
    if (v2.at(i, "cmd_emergency") != 0.0) {
      first_emergency_s = v2.at(i, "time_s");
    }
  }
  EXPECT_GE(first_emergency_s, fault_after_s) << "no emergency brake before the fault";
  EXPECT_EQ(csv[2].at(last, "speed_mps"), 0.0) << "V3 stopped behind it";
  EXPECT_GT(csv[0].at(last, "speed_mps"), 0.0) << "V1 runs on";
  const double l_safe_m = scenario.controller.safety_margin_m;
  for (std::size_t k = 1; k < kMembers.size(); ++k) {
    const double ahead_length_m = scenario.vehicle(kMembers[k - 1]).params.length_m;
    double smallest_m = 1e9;
    for (std::size_t i = 0; i < csv[k].rows(); ++i) {
      smallest_m = std::min(smallest_m, csv[k - 1].at(i, "position_m") - ahead_length_m -
                                            csv[k].at(i, "position_m"));
    }
    EXPECT_GT(smallest_m, l_safe_m) << kMembers[k - 1] << "-" << kMembers[k];
  }
  const std::string status = read_file(run / "status.txt");
  EXPECT_NE(status.find("completed with faults: " + fault), std::string::npos) << status;
  EXPECT_NE(read_file(run / "report.json").find("\"faults\""), std::string::npos);
}

// The pid of vobc.V2 as the launcher wrote it in `run`/pids.txt; 0 if none.
int vobc_v2_pid(const fs::path &run) {
  std::smatch match;
  const std::string pids = read_file(run / "pids.txt");
  return std::regex_search(pids, match, std::regex("(^|\n)vobc\\.V2 ([0-9]+)"))
             ? std::stoi(match[2])
             : 0;
}

// A process to kill from outside once V1's plant is past `after_s` of simulated time.
struct Kill {
  std::string process;
  double after_s;
};

// Starts the launcher `command` (run folder `run`, its output in <run>.log), sends SIGKILL
// to each process of `kills` in turn (its pid from pids.txt, the first line naming it),
// and returns the launcher's exit status (-1: it ended before a kill or not in time).
int run_and_kill(const std::vector<std::string> &command, const fs::path &run,
                 const std::vector<Kill> &kills) {
  ChildProcess launcher(command, run.string() + ".log");
  const std::regex progress("^([0-9.]+) s of");
  for (const Kill &kill : kills) {
    const std::regex line("^" + std::regex_replace(kill.process, std::regex("\\."), "\\.") +
                          " ([0-9]+)$");
    const int pid = std::stoi(wait_for_line(run / "pids.txt", line, 60s, launcher));
    while (std::stod(wait_for_line(run / "vehicles" / "V1.progress", progress, 120s, launcher)) <
           kill.after_s) {
      if (launcher.wait_for(50ms).has_value()) {
        return -1;
      }
    }
    if (::kill(pid, SIGKILL) != 0) {
      return -1;
    }
  }
  return launcher.wait_for(kRunTimeout).value_or(-1);
}

// Runs the scenario `name` (one injected fault of vobc.V2) twice: the safe outcome and
// the same bytes each time, and the plant's rule at the fault's step.
void expect_injected_fault_run(const std::string &name, const std::string &fault) {
  const fs::path file = kSource / "scenarios" / (name + ".yaml");
  const auto scenario = ifom::config::load_scenario(file);
  ASSERT_EQ(scenario.faults.size(), 1u);
  const fs::path run_a = fresh_dir(name + "_a");
  const fs::path run_b = fresh_dir(name + "_b");
  for (const auto &run : {run_a, run_b}) {
    const fs::path log = run.string() + ".log";
    EXPECT_EQ(ifom::test::run_command(launch(file, run), log, kRunTimeout), kCompletedWithFaults)
        << read_file(log);
    expect_safe_outcome(run, scenario, scenario.faults.front().at_s, fault);
    // the launcher ended every process of the run before it exited, a hung one too
    const int pid = vobc_v2_pid(run);
    ASSERT_GT(pid, 0);
    EXPECT_NE(::kill(pid, 0), 0) << "vobc.V2 (pid " << pid << ") outlived the run";
  }
  for (const auto &csv : {"V1.csv", "V2.csv", "V3.csv", "V2.fail_safe.csv"}) {
    EXPECT_EQ(read_file(run_a / "vehicles" / csv), read_file(run_b / "vehicles" / csv)) << csv;
  }
  // The plant's rule: commands up to step k - 1, the last one to k + d - 1, EB from k + d.
  const auto fail_safe =
      ifom::csv::read(run_a / "vehicles" / "V2.fail_safe.csv", ifom::records::kFailSafeColumns);
  ASSERT_EQ(fail_safe.size(), 1u);
  const auto &fields = fail_safe.front().fields;
  const std::uint32_t k = scenario.faults.front().step;
  const auto d = static_cast<std::uint32_t>(
      std::lround(scenario.vehicle("V2").params.command_deadline_s / scenario.period_s));
  EXPECT_EQ(fields[1], "vobc.V2");
  EXPECT_EQ(fields[2], std::to_string(k));
  EXPECT_EQ(fields[4], std::to_string(k + d));
}

TEST(SystemFaults, InjectedVobcCrashIsSafeAndRecordsTheSameBytes) {
  expect_injected_fault_run("fault_vobc_crash", kCrashed);
}

// A hang: the process stops (SIGSTOP) and stays alive; the launcher names it hung, the
// others react as to a crash, and the launcher ends it at the run's end.
TEST(SystemFaults, InjectedVobcHangIsSafeAndRecordsTheSameBytes) {
  expect_injected_fault_run("fault_vobc_hang", kHung);
}

// A stall: the process goes on running but its node answers nothing (a deadlock); the
// launcher sees it not waiting while every other node waits for it, ends it, and the
// others react as to a crash.
TEST(SystemFaults, InjectedVobcStallIsSafeAndRecordsTheSameBytes) {
  expect_injected_fault_run(
      "fault_vobc_stall",
      "vobc.V2 status 150 (stalled: not answering while running, ended by the launcher)");
}

TEST(SystemFaults, VobcKilledFromOutsideInCruiseStopsSafelyAndTheRunCompletes) {
  const fs::path file = kSource / "scenarios" / "fault_vobc_kill.yaml";
  const auto scenario = ifom::config::load_scenario(file);
  const fs::path run = fresh_dir("fault_kill");
  const fs::path log = run.string() + ".log";
  // In cruise (about 18.5 m/s from 27 s on, three_vehicle_ifom)
  constexpr double kKillAfter_s = 28.0;
  EXPECT_EQ(run_and_kill(launch(file, run), run, {{"vobc.V2", kKillAfter_s}}), kCompletedWithFaults)
      << read_file(log);
  expect_safe_outcome(run, scenario, kKillAfter_s);
}

TEST(SystemFaults, OnFaultStopEndsTheRunAtTheFirstDeath) {
  const fs::path file = kSource / "scenarios" / "fault_vobc_crash.yaml";
  const fs::path run = fresh_dir("fault_stop");
  const fs::path log = run.string() + ".log";
  EXPECT_EQ(ifom::test::run_command(launch(file, run, {"--on-fault", "stop", "--no-report"}), log,
                                    kRunTimeout),
            kRunFailed)
      << read_file(log);
  EXPECT_EQ(read_file(run / "status.txt"), "failed: vobc.V2 status 137 (killed by signal 9)\n");
}

// A plant is the simulated vehicle: its death ends the run as failed, naming it, and
// every process of the run is ended.
TEST(SystemFaults, AnInjectedPlantCrashEndsTheRunAsFailedNamingIt) {
  const fs::path file = kSource / "scenarios" / "fault_plant_crash.yaml";
  const auto scenario = ifom::config::load_scenario(file);
  ASSERT_EQ(scenario.faults.size(), 1u);
  const fs::path run = fresh_dir("fault_plant_crash");
  const fs::path log = run.string() + ".log";
  EXPECT_EQ(ifom::test::run_command(launch(file, run), log, kRunTimeout), kRunFailed)
      << read_file(log);
  EXPECT_EQ(read_file(run / "status.txt"), "failed: plant.V2 status 137 (killed by signal 9)\n");
  EXPECT_NE(read_file(log).find("a plant is the simulated vehicle"), std::string::npos)
      << read_file(log);
  EXPECT_FALSE(fs::exists(run / "report.json")) << "no report of a failed run";
  // V1's plant stopped with the run, before its end
  const Csv v1(run / "vehicles" / "V1.csv");
  EXPECT_LT(v1.rows(), scenario.final_step());
  EXPECT_GE(v1.rows(), scenario.faults.front().step) << "it ran up to the fault";
}

// fault_wayside_crash.yaml without its faults, written beside `run` with its paths made
// absolute (they are relative to the scenarios folder).
fs::path without_faults(const fs::path &file, const fs::path &run) {
  std::string text = read_file(file);
  text = std::regex_replace(text, std::regex(R"(\.\./data/)"), (kSource / "data").string() + "/");
  text =
      std::regex_replace(text, std::regex("day_forecast: forecasts/"),
                         "day_forecast: " + (kSource / "scenarios" / "forecasts").string() + "/");
  text = std::regex_replace(text, std::regex("(^|\n)faults:(\n  - [^\n]*)*"), "$1");
  fs::create_directories(run.parent_path());
  const fs::path copy = run.string() + ".yaml";
  std::ofstream(copy) << text;
  return copy;
}

const std::string kWaysideRestarted =
    "oc status 137 (killed by signal 9), restarted; ats status 137 (killed by signal 9), "
    "restarted";

// The OC dies by SIGKILL at 62 s while the depot's exit switch moves for V6's route, the
// ATS hangs at 80 s (stopped: the launcher ends it first); the launcher restarts each, the OC
// computes its journal's 310 cycles again and completes the route it had accepted, the ATS its 400.
// The run records what the run without the faults records.
TEST(SystemFaults, InjectedWaysideCrashesAreRestartedAndTheRunRecordsTheSameBytesAsWithout) {
  const fs::path file = kSource / "scenarios" / "fault_wayside_crash.yaml";
  ASSERT_EQ(ifom::config::load_scenario(file).faults.size(), 2u);
  const fs::path faulted = fresh_dir("fault_wayside_crash");
  const fs::path plain = fresh_dir("fault_wayside_crash_without");
  const fs::path plain_file = without_faults(file, plain);
  ASSERT_TRUE(ifom::config::load_scenario(plain_file).faults.empty());
  const fs::path log = faulted.string() + ".log";
  EXPECT_EQ(ifom::test::run_command(launch(file, faulted), log, kRunTimeout), kCompletedWithFaults)
      << read_file(log);
  const fs::path plain_log = plain.string() + ".log";
  EXPECT_EQ(
      ifom::test::run_command(launch(plain_file, plain, {"--no-report"}), plain_log, kRunTimeout),
      0)
      << read_file(plain_log);
  EXPECT_EQ(read_file(faulted / "status.txt"),
            "completed with faults: oc status 137 (killed by signal 9), restarted; ats status "
            "147 (hung: stopped, not answering), restarted\n");
  const std::string oc_log = read_file(faulted / "logs" / "oc.restart1.log");
  EXPECT_NE(oc_log.find("310 cycle(s) computed again; the run goes on at step 6200"),
            std::string::npos)
      << oc_log;
  EXPECT_NE(oc_log.find("route W2-OUT SET_AND_LOCKED for V6"), std::string::npos)
      << "the restarted OC completes the route it had accepted:\n"
      << oc_log;
  const std::string ats_log = read_file(faulted / "logs" / "ats.restart2.log");
  EXPECT_NE(ats_log.find("400 cycle(s) computed again; the run goes on at step 8000"),
            std::string::npos)
      << ats_log;
  EXPECT_NE(read_file(faulted / "report.json").find("\"faults\""), std::string::npos);
  const auto files = recording_files(plain);
  ASSERT_EQ(recording_files(faulted), files);
  for (const auto &csv : files) {
    EXPECT_EQ(read_file(faulted / csv), read_file(plain / csv)) << csv;
  }
}

// SIGKILL from outside at no defined step, to the OC and then to the ATS: the launcher
// restarts each and the run completes, recorded (the same bytes are not promised: a
// cycle's outputs may have been cut short).
TEST(SystemFaults, WaysideKilledFromOutsideIsRestartedAndTheRunCompletes) {
  const fs::path source = kSource / "scenarios" / "fault_wayside_crash.yaml";
  const fs::path run = fresh_dir("fault_wayside_kill");
  const fs::path file = without_faults(source, run);
  const auto scenario = ifom::config::load_scenario(file);
  const fs::path log = run.string() + ".log";
  // the OC while the depot's exit switch moves for V6 (60-75 s), the ATS after V1's stop
  // --record: the restarted nodes append to the taps their first runs left
  EXPECT_EQ(run_and_kill(launch(file, run, {"--no-report", "--record"}), run,
                         {{"oc", 65.0}, {"ats", 85.0}}),
            kCompletedWithFaults)
      << read_file(log);
  const std::string record_log = read_file(run / "logs" / "ifom_record.log");
  EXPECT_TRUE(fs::is_regular_file(run / "recording.db3")) << record_log;
  EXPECT_NE(
      record_log.find("from " + std::to_string(2 * scenario.vehicles.size() + 2) + " tap files"),
      std::string::npos)
      << record_log;
  EXPECT_FALSE(fs::exists(run / "tap")) << "the merged taps are removed";
  EXPECT_EQ(read_file(run / "status.txt"), "completed with faults: " + kWaysideRestarted + "\n");
  for (const auto &vehicle : scenario.vehicles) {
    EXPECT_EQ(Csv(run / "vehicles" / (vehicle.id + ".csv")).rows(), scenario.final_step())
        << vehicle.id << ": the run went on to its end";
  }
  EXPECT_NE(read_file(run / "logs" / "oc.restart1.log").find("resumed from"), std::string::npos);
  EXPECT_NE(read_file(run / "logs" / "ats.restart2.log").find("resumed from"), std::string::npos);
}

} // namespace
