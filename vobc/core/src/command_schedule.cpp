#include "ifom/vobc/command_schedule.hpp"

#include <algorithm>

namespace ifom::vobc {

V2VSenders v2v_senders(const OperationCommand &command) {
  if (command.mode == OperationMode::inactive) {
    return {};
  }
  const bool leader = command.mode == OperationMode::ifom && command.position_in_formation == 0;
  return {command.vehicle_ahead_id, leader ? command.formation_rear_id : std::string()};
}

bool CommandSchedule::advance(const std::optional<ScheduledCommand> &latest, std::uint32_t step) {
  if (!latest) {
    return false;
  }
  const std::uint32_t revision = latest->command.revision;
  bool changed = false;
  if (!(in_force_ && in_force_->revision == revision) &&
      !(pending_ && pending_->command.revision == revision)) {
    pending_ = latest;
    changed = true;
  }
  if (pending_ && pending_->effective_step <= step) {
    in_force_ = pending_->command;
    pending_.reset();
    changed = true;
  }
  return changed;
}

std::vector<std::string> CommandSchedule::v2v_partitions() const {
  std::vector<std::string> senders;
  const auto add = [&senders](const OperationCommand &command) {
    const V2VSenders ids = v2v_senders(command);
    for (const std::string *id : {&ids.ahead, &ids.rear}) {
      if (!id->empty() && std::find(senders.begin(), senders.end(), *id) == senders.end()) {
        senders.push_back(*id);
      }
    }
  };
  if (in_force_) {
    add(*in_force_);
  }
  if (pending_) {
    add(pending_->command);
  }
  std::sort(senders.begin(), senders.end());
  return senders;
}

} // namespace ifom::vobc
