// System tier, operator tools: a forecast injected into a running simulation from
// outside the launcher (launch_scripts/forecast.sh), as a user would; bad input is
// refused by the tool before anything is sent, and the ATS refuses a replayed one and
// keeps running; the operator's monitor (launch_scripts/monitor.sh --once) shows the live
// fleet. Extremes (1e308, the largest double, times of 1e300, a time already past)
// through the tool and through a raw DDS writer of the forecast topic leave the fleet's
// orders as they were. A burst of 1,000 forecasts a second from the tool and a monitor
// joining and leaving every second leave a run's recordings as they were.
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "process.hpp"
#include "system_run.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <mutex>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ifom::test::ChildProcess;
using ifom::test::fresh_dir;
using ifom::test::kBuild;
using ifom::test::kRunTimeout;
using ifom::test::kSource;
using ifom::test::launch;
using ifom::test::read_file;
using ifom::test::recording_files;
using ifom::test::run_command;
using ifom::test::wait_for_line;

// The tool with `args`, waiting up to 60 s for the run's ATS (the tool's default, 10 s, is
// an operator's patience at a live run, shorter than a loaded machine's start-up).
int forecast(const fs::path &run, const std::vector<std::string> &args, const fs::path &log) {
  std::vector<std::string> argv{"/usr/bin/env", "IFOM_BUILD_DIR=" + kBuild.string(), "/bin/bash",
                                (kSource / "launch_scripts" / "forecast.sh").string(),
                                run.string(), "--wait", "60"};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_command(argv, log, 60s);
}

// A DDS writer of ifom/ats/forecast that skips the operator tool, and the ATS's
// simulated time from its SimStatus.
class RawForecaster {
public:
  explicit RawForecaster(int domain)
      : participant_("system_test_raw_forecast", domain, kSource / "config" / "qos_profiles.xml"),
        writer_(participant_, ifom::dds::kTopicForecast, ifom::dds::QosKind::durable_state),
        status_(participant_, ifom::dds::kTopicSimStatus, ifom::dds::QosKind::durable_state,
                [this](const ifom::msg::SimStatus &status) {
                  if (status.participant().to_string() == "ats") {
                    std::lock_guard lock(mutex_);
                    ats_time_s_ = status.sim_time_s();
                  }
                }) {}
  ~RawForecaster() { participant_.close(); }
  // Waits (on the launcher, which must not end first) until the ATS reads the topic.
  bool matched(ChildProcess &launcher) {
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    while (writer_.matched_readers() == 0 && std::chrono::steady_clock::now() < deadline) {
      if (launcher.wait_for(50ms)) {
        return false;
      }
    }
    return writer_.matched_readers() > 0;
  }
  // Waits until the ATS's simulated time is past time_s.
  bool ats_past(double time_s, ChildProcess &launcher) {
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    while (std::chrono::steady_clock::now() < deadline) {
      {
        std::lock_guard lock(mutex_);
        if (ats_time_s_ > time_s) {
          return true;
        }
      }
      if (launcher.wait_for(50ms)) {
        return false;
      }
    }
    return false;
  }
  // Writes one up forecast and waits for the ATS's acknowledgment.
  bool send(std::uint32_t sequence, double kp, double issued_s, double from_s, double until_s) {
    ifom::msg::PassengerFlowForecast sample;
    sample.direction(ifom::msg::DIRECTION_UP);
    sample.sequence_number(sequence);
    sample.kp(kp);
    sample.issued_time_s(issued_s);
    sample.valid_from_s(from_s);
    sample.valid_until_s(until_s);
    sample.issuer("raw");
    writer_.write(sample);
    return writer_.wait_for_acknowledgments(std::chrono::milliseconds(10000));
  }

private:
  ifom::dds::Participant participant_;
  ifom::dds::Writer<ifom::msg::PassengerFlowForecastPubSubType> writer_;
  std::mutex mutex_;
  double ats_time_s_{-1.0};
  ifom::dds::Reader<ifom::msg::SimStatusPubSubType> status_;
};

