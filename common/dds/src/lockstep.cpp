#include "ifom/dds/lockstep.hpp"

#include "ifom/common/log.hpp"
#include "ifom/dds/step_loop.hpp"

#include <csignal>
#include <cstdlib>
#include <thread>

namespace ifom::dds {
namespace {

std::atomic<bool> g_stop{false};
constexpr std::chrono::milliseconds kStopPollInterval{100};

extern "C" void on_stop_signal(int) {
  g_stop.store(true);
}

} // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

bool stop_requested() {
  return g_stop.load();
}

WaitResult Signal::wait(const std::function<bool()> &ready, std::chrono::duration<double> timeout) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(timeout);
  std::unique_lock lock(mutex_);
  while (!ready()) {
    if (stop_requested()) {
      return WaitResult::stopped;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      return WaitResult::timeout;
    }
    // Wake at least every kStopPollInterval to see a stop request.
    cv_.wait_until(lock, std::min(deadline, now + kStopPollInterval));
  }
  return WaitResult::ready;
}

Pacer::Clock::time_point Pacer::due(std::uint32_t step) const {
  const std::chrono::duration<double> offset(
      (static_cast<double>(step) - static_cast<double>(first_step_)) * period_s_ / rate_);
  return start_ + std::chrono::duration_cast<Clock::duration>(offset);
}

void Pacer::record(std::uint32_t step, Clock::time_point now) {
  ++recorded_steps_;
  const double lag_s = std::chrono::duration<double>(now - due(step)).count();
  if (lag_s > 0.0) {
    ++late_steps_;
    if (lag_s > largest_lag_s_) {
      largest_lag_s_ = lag_s;
      largest_lag_step_ = step;
    }
  }
}

void Pacer::hold_until_step(std::uint32_t step) {
  if (!paced() || !started_ || step < first_step_) {
    return;
  }
  record(step, Clock::now());
  std::this_thread::sleep_until(due(step));
}

void guard_teardown(int status) {
  std::thread([status] {
    std::this_thread::sleep_for(kTeardownTimeout); // a deadline, not a wait for an event
    log::warn("the DDS entities were not deleted within ", kTeardownTimeout.count(),
              " s of the run's end (a Fast DDS 2.9.1 shutdown deadlock); exiting with status ",
              status);
    std::_Exit(status);
  }).detach();
}

} // namespace ifom::dds
