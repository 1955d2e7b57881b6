// The lock-step time protocol, node side (docs/design.md, "Time").
//
// Every time-stepped sample carries its step k. A node computes step k only when every
// input it needs for step k is in its inbox; it waits for them with a wall-clock
// deadline, and when the deadline passes the participant that did not deliver is
// reported as a fault (never a hang). Reader callbacks fill the inboxes on the
// middleware's threads; the node's own thread waits on one condition variable.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ifom::dds {

// Process exit statuses shared by every node (the launcher reports them by name).
enum ExitStatus : int {
  exit_ok = 0,
  exit_config_error = 2,
  exit_fault = 3, // an input did not arrive in time: another participant failed
  exit_dds_error = 4,
  exit_internal_error = 5,
  exit_usage = 64,
  exit_interrupted = 130,
};

// Set by SIGINT/SIGTERM once install_stop_handlers() ran.
void install_stop_handlers();
bool stop_requested();

enum class WaitResult { ready, timeout, stopped };

// The wait beacon (docs/design.md, "Faults"): a file that exists while the process has
// been waiting in Signal::wait for longer than kBeaconAfter, so that the launcher can
// tell a process that stopped answering while running (a deadlock, a busy loop) from
// the processes waiting for it: the one not waiting while every other one is. Set by
// the node mains from --wait-beacon (empty: none); written only once armed, after the
// node's first step (start-up waits are discovery, not a stall).
inline constexpr std::chrono::milliseconds kBeaconAfter{1000};
void set_wait_beacon(const std::string &file);
void arm_wait_beacon();
// A wait for other processes that is not a Signal::wait (a writer's wait for its readers'
// acknowledgements, which with a dead reader lasts its whole timeout): the beacon is on
// for its whole length.
class BeaconWait {
public:
  BeaconWait();
  ~BeaconWait();
  BeaconWait(const BeaconWait &) = delete;
  BeaconWait &operator=(const BeaconWait &) = delete;

private:
  bool on_;
};

// The mutex and condition variable that a node's inboxes share.
class Signal {
public:
  std::mutex &mutex() { return mutex_; }
  void notify() { cv_.notify_all(); }
  // Waits until `ready()` (evaluated with the mutex held) is true, the timeout passes
  // or a stop was requested.
  WaitResult wait(const std::function<bool()> &ready, std::chrono::duration<double> timeout);

private:
  std::mutex mutex_;
  std::condition_variable cv_;
};

// Step-tagged samples per key (vehicle id). Samples of steps already consumed are dropped.
template <class T> class StepInbox {
public:
  explicit StepInbox(Signal &signal) : signal_(signal) {}

  void put(const std::string &key, std::uint32_t step, const T &sample) {
    {
      std::lock_guard lock(signal_.mutex());
      auto consumed = consumed_.find(key);
      if ((consumed != consumed_.end() && step <= consumed->second) ||
          (floor_ && step <= *floor_)) {
        return; // a transient-local replay of a step already used
      }
      samples_[{key, step}] = sample;
    }
    signal_.notify();
  }
  // With the signal's mutex held (inside a wait predicate).
  bool has_locked(const std::string &key, std::uint32_t step) const {
    return samples_.count({key, step}) != 0;
  }
  // With the signal's mutex held: whether a sample of `key` of a later step is there.
  bool has_later_locked(const std::string &key, std::uint32_t step) const {
    const auto later = samples_.upper_bound({key, step});
    return later != samples_.end() && later->first.first == key;
  }
  // Removes and returns the sample of (key, step), dropping older ones of that key.
  std::optional<T> take(const std::string &key, std::uint32_t step) {
    std::lock_guard lock(signal_.mutex());
    auto found = samples_.find({key, step});
    if (found == samples_.end()) {
      return std::nullopt;
    }
    T sample = std::move(found->second);
    samples_.erase(samples_.lower_bound({key, 0}), std::next(found));
    consumed_[key] = step;
    return sample;
  }

  // Drops the samples of every key up to `step` and every later arrival of them (the
  // keys a reader receives but nobody waits for at that step).
  void drop_through(std::uint32_t step) {
    std::lock_guard lock(signal_.mutex());
    floor_ = floor_ ? std::max(*floor_, step) : step;
    for (auto it = samples_.begin(); it != samples_.end();) {
      it = it->first.second <= step ? samples_.erase(it) : std::next(it);
    }
  }

private:
  Signal &signal_;
  std::map<std::pair<std::string, std::uint32_t>, T> samples_;
  std::map<std::string, std::uint32_t> consumed_;
  std::optional<std::uint32_t> floor_; // every step <= it is consumed
};

