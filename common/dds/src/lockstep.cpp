#include "ifom/dds/lockstep.hpp"

#include <csignal>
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

void Pacer::hold_until_step(std::uint32_t step) const {
  if (rate_ <= 0.0) {
    return;
  }
  const std::chrono::duration<double> offset(static_cast<double>(step) * period_s_ / rate_);
  std::this_thread::sleep_until(
      start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(offset));
}

} // namespace ifom::dds
