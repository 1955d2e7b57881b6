#include "ifom/dds/process_faults.hpp"

#include "ifom/common/log.hpp"

#include <csignal>
#include <thread>

namespace ifom::dds {

ProcessFaults::ProcessFaults(Participant &participant, Signal &signal)
    : signal_(signal), reader_(participant, kTopicProcessFault, QosKind::durable_state,
                               [this](const ifom::msg::ProcessFault &sample) {
                                 {
                                   std::lock_guard lock(signal_.mutex());
                                   failed_[sample.process().to_string()] = sample;
                                 }
                                 log::warn("process ", sample.process().to_string(),
                                           " failed: ", sample.detail().to_string());
                                 signal_.notify();
                               }) {}

std::string ProcessFaults::detail(const std::string &process) {
  std::lock_guard lock(signal_.mutex());
  const auto found = failed_.find(process);
  return found == failed_.end() ? std::string() : found->second.detail().to_string();
}

std::optional<config::InjectedFault> injected_fault(const config::Scenario &scenario,
                                                    const std::string &process) {
  for (const auto &fault : scenario.faults) {
    if (fault.process == process) {
      return fault;
    }
  }
  return std::nullopt;
}

int carry_out_acknowledged(const config::InjectedFault &fault) {
  if (fault.kind == config::FaultKind::crash) {
    log::warn("injected fault: crash at step ", fault.step, " (SIGKILL)");
    flush_middleware_log();
    std::raise(SIGKILL);
  }
  if (fault.kind == config::FaultKind::stall) {
    // The node's thread blocks (as in a deadlock) while the middleware's threads go on
    // answering heartbeats: nothing tells it from a busy node but that it waits for
    // nothing (its wait beacon, lockstep.hpp). The launcher ends it.
    log::warn("injected fault: stall at step ", fault.step, " (the node's thread blocks)");
    flush_middleware_log();
    constexpr std::chrono::milliseconds kPoll{100};
    while (!stop_requested()) {
      std::this_thread::sleep_for(kPoll);
    }
    return exit_interrupted;
  }
  // A hang stops the whole process, its middleware's threads too (no data, no
  // heartbeat, no acknowledgement): alive, silent. The launcher sees the stop (the
  // process's state in /proc), names it hung and ends it at the run's end.
  log::warn("injected fault: hang at step ", fault.step, " (SIGSTOP, no more output)");
  flush_middleware_log();
  std::raise(SIGSTOP);
  // continued (SIGCONT, by hand): still silent until told to stop
  constexpr std::chrono::milliseconds kPoll{100};
  while (!stop_requested()) {
    std::this_thread::sleep_for(kPoll);
  }
  return exit_interrupted;
}

} // namespace ifom::dds
