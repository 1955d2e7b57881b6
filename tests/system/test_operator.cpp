// System tier, operator tools: a forecast injected into a running simulation from
// outside the launcher (launch_scripts/forecast.sh), as a user would; bad input is
// refused by the tool before anything is sent, and the ATS refuses a replayed one and
// keeps running.
#include "process.hpp"
#include "system_run.hpp"

#include <gtest/gtest.h>

#include <fstream>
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
using ifom::test::run_command;
using ifom::test::wait_for_line;

int forecast(const fs::path &run, const std::vector<std::string> &args, const fs::path &log) {
  std::vector<std::string> argv{"/usr/bin/env", "IFOM_BUILD_DIR=" + kBuild.string(), "/bin/bash",
                                (kSource / "launch_scripts" / "forecast.sh").string(),
                                run.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_command(argv, log, 60s);
}

TEST(SystemOperator, ForecastsReachTheAtsOfALiveRunAndBadOnesAreRefused) {
  const fs::path run = fresh_dir("operator_forecast");
  const fs::path log = run.string() + ".log";
  // Paced at 5x: the run lasts about 30 s, long enough to inject into it.
  ChildProcess launcher(launch(kSource / "scenarios" / "one_vehicle.yaml", run, {"--rate", "5"}),
                        log);
  wait_for_line(run / "domain.txt", std::regex("^[0-9]+$"), 60s, launcher);

  // A schedule replayed over the run's simulated time, in the background: each forecast
  // is sent 5 s of simulated time ahead, so it comes into force at exactly its time.
  const fs::path schedule = run.string() + ".schedule.csv";
  {
    std::ofstream out(schedule);
    out << "time_s,direction,kp\n100,down,0.5\n130,down,0.1\n";
  }
  const fs::path replay_log = run.string() + ".replay.log";
  ChildProcess replay({"/usr/bin/env", "IFOM_BUILD_DIR=" + kBuild.string(), "/bin/bash",
                       (kSource / "launch_scripts" / "forecast.sh").string(), run.string(),
                       "--schedule", schedule.string(), "--issuer", "schedule"},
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
  // Refused by the tool, nothing sent.
  EXPECT_EQ(forecast(run, {"--direction", "up", "--kp", "nan"}, tool_log), 2);
  EXPECT_NE(read_file(tool_log).find("kp is not a finite number"), std::string::npos)
      << read_file(tool_log);
  EXPECT_EQ(forecast(run, {"--direction", "sideways", "--kp", "1"}, tool_log), 2);
  EXPECT_EQ(forecast(run, {"--direction", "up", "--kp", "-0.5"}, tool_log), 2);
  // Well formed, but a replay of sequence 7: delivered, and refused by the ATS.
  EXPECT_EQ(forecast(run, {"--direction", "up", "--kp", "0.4", "--sequence", "7"}, tool_log), 0)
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

  const auto replayed = replay.wait_for(60s);
  ASSERT_TRUE(replayed.has_value());
  EXPECT_EQ(*replayed, 0) << read_file(replay_log);
  // The ATS judged each scheduled forecast at its time: Kp 0.5 against no vehicle going
  // down is short by more than Kq; Kp 0.1 is within Kq of Kc 0.
  const std::string decisions = read_file(run / "operation" / "decisions.csv");
  EXPECT_NE(decisions.find("\n100,down,add,"), std::string::npos) << decisions;
  EXPECT_NE(decisions.find("\n130,down,keep,"), std::string::npos) << decisions;
  EXPECT_NE(decisions.find(",up,add,"), std::string::npos) << decisions; // Kp 1.3
  const std::string capacity = read_file(run / "operation" / "capacity.csv");
  EXPECT_NE(capacity.find("\n100,down,0.5"), std::string::npos) << capacity;
}

} // namespace