// The latest sample per key (durable state such as operation commands).
template <class T> class LatestBox {
public:
  explicit LatestBox(Signal &signal) : signal_(signal) {}
  void put(const std::string &key, const T &sample) {
    {
      std::lock_guard lock(signal_.mutex());
      latest_[key] = sample;
    }
    signal_.notify();
  }
  bool has_locked(const std::string &key) const { return latest_.count(key) != 0; }
  // With the signal's mutex held (inside a Signal::wait predicate); nullptr if none.
  const T *get_locked(const std::string &key) const {
    const auto found = latest_.find(key);
    return found == latest_.end() ? nullptr : &found->second;
  }
  std::optional<T> get(const std::string &key) {
    std::lock_guard lock(signal_.mutex());
    auto found = latest_.find(key);
    return found == latest_.end() ? std::nullopt : std::optional<T>(found->second);
  }

private:
  Signal &signal_;
  std::map<std::string, T> latest_;
};

// The outputs of a node that works in cycles (the OC, the ATS; docs/design.md, "Time"):
// every sample carries the step of its cycle (`step()`, or `request_step()` for route
// requests) and, for outputs that take effect, the step from which it holds
// (`effective_step()`); after a cycle's samples the writer writes its marker, the
// instance dds::kCycleCompleteId. One reliable writer delivers in the order it wrote,
// so once the marker of a cycle is in, every sample of that cycle is.
template <class T> class CycleInbox {
public:
  explicit CycleInbox(Signal &signal) : signal_(signal) {}

  // From the reader's callback; `marker`: the sample is the writer's marker of its cycle.
  void put(const T &sample, bool marker, std::uint32_t cycle_step) {
    {
      std::lock_guard lock(signal_.mutex());
      if (marker) {
        complete_step_ = cycle_step;
      } else {
        samples_.push_back(sample);
      }
    }
    signal_.notify();
  }
  // Waits until the marker of the cycle at `cycle_step` or of a later one is in.
  WaitResult wait_complete(std::uint32_t cycle_step, std::chrono::duration<double> timeout) {
    return signal_.wait([&] { return complete_step_ && *complete_step_ >= cycle_step; }, timeout);
  }
  // Removes and returns the samples that `keep` selects, in the order written.
  template <class Predicate> std::vector<T> take(Predicate keep) {
    std::lock_guard lock(signal_.mutex());
    std::vector<T> out;
    std::vector<T> rest;
    for (auto &sample : samples_) {
      (keep(sample) ? out : rest).push_back(std::move(sample));
    }
    samples_ = std::move(rest);
    return out;
  }
  // A copy of the samples not taken yet, in the order written.
  std::vector<T> pending() {
    std::lock_guard lock(signal_.mutex());
    return samples_;
  }
  // The samples that hold at `step` (effective_step <= step), in the order written.
  std::vector<T> take_effective(std::uint32_t step) {
    return take([step](const T &sample) { return sample.effective_step() <= step; });
  }

private:
  Signal &signal_;
  std::vector<T> samples_;
  std::optional<std::uint32_t> complete_step_;
};

// Paced mode: from `first_step` on, holds step k until (k - first_step) * period / rate
// wall seconds after the start, and keeps how far behind that the steps came (the lag
// behind the wall clock). Steps before the start are not held.
class Pacer {
public:
  using Clock = std::chrono::steady_clock;
  Pacer(double rate, double period_s) : rate_(rate), period_s_(period_s) {}
  bool paced() const { return rate_ > 0.0; }
  void start(Clock::time_point at = Clock::now(), std::uint32_t first_step = 0) {
    start_ = at;
    first_step_ = first_step;
    started_ = true;
  }
  bool started() const { return started_; }
  std::uint32_t first_step() const { return first_step_; }
  // Records the lag of `step` at now, then sleeps until its wall time (no-op unpaced,
  // before the start and for steps before first_step).
  void hold_until_step(std::uint32_t step);
  // The wall time at which `step` is due.
  Clock::time_point due(std::uint32_t step) const;
  // Records that `step` was ready at `now`: late if now is after due(step).
  void record(std::uint32_t step, Clock::time_point now);
  double largest_lag_s() const { return largest_lag_s_; } // 0 when never late [s]
  std::uint32_t largest_lag_step() const { return largest_lag_step_; }
  std::uint32_t late_steps() const { return late_steps_; } // steps ready after their time
  std::uint32_t recorded_steps() const { return recorded_steps_; }

private:
  double rate_;
  double period_s_;
  Clock::time_point start_{};
  std::uint32_t first_step_{0};
  bool started_{false};
  double largest_lag_s_{0.0};
  std::uint32_t largest_lag_step_{0};
  std::uint32_t late_steps_{0};
  std::uint32_t recorded_steps_{0};
};

} // namespace ifom::dds
