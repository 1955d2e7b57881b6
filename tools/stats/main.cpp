// ifom_stats: a table per topic of Fast DDS's statistics (tools/stats/README.md).
//
//   ifom_stats RUN_DIR [--interval S] [--csv FILE]   # RUN_DIR/domain.txt gives the domain
//   ifom_stats --domain N [...]
//
// Reads the statistics topics of participants started with statistics on
// (run_scenario.sh --statistics) and prints, every --interval seconds of wall time and
// at the end, per topic: latency samples, median and 99th percentile latency, DATA
// sent per second, throughput, resent DATA, HEARTBEATs and ACKNACKs. Ends on SIGINT/SIGTERM,
// when RUN_DIR/status.txt appears, or when every participant it saw has left.
// Exit status: 0 done; 2 bad input; 4 DDS error; 64 bad command line.
#include "ifom/common/cli.hpp"
#include "ifom/dds/lockstep.hpp"
#include "node/stats_bus.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
constexpr int kExitBadInput = 2;
constexpr int kExitDds = 4;
constexpr auto kPoll = std::chrono::milliseconds(50);
constexpr double kMinInterval_s = 0.05;
constexpr double kMaxInterval_s = 3600.0;
constexpr const char *kClearScreen = "\033[H\033[2J";

} // namespace

int main(int argc, char **argv) {
  std::string run_dir;
  std::string csv_file;
  int domain = 0;
  double interval_s = 2.0;
  ifom::cli::CommandLine command_line(
      "ifom_stats",
      "Fast DDS statistics of a run (run_scenario.sh --statistics) per topic: latency "
      "(median, 99th percentile), DATA sent per second, throughput, resends, heartbeats, "
      "acknacks; printed while the run goes on and at its end.\n"
      "Exit status: 0 done; 2 bad input; 4 DDS error; 64 usage.");
  CLI::App &app = command_line.app();
  CLI::Option *domain_option =
      command_line.add_run_dir(run_dir, domain, "; the table ends when its status.txt appears");
  command_line
      .add_number("--interval", interval_s,
                  "wall time between tables, in [0.05, 3600] [s] (default 2)",
                  ifom::cli::Sign::positive)
      ->type_name("S");
  app.add_option("--csv", csv_file, "also write the final table to FILE (CSV)")->type_name("FILE");
  if (const auto status = command_line.parse(argc, argv, ifom::cli::kExitUsage, kExitBadInput)) {
    return *status;
  }
  if (run_dir.empty() && domain_option->count() == 0) {
    std::cerr << "ifom_stats: give a RUN_DIR or --domain (or $IFOM_DOMAIN_ID)\n\n" << app.help();
    return ifom::cli::kExitUsage;
  }
  if (interval_s < kMinInterval_s || interval_s > kMaxInterval_s) {
    std::cerr << "error: --interval " << interval_s << " s: must be in [0.05, 3600] s\n";
    return kExitBadInput;
  }
  const fs::path run = run_dir;
  if (!run_dir.empty() && !ifom::cli::take_run_domain(run, *domain_option, domain)) {
    return kExitBadInput;
  }
  // The reader's own participant publishes no statistics (they would be its own
  // readers' latencies, mixed into the run's).
  ::unsetenv("FASTDDS_STATISTICS");
  ifom::dds::install_stop_handlers();
  const bool terminal = ::isatty(STDOUT_FILENO) == 1;
  try {
    ifom::stats::StatsBus bus(domain, IFOM_QOS_PROFILES);
    auto next = Clock::now();
    while (!ifom::dds::stop_requested() && !bus.run_left() &&
           (run_dir.empty() || !fs::exists(run / "status.txt"))) {
      if (Clock::now() >= next) {
        std::cout << (terminal ? kClearScreen : "\n") << bus.render() << std::flush;
        next +=
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(interval_s));
      }
      std::this_thread::sleep_for(kPoll);
    }
    std::cout << "\nifom_stats: at the end (" << bus.latency_samples() << " latency samples)\n"
              << bus.render() << std::flush;
    if (!csv_file.empty()) {
      std::ofstream out(csv_file);
      out << bus.csv();
      if (!out) {
        std::cerr << "error: cannot write " << csv_file << "\n";
        return kExitBadInput;
      }
    }
  } catch (const ifom::dds::DdsError &error) {
    std::cerr << "DDS error: " << error.what() << "\n";
    ifom::dds::flush_middleware_log();
    return kExitDds;
  }
  ifom::dds::flush_middleware_log();
  return 0;
}
