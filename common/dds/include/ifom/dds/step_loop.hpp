// The shape that every lock-step node's run() shares (docs/design.md, "Time"): the
// inputs of a step waited for in order, each with the step's timeout, the first that does
// not come named in the fault; and the end of a run, with its acknowledgements.
#pragma once

#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/node_options.hpp"
#include "ifom/dds/run_reporter.hpp"

#include <chrono>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

namespace ifom::dds {

// How long a node waits at the end of its run for every matched reader to acknowledge
// its last samples, per writer (the end-of-run handshake: a reader must not lose the
// final step because its writer's process has gone).
inline constexpr std::chrono::milliseconds kAckTimeout{5000};

// How long the deletion of a node's DDS entities may take once its run has ended.
// Fast DDS 2.9.1 can deadlock there: a plant whose VOBC had been killed from outside hung
// deleting a writer (its thread waiting for the writer's lock in `release_change`, the
// event thread holding it in `send_heartbeat_to_all_readers`); a plant stopped by SIGTERM
// hung deleting a reader (`DataReaderImpl::stop` waiting in `unregister_timer` for the
// event thread, that thread waiting for a lock in `WLP::automatic_liveliness_assertion`).
// Everything a run leaves (recordings closed, status and events acknowledged) is done by
// then, so a longer teardown ends the process with the run's status (guard_teardown,
// armed by run_guarded in node_main.hpp).
inline constexpr std::chrono::seconds kTeardownTimeout{30};

// Starts a watchdog that, if the process is still alive kTeardownTimeout from now, logs
// it and ends the process at once with `status`.
void guard_teardown(int status);

// The inputs of one step. Each wait gets the step's timeout (input_timeout_s) and runs
// only if those before it were ready; settle() then names the first that was not.
class StepWaits {
public:
  StepWaits(const NodeOptions &options, NodeRole role, std::uint32_t step)
      : step_(step), timeout_s_(input_timeout_s(options, step, role)) {}

  std::chrono::duration<double> timeout() const {
    return std::chrono::duration<double>(timeout_s_);
  }

  // `wait(timeout)` returns a WaitResult; `source` names the input in the fault, a
  // string or a callable that makes one (built only if the input does not come).
  template <class Source, class Wait> StepWaits &then(Source &&source, Wait &&wait) {
    if (result_ == WaitResult::ready) {
      result_ = wait(timeout());
      if (result_ != WaitResult::ready) {
        if constexpr (std::is_invocable_v<Source>) {
          missing_ = source();
        } else {
          missing_ = std::forward<Source>(source);
        }
      }
    }
    return *this;
  }
  // `wait(timeout, missing)` returns a WaitResult and names what is missing itself
  // (e.g. which of the fleet's plants).
  template <class Wait> StepWaits &then_naming(Wait &&wait) {
    if (result_ == WaitResult::ready) {
      std::string missing;
      result_ = wait(timeout(), missing);
      missing_ = std::move(missing);
    }
    return *this;
  }
  bool ready() const { return result_ == WaitResult::ready; }

  // nullopt: every input of the step is in. Otherwise the node's exit status: a stop
  // request gives exit_interrupted (logged), a timeout the fault "no input for step k
  // from <input> within t s" (reported).
  std::optional<int> settle(RunReporter &reporter) const {
    if (result_ == WaitResult::ready) {
      return std::nullopt;
    }
    std::ostringstream detail;
    detail << "no input for step " << step_ << " from " << missing_ << " within " << timeout_s_
           << " s";
    return reporter.settle(result_, step_, detail.str());
  }

private:
  std::uint32_t step_;
  double timeout_s_;
  WaitResult result_{WaitResult::ready};
  std::string missing_;
};

// The end of every node's run: status FINISHED at `final_step`; then each writer's
// samples acknowledged by its matched readers (at most kAckTimeout each; a null writer,
// one the node does not have in this scenario, is skipped); then the status and events.
template <class... Writers>
int finish_run(RunReporter &reporter, std::uint32_t final_step, Writers *...writers) {
  reporter.finished(final_step);
  ((writers == nullptr || writers->wait_for_acknowledgments(kAckTimeout)), ...);
  reporter.flush();
  return exit_ok;
}

} // namespace ifom::dds
