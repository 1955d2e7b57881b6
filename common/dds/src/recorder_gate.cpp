#include "ifom/dds/recorder_gate.hpp"

#include "ifom/common/log.hpp"
#include "ifom/dds/run_reporter.hpp"

#include <algorithm>

namespace ifom::dds {

RecorderGate::RecorderGate(Participant &participant, std::uint32_t lag_steps)
    : lag_steps_(lag_steps),
      reader_(participant, kTopicSimStatus, QosKind::durable_state,
              [this](const ifom::msg::SimStatus &status) {
                if (status.participant().to_string() != kRecorderParticipant) {
                  return;
                }
                {
                  std::lock_guard lock(signal_.mutex());
                  has_status_ = true;
                  // statuses may come out of order (one writer, several receive threads)
                  recorded_step_ = std::max(recorded_step_, status.step());
                  recorder_done_ = status.state() == ifom::msg::PARTICIPANT_STATE_FINISHED ||
                                   status.state() == ifom::msg::PARTICIPANT_STATE_FAULT;
                }
                signal_.notify();
              }) {}

void RecorderGate::hold(std::uint32_t step, std::chrono::duration<double> timeout) {
  if (given_up_ || step <= lag_steps_) {
    return;
  }
  const std::uint32_t needed = step - lag_steps_;
  const auto ready = [&] { return recorder_done_ || (has_status_ && recorded_step_ >= needed); };
  {
    std::lock_guard lock(signal_.mutex());
    if (ready()) {
      return;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const WaitResult result = signal_.wait(ready, timeout);
  held_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result == WaitResult::timeout) {
    given_up_ = true;
    log::warn("the recorder did not reach step ", needed, " within ", timeout.count(),
              " s: no more holds for it (its recording may miss samples)");
  }
}

} // namespace ifom::dds
