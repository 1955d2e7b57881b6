#include "ifom/dds/fleet_states.hpp"

#include "ifom/common/log.hpp"

#include <sstream>

namespace ifom::dds {

std::vector<std::string> vehicle_ids(const config::Scenario &scenario) {
  std::vector<std::string> ids;
  for (const auto &vehicle : scenario.vehicles) {
    ids.push_back(vehicle.id);
  }
  return ids;
}

std::optional<int> FleetStates::wait_or_fail(std::uint32_t step, double timeout_s,
                                             RunReporter &reporter,
                                             std::vector<ifom::msg::VehicleState> &states,
                                             const std::vector<std::string> &wanted) {
  std::string missing;
  const auto result = wait(step, std::chrono::duration<double>(timeout_s), states, missing, wanted);
  if (result == WaitResult::ready) {
    return std::nullopt;
  }
  std::ostringstream detail;
  detail << "no vehicle state for step " << step << " from " << missing << " within " << timeout_s
         << " s" << delivery_text();
  return reporter.settle(result, step, detail.str());
}

FleetStates::FleetStates(Participant &participant, Signal &signal,
                         std::vector<std::string> vehicle_ids, bool observer, const char *topic)
    : participant_(participant), signal_(signal), vehicle_ids_(std::move(vehicle_ids)),
      wanted_(vehicle_ids_.begin(), vehicle_ids_.end()), observer_(observer), inbox_(signal),
      reader_(
          participant, topic, QosKind::step_data,
          [this](const ifom::msg::VehicleState &state) {
            std::string id = state.vehicle_id().to_string();
            bool wanted = false;
            {
              std::lock_guard lock(signal_.mutex());
              ++received_[id];
              wanted = wanted_.count(id) != 0;
            }
            if (wanted) {
              inbox_.put(id, state.step(), state);
            }
          },
          vehicle_ids_.empty() ? std::vector<std::string>{kNoVehiclePartition} : vehicle_ids_) {}

std::string FleetStates::delivery_text() const {
  std::ostringstream text;
  text << " (the reader is matched with " << reader_.matched_writers()
       << " writer(s); states received:";
  for (const auto &id : vehicle_ids_) {
    text << " " << id << " " << received(id);
  }
  text << ")";
  return text.str();
}

std::uint64_t FleetStates::received(const std::string &id) const {
  std::lock_guard lock(signal_.mutex());
  const auto found = received_.find(id);
  return found == received_.end() ? 0 : found->second;
}

void FleetStates::follow(std::vector<std::string> vehicle_ids) {
  if (vehicle_ids == vehicle_ids_) {
    return;
  }
  {
    std::lock_guard lock(signal_.mutex());
    wanted_ = std::set<std::string>(vehicle_ids.begin(), vehicle_ids.end());
  }
  vehicle_ids_ = std::move(vehicle_ids);
  if (participant_.secure()) {
    return;
  }
  participant_.set_partitions(reader_.entity(), vehicle_ids_.empty()
                                                    ? std::vector<std::string>{kNoVehiclePartition}
                                                    : vehicle_ids_);
}

WaitResult FleetStates::wait(std::uint32_t step, std::chrono::duration<double> timeout,
                             std::vector<ifom::msg::VehicleState> &states, std::string &missing,
                             const std::vector<std::string> &wanted) {
  const auto &ids = wanted.empty() ? vehicle_ids_ : wanted;
  bool lost = false; // an observer's: some vehicle's state of `step` will never come
  const WaitResult result = signal_.wait(
      [&] {
        lost = false;
        for (const auto &id : ids) {
          if (!inbox_.has_locked(id, step)) {
            if (!observer_ || !inbox_.has_later_locked(id, step)) {
              return false;
            }
            lost = true;
          }
        }
        return true;
      },
      timeout);
  states.clear();
  missing.clear();
  if (result == WaitResult::ready && lost) {
    for (const auto &id : ids) {
      (void)inbox_.take(id, step); // drops what is there of the step
    }
    if (skipped_steps_++ % 1000 == 0) {
      log::warn("behind the plants: a state of step ", step,
                " was dropped by its writer before it arrived; step skipped (", skipped_steps_,
                " so far)");
    }
  } else if (result == WaitResult::ready) {
    for (const auto &id : ids) {
      states.push_back(*inbox_.take(id, step));
    }
    inbox_.drop_through(step); // the vehicles followed but not waited for at this step
  } else {                     // timeout, or stopped (RunReporter::settle logs what it waited for)
    std::lock_guard lock(signal_.mutex());
    for (const auto &id : ids) {
      if (!inbox_.has_locked(id, step)) {
        missing += (missing.empty() ? "plant." : ", plant.") + id;
      }
    }
  }
  return result;
}

} // namespace ifom::dds
