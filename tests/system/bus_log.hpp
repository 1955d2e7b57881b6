// What the system tests of the supervision record from the bus: every operation command
// (one per revision, in arrival order per vehicle) and every switch state.
#pragma once

#include "process.hpp"
#include "system_run.hpp"

#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <regex>
#include <string>
#include <vector>

namespace ifom::test {

// An operator's day runs 10-16 processes on two cores, next to another test under
// ctest -j2 (4-14 minutes of wall time).
inline constexpr auto kDayTimeout = 1500s;

class BusLog {
public:
  BusLog(const std::string &participant_name, int domain)
      : participant_(participant_name, domain, kSource / "config" / "qos_profiles.xml"),
        commands_(participant_, ifom::dds::kTopicOperationCommand,
                  ifom::dds::QosKind::durable_state,
                  [this](const ifom::msg::OperationCommand &command) {
                    std::lock_guard lock(mutex_);
                    auto &list = seen_[command.vehicle_id().to_string()];
                    if (list.empty() || list.back().revision() != command.revision()) {
                      list.push_back(command);
                    }
                  },
                  {ifom::dds::kEveryVehiclePartition}), // the ATS writes per vehicle
        switches_(participant_, ifom::dds::kTopicSwitchState, ifom::dds::QosKind::durable_state,
                  [this](const ifom::msg::SwitchState &state) {
                    std::lock_guard lock(mutex_);
                    switch_states_[state.switch_id().to_string()].push_back(state);
                  }) {}
  ~BusLog() { participant_.close(); }
  BusLog(const BusLog &) = delete;
  BusLog &operator=(const BusLog &) = delete;

  std::map<std::string, std::vector<ifom::msg::OperationCommand>> commands() {
    std::lock_guard lock(mutex_);
    return seen_;
  }
  std::map<std::string, std::vector<ifom::msg::SwitchState>> switch_states() {
    std::lock_guard lock(mutex_);
    return switch_states_;
  }

private:
  ifom::dds::Participant participant_;
  std::mutex mutex_;
  std::map<std::string, std::vector<ifom::msg::OperationCommand>> seen_;
  std::map<std::string, std::vector<ifom::msg::SwitchState>> switch_states_;
  ifom::dds::Reader<ifom::msg::OperationCommandPubSubType> commands_;
  ifom::dds::Reader<ifom::msg::SwitchStatePubSubType> switches_;
};

// An operator's day: a launch script (launch_scripts/regrouping_day.sh or one that calls
// it) started with --out <fresh run folder> and `options` (the launcher's), its bus
// recorded from the moment the launcher names the domain.
class DayRun {
public:
  DayRun(const std::string &script, const std::string &name,
         const std::vector<std::string> &options = {})
      : run_(fresh_dir(name)), log_(run_.string() + ".log"),
        day_(command(script, run_, options), log_) {
    const int domain =
        std::stoi(wait_for_line(log_, std::regex("on DDS domain ([0-9]+)"), 60s, day_));
    bus_ = std::make_unique<BusLog>("system_test_" + name, domain);
  }
  // The script's exit status; none when it did not finish within `timeout`.
  std::optional<int> wait_for(std::chrono::seconds timeout) { return day_.wait_for(timeout); }
  const std::filesystem::path &run() const { return run_; }
  const std::filesystem::path &log() const { return log_; }
  BusLog &bus() { return *bus_; }

private:
  static std::vector<std::string> command(const std::string &script,
                                          const std::filesystem::path &run,
                                          const std::vector<std::string> &options) {
    std::vector<std::string> argv{"/usr/bin/env", "IFOM_BUILD_DIR=" + kBuild.string(),
                                  "/bin/bash",    (kSource / "launch_scripts" / script).string(),
                                  "--out",        run.string()};
    argv.insert(argv.end(), options.begin(), options.end());
    return argv;
  }
  std::filesystem::path run_;
  std::filesystem::path log_;
  ChildProcess day_;
  std::unique_ptr<BusLog> bus_;
};

// Revision `number` of a vehicle's commands; nullptr when it was not seen.
inline const ifom::msg::OperationCommand *
revision(const std::map<std::string, std::vector<ifom::msg::OperationCommand>> &seen,
         const std::string &id, std::uint32_t number) {
  const auto found = seen.find(id);
  if (found == seen.end()) {
    return nullptr;
  }
  for (const auto &c : found->second) {
    if (c.revision() == number) {
      return &c;
    }
  }
  return nullptr;
}

} // namespace ifom::test
