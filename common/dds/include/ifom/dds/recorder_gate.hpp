// The recorder's bounded lag (tools/record/README.md, "Nothing lost"). ifom_record is an
// extra participant; the writers keep the last 1000 samples per instance (the step_data
// profile), so a recorder that falls further behind than that (a loaded machine: it takes
// every sample of every topic) loses samples for good. It therefore publishes, on
// ifom/sim/status as participant "recorder", the step up to which it has every vehicle
// state it saw; a plant started with --recorder-lag N holds step k until the recorder is
// at step k - N or later. The simulated run is the same (a hold only waits), the
// recorder is never more than N steps (plus the status interval) behind.
#pragma once

#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/participant.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <cstdint>

namespace ifom::dds {

inline constexpr const char *kRecorderParticipant = "recorder";
// The recorder publishes its step whenever it has gained this many steps [steps].
inline constexpr std::uint32_t kRecorderStatusSteps = 50;

class RecorderGate {
public:
  // Reads the recorder's status on `participant`; `lag_steps` > 0.
  RecorderGate(Participant &participant, std::uint32_t lag_steps);
  // Waits until the recorder has step `step - lag` (at once while it is ahead, or once
  // it finished or failed). A recorder that does not get there within `timeout` is given
  // up: a warning, and no more holds (the run must not depend on an observer).
  void hold(std::uint32_t step, std::chrono::duration<double> timeout);
  // Wall time spent holding so far [s].
  double held_s() const { return held_s_; }
  bool given_up() const { return given_up_; }

private:
  std::uint32_t lag_steps_;
  Signal signal_;
  bool has_status_{false};
  std::uint32_t recorded_step_{0}; // the largest step the recorder reported
  bool recorder_done_{false};      // finished or failed: nothing to wait for
  bool given_up_{false};
  double held_s_{0.0};
  Reader<ifom::msg::SimStatusPubSubType> reader_;
};

} // namespace ifom::dds
