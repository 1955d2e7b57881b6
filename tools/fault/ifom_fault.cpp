// ifom_fault: the launcher's notice that a process of the run has died.
//
//   ifom_fault --domain N --process NAME --exit-status S [--detail TEXT]
//
// Publishes one ProcessFault (topic ifom/sim/process_fault, durable_state QoS) for the
// nodes of the run on DDS domain N and stays until SIGTERM or SIGINT (the launcher ends
// it with the run), so that every reader, also one that matches late, gets the sample
// from it: the dead process's own writers are gone. A node that waits for an input of
// the dead process stops waiting for it and applies its fail-safe rule (docs/design.md,
// "Faults"). Participant liveliness cannot tell the nodes: they use an infinite lease.
// Exit status: 0 stopped after the notice was written; 4 DDS error; 64 bad command line.
#include "ifom/common/cli.hpp"
#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/process_faults.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

int main(int argc, char **argv) {
  int domain = -1;
  std::string process;
  std::int32_t exit_status = 0;
  std::string detail;
  ifom::cli::CommandLine command_line(
      "ifom_fault", "The launcher's notice that a process of the run died (ProcessFault).");
  CLI::App &app = command_line.app();
  command_line.add_domain(domain, true);
  app.add_option("--process", process, "the participant name of the dead process, e.g. vobc.V2")
      ->required()
      ->type_name("NAME");
  command_line
      .add_integer("--exit-status", exit_status,
                   "its exit status as its parent saw it (128 + signal when killed)")
      ->required();
  app.add_option("--detail", detail, "what the launcher saw, for operators")->type_name("TEXT");
  if (const auto status = command_line.parse(argc, argv)) {
    return *status;
  }
  if (process.empty() || process.size() > ifom::dds::kMaxProcessNameLength ||
      detail.size() > ifom::dds::kMaxFaultDetailLength) {
    std::cerr << "ifom_fault: --process 1 to " << ifom::dds::kMaxProcessNameLength
              << " characters, --detail at most " << ifom::dds::kMaxFaultDetailLength << "\n";
    return ifom::cli::kExitUsage;
  }
  try {
    ifom::dds::install_stop_handlers();
    ifom::dds::Participant participant("launcher.fault." + process, domain, IFOM_QOS_PROFILES);
    ifom::dds::Writer<ifom::msg::ProcessFaultPubSubType> writer(
        participant, ifom::dds::kTopicProcessFault, ifom::dds::QosKind::durable_state);
    ifom::msg::ProcessFault sample;
    sample.process(process);
    sample.exit_status(exit_status);
    sample.detail(detail);
    writer.write(sample);
    std::cout << "ifom_fault: " << process << " failed (exit status " << exit_status
              << "), notice written on domain " << domain << std::endl;
    constexpr std::chrono::milliseconds kPoll{100};
    while (!ifom::dds::stop_requested()) {
      std::this_thread::sleep_for(kPoll); // the writer serves its readers meanwhile
    }
    participant.close();
  } catch (const ifom::dds::DdsError &error) {
    std::cerr << "ifom_fault: DDS: " << error.what() << "\n";
    return 4;
  }
  ifom::dds::flush_middleware_log();
  return 0;
}
