// ifom_replay: publishes a recording of ifom_record again (tools/record/README.md).
//
//   ifom_replay FILE --domain N [--rate R] [--topics T ...] [--readers K] [--timeout S]
//
// Every sample is deserialized into its compiled type and written with its topic's QoS
// profile, in its key's partition for the vehicles' topics, in the order recorded, at R
// times the recorded pace (source timestamps; 0: as fast as the readers acknowledge).
// Exit status: 0 done (or stopped by a signal); 2 bad input; 3 fewer than K readers
// matched within the timeout; 4 DDS error; 64 bad command line.
#include "ifom/common/cli.hpp"
#include "ifom/dds/lockstep.hpp"
#include "node/record_bus.hpp"

#include <chrono>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kExitBadInput = 2;
constexpr int kExitNoReaders = 3;
constexpr int kExitDds = 4;
constexpr auto kPoll = std::chrono::milliseconds(20);
// Samples written between two waits for the readers' acknowledgments: far fewer than the
// writers' history (keep last 1000 per instance), so no reliable reader loses one.
constexpr std::uint64_t kAckBatch = 100;
constexpr auto kAckTimeout = std::chrono::seconds(10);
constexpr double kMaxTimeout_s = 3600.0;

} // namespace

int main(int argc, char **argv) {
  std::string file;
  int domain = 0;
  double rate = 1.0;
  std::vector<std::string> topics;
  int readers = 0;
  double timeout_s = 30.0;
  ifom::cli::CommandLine command_line(
      "ifom_replay",
      "Publishes a recording of ifom_record again with the same types, keys, partitions and "
      "QoS, so that any monitoring tool can read a finished run.\n"
      "Exit status: 0 done; 2 bad input; 3 too few readers matched; 4 DDS error; 64 usage.");
  CLI::App &app = command_line.app();
  app.add_option("FILE", file, "the recording (ifom_record)")->required()->type_name("FILE");
  command_line.add_domain(domain, true)->description("DDS domain to publish on, 0 to 232");
  command_line
      .add_number("--rate", rate,
                  "R times the recorded pace (source timestamps); 0: as fast as the readers "
                  "acknowledge (default 1)",
                  ifom::cli::Sign::non_negative)
      ->type_name("R");
  app.add_option("--topics", topics, "only these topics (default: all)")->type_name("TOPIC ...");
  command_line
      .add_integer("--readers", readers,
                   "wait until every writer has K matched readers before the first sample "
                   "(default 0)")
      ->type_name("K");
  command_line
      .add_number("--timeout", timeout_s,
                  "--readers: how long to wait, in (0, 3600] [s] (default 30)",
                  ifom::cli::Sign::positive)
      ->type_name("S");
  if (const auto status = command_line.parse(argc, argv, ifom::cli::kExitUsage, kExitBadInput)) {
    return *status;
  }
  if (timeout_s > kMaxTimeout_s || readers < 0) {
    std::cerr << "error: --timeout must be in (0, 3600] s and --readers >= 0\n";
    return kExitBadInput;
  }
  if (const std::string *unknown = ifom::record::first_unknown_topic(topics)) {
    std::cerr << "error: --topics: " << *unknown << " is no topic of the data model\n";
    return kExitBadInput;
  }
  std::optional<ifom::record::Reader> recording;
  try {
    recording.emplace(file);
  } catch (const ifom::record::RecordingError &error) {
    std::cerr << "error: " << error.what() << "\n";
    return kExitBadInput;
  }
  ifom::dds::install_stop_handlers();
  try {
    ifom::record::Replayer replayer(domain, IFOM_QOS_PROFILES);
    replayer.prepare(*recording, topics);
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(timeout_s));
    while (readers > 0 && !replayer.matched(readers) && !ifom::dds::stop_requested()) {
      if (Clock::now() > deadline) {
        std::cerr << "error: fewer than " << readers << " readers matched every writer in "
                  << timeout_s << " s\n";
        return kExitNoReaders;
      }
      std::this_thread::sleep_for(kPoll);
    }
    std::optional<std::int64_t> first_source_ns;
    const auto start = Clock::now();
    recording->for_each(topics, [&](const ifom::record::Sample &sample) {
      if (ifom::dds::stop_requested()) {
        return false;
      }
      if (!first_source_ns) {
        first_source_ns = sample.source_timestamp_ns;
      }
      std::this_thread::sleep_until(start +
                                    std::chrono::nanoseconds(ifom::record::replay_offset_ns(
                                        *first_source_ns, sample.source_timestamp_ns, rate)));
      replayer.write(sample);
      if (replayer.written() % kAckBatch == 0) {
        replayer.wait_for_acknowledgments(kAckTimeout);
      }
      return true;
    });
    replayer.wait_for_acknowledgments(kAckTimeout);
    std::cout << "ifom_replay: " << replayer.written() << " samples written on domain " << domain
              << std::endl;
  } catch (const std::exception &error) {
    std::cerr << "error: " << error.what() << "\n";
    ifom::dds::flush_middleware_log();
    return kExitDds;
  }
  ifom::dds::flush_middleware_log();
  return 0;
}
