#include "ifom/dds/lockstep.hpp"

#include "ifom/common/log.hpp"
#include "ifom/dds/step_loop.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

namespace ifom::dds {
namespace {

std::atomic<bool> g_stop{false};
constexpr std::chrono::milliseconds kStopPollInterval{100};

extern "C" void on_stop_signal(int) {
  g_stop.store(true);
}

struct Beacon {
  std::mutex mutex;
  std::string file;               // empty: none
  std::atomic<bool> armed{false}; // set once; read every step (arm_wait_beacon)
  int long_waits{0};              // waits of this process longer than kBeaconAfter now
};

Beacon &beacon() {
  static Beacon b;
  return b;
}

// A wait has lasted kBeaconAfter: the first of them makes the file. False when there is
// no beacon (then beacon_off must not be called for it).
bool beacon_on() {
  Beacon &b = beacon();
  std::lock_guard lock(b.mutex);
  if (b.file.empty() || !b.armed) {
    return false;
  }
  if (b.long_waits++ == 0) {
    std::ofstream(b.file) << "waiting\n";
  }
  return true;
}

void beacon_off() {
  Beacon &b = beacon();
  std::lock_guard lock(b.mutex);
  if (b.long_waits > 0 && --b.long_waits == 0) {
    std::remove(b.file.c_str());
  }
}

} // namespace

void set_wait_beacon(const std::string &file) {
  Beacon &b = beacon();
  std::lock_guard lock(b.mutex);
  b.file = file;
}

void arm_wait_beacon() {
  beacon().armed.store(true, std::memory_order_relaxed);
}

BeaconWait::BeaconWait() : on_(beacon_on()) {}

BeaconWait::~BeaconWait() {
  if (on_) {
    beacon_off();
  }
}

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

bool stop_requested() {
  return g_stop.load();
}

WaitResult Signal::wait(const std::function<bool()> &ready, std::chrono::duration<double> timeout) {
  const auto start = std::chrono::steady_clock::now();
  const auto deadline =
      start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(timeout);
  auto beacon_at = start + kBeaconAfter;
  bool long_wait = false;
  std::unique_lock lock(mutex_);
  const auto result = [&]() {
    while (!ready()) {
      if (stop_requested()) {
        return WaitResult::stopped;
      }
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline) {
        return WaitResult::timeout;
      }
      if (!long_wait && now >= beacon_at) {
        lock.unlock(); // the file is written outside the inboxes' mutex
        long_wait = beacon_on();
        lock.lock();
        beacon_at = deadline; // once
        continue;
      }
      // Wake at least every kStopPollInterval to see a stop request and the beacon's time.
      cv_.wait_until(lock, std::min(deadline, now + kStopPollInterval));
    }
    return WaitResult::ready;
  }();
  if (long_wait) {
    lock.unlock();
    beacon_off();
  }
  return result;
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
  const auto now = Clock::now();
  record(step, now);
  if (due(step) - now >= kBeaconAfter) { // a slow pace waits on the clock: not a stall
    const BeaconWait waiting;
    std::this_thread::sleep_until(due(step));
  } else {
    std::this_thread::sleep_until(due(step));
  }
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
