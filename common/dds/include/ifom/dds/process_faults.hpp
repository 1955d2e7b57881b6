// Process faults (docs/design.md, "Faults"): the processes of the run that died, as the
// launcher saw them, and the scenario's injected faults of the own process.
//
// The launcher is every process's parent and sees a death (wait) or a hang (the process
// stopped); it publishes a ProcessFault on ifom/sim/process_fault (tools/fault/ifom_fault).
// A node that waits in the lock-step for an input of a process named there stops waiting
// for it and applies its deterministic rule (the plant: the last command, then the emergency brake; a
// follower's VOBC: the V2V ages, its protection takes over). DDS liveliness cannot tell:
// the participants have an infinite lease (docs/performance.md, "History").
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/step_loop.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace ifom::dds {

inline constexpr const char *kTopicProcessFault = "ifom/sim/process_fault";
inline constexpr std::size_t kMaxProcessNameLength = 48;  // string<48> in idl/ifom.idl
inline constexpr std::size_t kMaxFaultDetailLength = 240; // string<240>

class ProcessFaults {
public:
  // Reads ifom/sim/process_fault on `participant`; every notice wakes `signal`'s waits.
  ProcessFaults(Participant &participant, Signal &signal);
  // With the signal's mutex held (inside a Signal::wait predicate).
  bool failed_locked(const std::string &process) const { return failed_.count(process) != 0; }
  // What the launcher saw ("exit status 137"); empty when `process` did not fail.
  std::string detail(const std::string &process);

private:
  Signal &signal_;
  std::map<std::string, ifom::msg::ProcessFault> failed_;
  Reader<ifom::msg::ProcessFaultPubSubType> reader_;
};

// The scenario's injected fault of `process` (scenario key `faults`), if any.
std::optional<config::InjectedFault> injected_fault(const config::Scenario &scenario,
                                                    const std::string &process);

int carry_out_acknowledged(const config::InjectedFault &fault); // see carry_out()

// Carries out an injected fault at its step: first every sample the process wrote (the
// steps before `fault.step`) is acknowledged by its readers, so that what the others
// received, and so the recordings, do not depend on wall time; then a crash dies by
// SIGKILL (the launcher sees status 137), a hang stops the process by SIGSTOP (alive,
// silent, its middleware too; the launcher sees it stopped and ends it at the run's end;
// continued by hand it stays silent and returns exit_interrupted once a stop is requested).
template <class... Writers>
int carry_out(const config::InjectedFault &fault, RunReporter &reporter, Writers *...writers) {
  ((writers == nullptr || writers->wait_for_acknowledgments(kAckTimeout)), ...);
  reporter.flush();
  return carry_out_acknowledged(fault);
}

} // namespace ifom::dds
