// ifom_record: records every sample of every topic of a run into one SQLite file
// (tools/record/README.md).
//
//   ifom_record RUN_DIR [--out FILE]       # RUN_DIR/domain.txt; default FILE RUN_DIR/recording.db3
//   ifom_record --domain N --out FILE
//   ifom_record --info FILE                # topics, types, counts, time span
//   ... [--topics T ...]                   # only these topics (default: every topic)
//   ... --tap DIR                          # the lock-step topics from the nodes' tap files
//
// An extra participant that no node waits for; it ends on SIGINT/SIGTERM and, given a
// RUN_DIR, when the launcher wrote RUN_DIR/status.txt (the run ended).
// Exit status: 0 done; 2 bad input (no domain, the file exists or is no recording);
// 4 DDS error; 5 the recording could not be written; 64 bad command line.
#include "ifom/common/cli.hpp"
#include "ifom/dds/lockstep.hpp"
#include "node/record_bus.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

namespace {

namespace fs = std::filesystem;
constexpr int kExitBadInput = 2;
constexpr int kExitDds = 4;
constexpr int kExitStore = 5;
constexpr auto kPoll = std::chrono::milliseconds(50); // wall time between looks at the run

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

} // namespace

int main(int argc, char **argv) {
  std::string run_dir;
  std::string out;
  std::string info;
  std::vector<std::string> topics;
  std::string tap_dir;
  int domain = 0;
  ifom::cli::CommandLine command_line(
      "ifom_record",
      "Records every sample of every topic of a run (CDR bytes, key, step, source timestamp, "
      "writer GUID) into one SQLite file; an extra DDS participant that no node waits for.\n"
      "Exit status: 0 done; 2 bad input; 4 DDS error; 5 the recording could not be written; "
      "64 usage.");
  CLI::App &app = command_line.app();
  CLI::Option *domain_option =
      command_line.add_run_dir(run_dir, domain, "; recording ends when its status.txt appears");
  app.add_option("--out", out, "the recording to create (default: RUN_DIR/recording.db3)")
      ->type_name("FILE");
  app.add_option("--info", info, "print what the recording FILE holds and end")->type_name("FILE");
  app.add_option("--topics", topics,
                 "record only these topics (default: all; the plants' --recorder-lag needs "
                 "ifom/vehicle/state)")
      ->type_name("TOPIC ...");
  app.add_option("--tap", tap_dir,
                 "take the lock-step topics from the tap files that the nodes (started with "
                 "--tap DIR) write into DIR, merged when the recording ends, instead of from "
                 "the bus (the launcher's --record does this)")
      ->type_name("DIR");
  if (const auto status = command_line.parse(argc, argv, ifom::cli::kExitUsage, kExitBadInput)) {
    return *status;
  }
  if (!info.empty()) {
    try {
      const ifom::record::Reader reader(info);
      std::cout << ifom::record::info_text(info, reader);
      return 0;
    } catch (const ifom::record::RecordingError &error) {
      std::cerr << "error: " << error.what() << "\n";
      return kExitBadInput;
    }
  }
  if (run_dir.empty() && (domain_option->count() == 0 || out.empty())) {
    std::cerr << "ifom_record: give a RUN_DIR, or --domain (or $IFOM_DOMAIN_ID) and --out, or "
                 "--info FILE\n\n"
              << app.help();
    return ifom::cli::kExitUsage;
  }
  if (const std::string *unknown = ifom::record::first_unknown_topic(topics)) {
    std::cerr << "error: --topics: " << *unknown << " is no topic of the data model\n";
    return kExitBadInput;
  }
  if (!tap_dir.empty() && !fs::is_directory(tap_dir)) {
    std::cerr << "error: --tap: " << tap_dir << " is no folder\n";
    return kExitBadInput;
  }
  const fs::path run = run_dir;
  if (!run_dir.empty()) {
    if (!ifom::cli::take_run_domain(run, *domain_option, domain)) {
      return kExitBadInput;
    }
    if (out.empty()) {
      out = (run / "recording.db3").string();
    }
  }
  ifom::dds::install_stop_handlers();
  try {
    ifom::record::Writer store(out);
    store.set_meta("domain", std::to_string(domain));
    store.set_meta("started_utc", utc_now());
    if (!run_dir.empty()) {
      store.set_meta("run_dir", fs::absolute(run).string());
    }
    ifom::record::Recorder recorder(store, domain, IFOM_QOS_PROFILES, topics, "recorder", tap_dir);
    std::cout << "ifom_record: recording domain " << domain << " into " << out << std::endl;
    while (!ifom::dds::stop_requested() && recorder.error().empty() &&
           (run_dir.empty() || !fs::exists(run / "status.txt"))) {
      std::this_thread::sleep_for(kPoll);
    }
    recorder.close();
    if (const std::string error = recorder.error(); !error.empty()) {
      std::cerr << "error: " << error << "\n";
      return kExitStore;
    }
    store.set_meta("ended_utc", utc_now());
    store.set_meta("samples_lost", std::to_string(recorder.lost()));
    store.set_meta("samples_superseded", std::to_string(recorder.superseded()));
    store.close();
    std::cout << "ifom_record: " << store.samples() << " samples in " << out;
    if (!tap_dir.empty()) {
      std::cout << " (" << recorder.tapped() << " of them from " << recorder.tap_files()
                << " tap files)";
    }
    std::cout << std::endl;
    if (recorder.lost() > 0) {
      std::cerr
          << "warning: " << recorder.lost()
          << " samples were lost to the recorder (they left their writers' history "
             "before it had them; a launcher run with --record takes the lock-step topics from "
             "the nodes' taps, one with --record-bus holds the plants for the recorder)\n";
    }
  } catch (const ifom::record::RecordingError &error) {
    std::cerr << "error: " << error.what() << "\n";
    return fs::exists(out) ? kExitStore : kExitBadInput;
  } catch (const ifom::dds::DdsError &error) {
    std::cerr << "DDS error: " << error.what() << "\n";
    ifom::dds::flush_middleware_log();
    return kExitDds;
  }
  ifom::dds::flush_middleware_log();
  return 0;
}