TEST(SystemOperator, ForecastsReachTheAtsOfALiveRunAndBadOnesAreRefused) {
  const fs::path run = fresh_dir("operator_forecast");
  const fs::path log = run.string() + ".log";
  // Paced at 3x: the run lasts about 60 s, long enough to inject into it (each raw
  // forecast waits for its acknowledgment, up to a heartbeat period of a few seconds).
  ChildProcess launcher(launch(kSource / "scenarios" / "one_vehicle.yaml", run, {"--rate", "3"}),
                        log);
  wait_for_line(run / "domain.txt", std::regex("^[0-9]+$"), 60s, launcher);

  // A schedule replayed over the run's simulated time, in the background: each forecast
  // is sent 20 s of simulated time ahead (about 7 s of wall time at 3x, room for a
  // reliable writer's repair), so it comes into force at exactly its time. The tool may
  // start before the run's ATS: it waits up to 60 s for it (as forecast() does).
  const fs::path schedule = run.string() + ".schedule.csv";
  {
    std::ofstream out(schedule);
    out << "time_s,direction,kp\n100,down,0.5\n130,down,0.1\n";
  }
  const fs::path replay_log = run.string() + ".replay.log";
  ChildProcess replay({"/usr/bin/env", "IFOM_BUILD_DIR=" + kBuild.string(), "/bin/bash",
                       (kSource / "launch_scripts" / "forecast.sh").string(), run.string(),
                       "--schedule", schedule.string(), "--lead", "20", "--wait", "60",
                       "--issuer", "schedule"},
                      replay_log);
  // A schedule out of order is refused whole, nothing sent.
  const fs::path bad_schedule = run.string() + ".bad.csv";
  {
    std::ofstream out(bad_schedule);
    out << "50,up,0.5\n40,up,0.2\n";
  }
  const fs::path tool_log = run.string() + ".forecast.log";
  EXPECT_EQ(forecast(run, {"--schedule", bad_schedule.string()}, tool_log), 2);
  EXPECT_NE(read_file(tool_log).find("out of order"), std::string::npos) << read_file(tool_log);
  EXPECT_EQ(forecast(run, {"--direction", "up", "--kp", "1.3", "--sequence", "7"}, tool_log), 0)
      << read_file(tool_log);
  // The operator's live view (tools/monitor): one snapshot of the running fleet.
  const fs::path monitor_log = run.string() + ".monitor.log";
  EXPECT_EQ(
      run_command({"/usr/bin/env", "IFOM_BUILD_DIR=" + kBuild.string(), "/bin/bash",
                   (kSource / "launch_scripts" / "monitor.sh").string(), run.string(), "--once"},
                  monitor_log, 60s),
      0)
      << read_file(monitor_log);
  const std::string snapshot = read_file(monitor_log);
  EXPECT_NE(snapshot.find("ifom_monitor: one_vehicle, simulated time"), std::string::npos)
      << snapshot;
  EXPECT_TRUE(std::regex_search(
      snapshot, std::regex("\nV1 +SVOM +- +B +MAIN +[0-9.]+ +[-AB] +[0-9.]+ +4000 +0 ")))
      << snapshot;
  EXPECT_TRUE(std::regex_search(snapshot, std::regex("\nup +[-0-9.]+ +[0-9.]+ +0\\.15 ")))
      << snapshot;
  // Refused by the tool, nothing sent.
  EXPECT_EQ(forecast(run, {"--direction", "up", "--kp", "nan"}, tool_log), 2);
  EXPECT_NE(read_file(tool_log).find("kp is not a finite number"), std::string::npos)
      << read_file(tool_log);
  EXPECT_EQ(forecast(run, {"--direction", "sideways", "--kp", "1"}, tool_log), 2);
  EXPECT_EQ(forecast(run, {"--direction", "up", "--kp", "-0.5"}, tool_log), 2);
  // Well formed, but a replay of sequence 7: delivered, and refused by the ATS.
  EXPECT_EQ(forecast(run, {"--direction", "up", "--kp", "0.4", "--sequence", "7"}, tool_log), 0)
      << read_file(tool_log);
  // Extremes through the tool: refused, naming what is wrong.
  EXPECT_EQ(forecast(run, {"--direction", "up", "--kp", "1e308"}, tool_log), 2);
  EXPECT_NE(read_file(tool_log).find("kp 1e+308 is above the bound 100"), std::string::npos)
      << read_file(tool_log);
  EXPECT_EQ(forecast(run, {"--direction", "up", "--kp", "1", "--at", "1e300"}, tool_log), 2);
  EXPECT_NE(read_file(tool_log).find("--at 1e+300 s: the simulated time of issue must be in"),
            std::string::npos)
      << read_file(tool_log);

  // Extremes through a raw DDS writer: each refused by the ATS with its reason.
  const int domain = std::stoi(read_file(run / "domain.txt"));
  RawForecaster raw(domain);
  ASSERT_TRUE(raw.matched(launcher)) << "the ATS did not match the raw writer";
  constexpr double kLargest = std::numeric_limits<double>::max();
  EXPECT_TRUE(raw.send(100, 1e308, -1.0, -1.0, 899.0));
  EXPECT_TRUE(raw.send(101, kLargest, -1.0, -1.0, 899.0));
  EXPECT_TRUE(raw.send(102, std::numeric_limits<double>::infinity(), -1.0, -1.0, 899.0));
  EXPECT_TRUE(raw.send(103, 1.3, 1e300, 1e300, 1e300 + 900.0));
  EXPECT_TRUE(raw.send(104, 1.3, -1.0, -1.0, 1e300));
  // Valid from a time already past: clamped to now by the ATS; through the tool, refused.
  const double accepted_s = std::stod(
      wait_for_line(run / "logs" / "ats.log",
                    std::regex("forecast up Kp 1.3 from operator \\(sequence 7, valid ([0-9.]+)-"),
                    60s, launcher));
  ASSERT_TRUE(raw.ats_past(accepted_s + 2.0, launcher)) << "the ATS's time did not advance";
  EXPECT_TRUE(raw.send(105, 1.3, accepted_s + 0.5, accepted_s + 0.5, accepted_s + 900.0));
  EXPECT_EQ(forecast(run, {"--direction", "up", "--kp", "1.3", "--at", std::to_string(accepted_s)},
                     tool_log),
            2);
  EXPECT_NE(read_file(tool_log).find("s is already past, the run is at"), std::string::npos)
      << read_file(tool_log);

  const auto status = launcher.wait_for(kRunTimeout);
  ASSERT_TRUE(status.has_value()) << "the run did not finish";
  EXPECT_EQ(*status, 0) << read_file(log);
  const std::string ats = read_file(run / "logs" / "ats.log");
  EXPECT_NE(ats.find("forecast up Kp 1.3 from operator (sequence 7"), std::string::npos) << ats;
  EXPECT_NE(ats.find("accepted"), std::string::npos) << ats;
  EXPECT_NE(ats.find("refused: sequence 7 is not after the last accepted 7"), std::string::npos)
      << ats;
  EXPECT_EQ(ats.find("Kp nan"), std::string::npos) << ats;
  for (const char *refusal :
       {"(sequence 100, valid", "refused: kp 1e+308 is above", "refused: kp 1.79769e+308 is above",
        "refused: kp is not a finite number", "refused: issued_time_s 1e+300 s is after 180 s",
        "refused: validity 1e+300 s is longer than 86400 s", "clamped to start now"}) {
    EXPECT_NE(ats.find(refusal), std::string::npos) << refusal << "\n" << ats;
  }
  // The fleet's orders are the initial one of V1: nothing withdrawn, nothing overflowed.
  const std::string orders = read_file(run / "operation" / "orders.csv");
  EXPECT_EQ(std::count(orders.begin(), orders.end(), '\n'), 2) << orders;
  EXPECT_NE(orders.find(",V1,"), std::string::npos) << orders;

  const auto replayed = replay.wait_for(60s);
  ASSERT_TRUE(replayed.has_value());
  EXPECT_EQ(*replayed, 0) << read_file(replay_log);
  // The ATS judged each scheduled forecast at its time: Kp 0.5 against no vehicle going
  // down is short by more than Kq; Kp 0.1 is within Kq of Kc 0.
  const std::string decisions = read_file(run / "operation" / "decisions.csv");
  EXPECT_NE(decisions.find("\n100,down,add,"), std::string::npos) << decisions;
  EXPECT_NE(decisions.find("\n130,down,keep,"), std::string::npos) << decisions;
  EXPECT_NE(decisions.find(",up,add,"), std::string::npos) << decisions; // Kp 1.3
  EXPECT_EQ(decisions.find("withdraw"), std::string::npos) << decisions;
  EXPECT_EQ(decisions.find("-2147483648"), std::string::npos) << decisions;
  const std::string capacity = read_file(run / "operation" / "capacity.csv");
  EXPECT_NE(capacity.find("\n100,down,0.5"), std::string::npos) << capacity;
}

