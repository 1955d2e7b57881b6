#include "ifom/dds/run_reporter.hpp"

#include "ifom/common/log.hpp"
#include "ifom/dds/lockstep.hpp"

#include <algorithm>
#include <cmath>

namespace ifom::dds {
namespace {
constexpr double kStatusInterval_s = 1.0;
constexpr std::chrono::milliseconds kFlushTimeout{2000};
} // namespace

RunReporter::RunReporter(Participant &participant, double period_s, std::uint32_t final_step)
    : participant_(participant), period_s_(period_s), final_step_(final_step),
      steps_per_status_(std::max<std::uint32_t>(
          1, static_cast<std::uint32_t>(std::lround(kStatusInterval_s / period_s)))),
      status_writer_(participant, kTopicSimStatus, QosKind::durable_state),
      event_writer_(participant, kTopicEvents, QosKind::event) {
  publish_status(ifom::msg::PARTICIPANT_STATE_STARTING, 0, "");
}

void RunReporter::running(std::uint32_t step) {
  arm_wait_beacon(); // through a step: discovery is done
  if (step % steps_per_status_ == 0) {
    publish_status(ifom::msg::PARTICIPANT_STATE_RUNNING, step, "");
  }
}

void RunReporter::finished(std::uint32_t step) {
  const std::uint64_t samples = step_samples_received();
  log::info("deliveries: ", samples, " samples received in ", step, " steps (",
            static_cast<double>(samples) / static_cast<double>(std::max<std::uint32_t>(1, step)),
            " per step)");
  publish_status(ifom::msg::PARTICIPANT_STATE_FINISHED, step, "");
}

void RunReporter::fault(std::uint32_t step, const std::string &detail) {
  publish_status(ifom::msg::PARTICIPANT_STATE_FAULT, step, detail);
  event(ifom::msg::EVENT_KIND_PARTICIPANT_FAULT, ifom::msg::EVENT_SEVERITY_FAULT, step, "", detail);
}

int RunReporter::fail(std::uint32_t step, const std::string &detail) {
  log::error("FAULT: ", detail);
  fault(step, detail);
  flush();
  return exit_fault;
}

std::optional<int> RunReporter::settle(WaitResult result, std::uint32_t step,
                                       const std::string &detail) {
  if (result == WaitResult::stopped) {
    // what it waited for: when a run fails, the launcher shows these lines of the others
    log::warn("stopped at step ", step, " while waiting (had it waited to its timeout: ", detail,
              ")");
    return exit_interrupted;
  }
  if (result == WaitResult::timeout) {
    return fail(step, detail);
  }
  return std::nullopt;
}

void RunReporter::event(ifom::msg::EventKind kind, ifom::msg::EventSeverity severity,
                        std::uint32_t step, const std::string &vehicle_id,
                        const std::string &text) {
  ifom::msg::Event sample;
  sample.source(participant_.name());
  sample.sequence_number(++event_sequence_);
  sample.step(step);
  sample.sim_time_s(static_cast<double>(step) * period_s_);
  sample.severity(severity);
  sample.kind(kind);
  sample.vehicle_id(vehicle_id);
  sample.text(text.substr(0, 240));
  event_writer_.write(sample);
}

void RunReporter::flush() {
  status_writer_.wait_for_acknowledgments(kFlushTimeout);
  event_writer_.wait_for_acknowledgments(kFlushTimeout);
}

void RunReporter::publish_status(ifom::msg::ParticipantState state, std::uint32_t step,
                                 const std::string &detail) {
  ifom::msg::SimStatus sample;
  sample.participant(participant_.name());
  sample.state(state);
  sample.step(step);
  sample.final_step(final_step_);
  sample.period_s(period_s_);
  sample.sim_time_s(static_cast<double>(step) * period_s_);
  sample.detail(detail.substr(0, 160));
  status_writer_.write(sample);
}

} // namespace ifom::dds
