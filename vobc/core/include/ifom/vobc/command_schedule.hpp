// Which operation command is in force at a step, and whose V2V it needs (no DDS: the
// node converts the ATS's samples and calls advance() every step before the core's
// update()). A command received with a revision not seen yet waits as pending until
// its effective step; then it is in force. Only the latest command received counts: a
// newer revision received before the pending one took effect replaces it.
#pragma once

#include "ifom/vobc/types.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ifom::vobc {

// An operation command with the step it takes effect from (the IDL's effective_step).
struct ScheduledCommand {
  std::uint32_t effective_step{}; // [steps]
  OperationCommand command;
};

// The V2V senders a command needs: the vehicle ahead (a follower's, or the one a single
// vehicle or leader keeps its spacing to; a leaver names the vehicle it leaves) and a
// leader's formation rear. Empty: none. An inactive command needs none.
struct V2VSenders {
  std::string ahead;
  std::string rear;
};
V2VSenders v2v_senders(const OperationCommand &command);

class CommandSchedule {
public:
  // One step: latest is the newest command received (none before the first). Returns
  // true when the command in force or the pending one changed (the V2V senders may have).
  bool advance(const std::optional<ScheduledCommand> &latest, std::uint32_t step);
  const std::optional<OperationCommand> &in_force() const { return in_force_; }
  const std::optional<ScheduledCommand> &pending() const { return pending_; }
  // The senders of the commands in force and pending, sorted, each once: the V2V
  // partitions to read.
  std::vector<std::string> v2v_partitions() const;

private:
  std::optional<OperationCommand> in_force_;
  std::optional<ScheduledCommand> pending_;
};

} // namespace ifom::vobc