// The burst and the churn (issue 16): two runs of one scenario side by side, each given
// the same forecast ahead of its time (up Kp 1.3 from 60 s, sequence 7, accepted, comes
// into force at 60 s whenever it arrived); the second also gets the same forecast 3,000
// times at 1,000 a second (every copy a replay of sequence 7, refused by the ATS without
// changing anything) and a monitor joining, taking a snapshot and leaving, again and
// again a second apart. Both record the same bytes.
TEST(SystemOperator, ABurstOfForecastsAndMonitorChurnLeaveTheRecordingsAsTheyWere) {
  const fs::path scenario = kSource / "scenarios" / "one_vehicle.yaml";
  const fs::path plain = fresh_dir("forecast_burst_plain");
  const fs::path busy = fresh_dir("forecast_burst_busy");
  // Paced at 9x: 180 s of simulated time in about 20 s of wall time, 60 s in about 7 s.
  ChildProcess plain_run(launch(scenario, plain, {"--rate", "9"}), plain.string() + ".log");
  ChildProcess busy_run(launch(scenario, busy, {"--rate", "9"}), busy.string() + ".log");
  wait_for_line(plain / "domain.txt", std::regex("^[0-9]+$"), 60s, plain_run);
  wait_for_line(busy / "domain.txt", std::regex("^[0-9]+$"), 60s, busy_run);
  const std::vector<std::string> ahead{"--direction", "up", "--kp", "1.3",
                                       "--sequence",  "7",  "--at", "60"};
  EXPECT_EQ(forecast(plain, ahead, plain.string() + ".forecast.log"), 0)
      << read_file(plain.string() + ".forecast.log");
  EXPECT_EQ(forecast(busy, ahead, busy.string() + ".forecast.log"), 0)
      << read_file(busy.string() + ".forecast.log");

  // A burst of none, or at no pace, is bad input: refused, nothing sent.
  const fs::path refused_log = busy.string() + ".refused.log";
  EXPECT_EQ(forecast(busy, {"--direction", "up", "--kp", "1", "--repeat", "0"}, refused_log), 2);
  EXPECT_NE(read_file(refused_log).find("--repeat 0: send at least once"), std::string::npos)
      << read_file(refused_log);
  EXPECT_EQ(forecast(busy, {"--direction", "up", "--kp", "1", "--repeat", "9", "--rate", "0"},
                     refused_log),
            2);
  EXPECT_NE(read_file(refused_log).find("--rate 0 /s: must be in (0, 100000] /s"),
            std::string::npos)
      << read_file(refused_log);

  const fs::path burst_log = busy.string() + ".burst.log";
  ChildProcess burst({"/usr/bin/env", "IFOM_BUILD_DIR=" + kBuild.string(), "/bin/bash",
                      (kSource / "launch_scripts" / "forecast.sh").string(), busy.string(),
                      "--wait", "60", "--direction", "up", "--kp", "1.3", "--sequence", "7",
                      "--repeat", "3000", "--rate", "1000"},
                     burst_log);
  int monitors = 0;
  int snapshots = 0;
  const fs::path monitor_log = busy.string() + ".monitor.log";
  do {
    ++monitors;
    snapshots += run_command({"/usr/bin/env", "IFOM_BUILD_DIR=" + kBuild.string(), "/bin/bash",
                              (kSource / "launch_scripts" / "monitor.sh").string(), busy.string(),
                              "--once", "--timeout", "10"},
                             monitor_log, 30s) == 0;
  } while (!busy_run.wait_for(1s));
  const auto burst_status = burst.wait_for(60s);
  ASSERT_TRUE(burst_status.has_value()) << "the burst did not end";
  EXPECT_EQ(*burst_status, 0) << read_file(burst_log);
  // Paced from its start: 3,000 writes at 1,000 a second take 3 s (6 s on a busy machine).
  std::smatch took;
  const std::string burst_text = read_file(burst_log);
  ASSERT_TRUE(std::regex_search(burst_text, took, std::regex("3000 times in ([0-9.e+-]+) s")))
      << burst_text;
  EXPECT_GE(std::stod(took[1]), 2.99) << burst_text;
  EXPECT_LT(std::stod(took[1]), 6.0) << burst_text;
  EXPECT_GE(snapshots, 3) << monitors << " monitors\n" << read_file(monitor_log);

  const auto plain_status = plain_run.wait_for(kRunTimeout);
  ASSERT_TRUE(plain_status.has_value()) << "the plain run did not finish";
  EXPECT_EQ(*plain_status, 0) << read_file(plain.string() + ".log");
  const auto busy_status = busy_run.wait_for(0s);
  ASSERT_TRUE(busy_status.has_value());
  EXPECT_EQ(*busy_status, 0) << read_file(busy.string() + ".log");
  // Both accepted the forecast ahead of 60 s (not clamped: it came in time); the busy
  // run's ATS refused the burst's copies (a reliable writer of depth 1 may replace some).
  const std::regex accepted("forecast up Kp 1.3 from operator \\(sequence 7, valid 60-960 s\\) "
                            "accepted\n");
  const std::string plain_ats = read_file(plain / "logs" / "ats.log");
  const std::string busy_ats = read_file(busy / "logs" / "ats.log");
  EXPECT_TRUE(std::regex_search(plain_ats, accepted)) << plain_ats;
  EXPECT_TRUE(std::regex_search(busy_ats, accepted)) << busy_ats;
  const std::string replay = "refused: sequence 7 is not after the last accepted 7";
  std::size_t refused = 0;
  for (auto at = busy_ats.find(replay); at != std::string::npos;
       at = busy_ats.find(replay, at + 1)) {
    ++refused;
  }
  EXPECT_GE(refused, 1000u) << busy_ats; // 3,000 of 3,000 came on a loaded machine
  EXPECT_EQ(plain_ats.find(replay), std::string::npos) << plain_ats;
  // The forecast mattered: the ATS judged up at 60 s in both.
  EXPECT_NE(read_file(plain / "operation" / "decisions.csv").find("\n60,up,"), std::string::npos);

  const std::vector<fs::path> files = recording_files(plain);
  ASSERT_EQ(files.size(), 1u + 3u) << "V1, capacity/decisions/orders";
  for (const fs::path &file : files) {
    ASSERT_TRUE(fs::exists(busy / file)) << file;
    EXPECT_TRUE(read_file(plain / file) == read_file(busy / file)) << file << " differs";
  }
}

} // namespace
