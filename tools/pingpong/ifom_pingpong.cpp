// ifom_pingpong: the round-trip time of one lock-step DDS hop, measured the way the
// simulator's nodes exchange samples.
//
// Both sides use the project's QoS profiles (participant `ifom_participant`, writer
// `step_data_writer`, reader `step_data_reader`), the real ifom::msg::VehicleState
// type, and wait the way a lock-step node waits: a DataReaderListener takes the sample
// in on_data_available and notifies a condition variable that the main thread waits
// on. The pong's main thread writes the echo, so one round trip is two such hops.
//
//   ifom_pingpong --role pong --domain N
//   ifom_pingpong --role ping --domain N --samples 5000 --warmup 500
//   ifom_pingpong --role both --domain N   (forks the pong, runs the ping, stops it)

#include <ifom/msg/ifom.h>
#include <ifom/msg/ifomPubSubTypes.h>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#ifndef IFOM_QOS_PROFILES
#error "IFOM_QOS_PROFILES must name the QoS profile XML file"
#endif

namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

constexpr const char *kPingTopic = "ifom/bench/ping";
constexpr const char *kPongTopic = "ifom/bench/pong";
constexpr auto kMatchTimeout = std::chrono::seconds(10);
constexpr auto kEchoTimeout = std::chrono::seconds(10);

std::atomic<bool> g_stop{false};

void on_signal(int /*signum*/) {
  g_stop.store(true);
}

// ---------------------------------------------------------------- options

enum class Role { kPing, kPong, kBoth };

struct Options {
  Role role = Role::kBoth;
  uint32_t domain = 0;
  uint32_t samples = 5000;
  uint32_t warmup = 500;
  std::string qos_file = IFOM_QOS_PROFILES;
};

void print_usage(const char *argv0) {
  std::printf(
      "Usage: %s [--role ping|pong|both] [--domain N] [--samples N] [--warmup N] [--qos FILE]\n"
      "Round-trip time of one lock-step DDS hop (VehicleState, step_data_writer/reader).\n"
      "  --role     ping: send, wait for the echo, print statistics\n"
      "             pong: echo every sample until SIGINT/SIGTERM\n"
      "             both: start a pong child process, run the ping, stop the child (default)\n"
      "  --domain   DDS domain id (default 0)\n"
      "  --samples  measured round trips (default 5000)\n"
      "  --warmup   round trips sent first and not measured (default 500)\n"
      "  --qos      QoS profile XML (default %s)\n"
      "Output (ping): 'rtt_us median=.. p90=.. p99=.. min=.. max=..' and "
      "'RESULT rtt_median_us=..'\n",
      argv0, IFOM_QOS_PROFILES);
}

uint32_t parse_uint(const std::string &name, const char *text) {
  char *end = nullptr;
  errno = 0;
  const unsigned long value = std::strtoul(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || value > UINT32_MAX || text[0] == '-') {
    throw std::invalid_argument("invalid value for " + name + ": '" + text + "'");
  }
  return static_cast<uint32_t>(value);
}

// Returns nullopt when --help was asked for; throws on a bad command line.
std::optional<Options> parse_options(int argc, char **argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      return std::nullopt;
    }
    if (i + 1 >= argc) {
      throw std::invalid_argument("missing value after " + arg);
    }
    const char *value = argv[++i];
    if (arg == "--role") {
      const std::string role = value;
      if (role == "ping") {
        opt.role = Role::kPing;
      } else if (role == "pong") {
        opt.role = Role::kPong;
      } else if (role == "both") {
        opt.role = Role::kBoth;
      } else {
        throw std::invalid_argument("unknown role '" + role + "'");
      }
    } else if (arg == "--domain") {
      opt.domain = parse_uint(arg, value);
      if (opt.domain > 232) {
        throw std::invalid_argument("--domain must be 0..232");
      }
    } else if (arg == "--samples") {
      opt.samples = parse_uint(arg, value);
      if (opt.samples == 0) {
        throw std::invalid_argument("--samples must be > 0");
      }
    } else if (arg == "--warmup") {
      opt.warmup = parse_uint(arg, value);
    } else if (arg == "--qos") {
      opt.qos_file = value;
    } else {
      throw std::invalid_argument("unknown option " + arg);
    }
  }
  return opt;
}

// ---------------------------------------------------------------- DDS plumbing

// The lock-step wait: the listener takes every sample and queues it; the main thread
// waits on the condition variable.
class SampleWaiter : public fdds::DataReaderListener {
public:
  void on_data_available(fdds::DataReader *reader) override {
    ifom::msg::VehicleState sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) {
        continue;
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        queue_.push_back(sample);
      }
      cv_.notify_one();
    }
  }

  void on_subscription_matched(fdds::DataReader * /*reader*/,
                               const fdds::SubscriptionMatchedStatus &status) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      matched_ = status.current_count;
    }
    cv_.notify_all();
  }

  // Waits until a sample is queued or `deadline` passes (or g_stop is set).
  std::optional<ifom::msg::VehicleState> wait_sample(Clock::time_point deadline) {
    std::unique_lock<std::mutex> lock(mutex_);
    while (queue_.empty()) {
      if (g_stop.load() || Clock::now() >= deadline) {
        return std::nullopt;
      }
      // Bounded wait so that a signal (which cannot notify) is seen within 100 ms;
      // a notification wakes the thread at once.
      cv_.wait_until(lock, std::min(deadline, Clock::now() + std::chrono::milliseconds(100)));
    }
    ifom::msg::VehicleState sample = std::move(queue_.front());
    queue_.pop_front();
    return sample;
  }

  bool wait_matched(Clock::time_point deadline) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_until(lock, deadline, [this] { return matched_ > 0 || g_stop.load(); }) &&
           matched_ > 0;
  }

private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<ifom::msg::VehicleState> queue_;
  int32_t matched_ = 0;
};

// One participant with a writer on `out_topic` and a reader on `in_topic`.
class Endpoint {
public:
  Endpoint(const Options &opt, const char *out_topic, const char *in_topic)
      : type_(new ifom::msg::VehicleStatePubSubType()) {
    auto *factory = fdds::DomainParticipantFactory::get_instance();
    if (factory->load_XML_profiles_file(opt.qos_file) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot load QoS profiles from " + opt.qos_file);
    }
    participant_ = factory->create_participant_with_profile(opt.domain, "ifom_participant");
    if (participant_ == nullptr) {
      throw std::runtime_error("cannot create the participant (profile ifom_participant)");
    }
    if (type_.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot register type VehicleState");
    }
    out_ = participant_->create_topic(out_topic, type_.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    in_ = participant_->create_topic(in_topic, type_.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (out_ == nullptr || in_ == nullptr || publisher_ == nullptr || subscriber_ == nullptr) {
      throw std::runtime_error("cannot create topics, publisher or subscriber");
    }
    writer_ = publisher_->create_datawriter_with_profile(out_, "step_data_writer");
    reader_ = subscriber_->create_datareader_with_profile(in_, "step_data_reader", &waiter_,
                                                          fdds::StatusMask::all());
    if (writer_ == nullptr || reader_ == nullptr) {
      throw std::runtime_error("cannot create the writer/reader (step_data_writer/reader)");
    }
  }

  Endpoint(const Endpoint &) = delete;
  Endpoint &operator=(const Endpoint &) = delete;

  ~Endpoint() {
    if (participant_ != nullptr) {
      participant_->delete_contained_entities();
      fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    }
  }

  // True when the reader has matched a writer and the writer a reader.
  bool wait_matched(Clock::time_point deadline) {
    if (!waiter_.wait_matched(deadline)) {
      return false;
    }
    fdds::PublicationMatchedStatus status;
    while (writer_->get_publication_matched_status(status) == ReturnCode_t::RETCODE_OK &&
           status.current_count == 0) {
      if (g_stop.load() || Clock::now() >= deadline) {
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

  bool write(ifom::msg::VehicleState &sample) { return writer_->write(&sample); }

  std::optional<ifom::msg::VehicleState> wait_sample(Clock::time_point deadline) {
    return waiter_.wait_sample(deadline);
  }

private:
  fdds::TypeSupport type_;
  SampleWaiter waiter_;
  fdds::DomainParticipant *participant_ = nullptr;
  fdds::Topic *out_ = nullptr;
  fdds::Topic *in_ = nullptr;
  fdds::Publisher *publisher_ = nullptr;
  fdds::Subscriber *subscriber_ = nullptr;
  fdds::DataWriter *writer_ = nullptr;
  fdds::DataReader *reader_ = nullptr;
};

// ---------------------------------------------------------------- roles

int run_pong(const Options &opt) {
  Endpoint endpoint(opt, kPongTopic, kPingTopic);
  uint64_t echoed = 0;
  while (!g_stop.load()) {
    auto sample = endpoint.wait_sample(Clock::now() + std::chrono::seconds(1));
    if (sample && !endpoint.write(*sample)) {
      std::fprintf(stderr, "ifom_pingpong(pong): write failed\n");
      return 1;
    }
    echoed += sample ? 1 : 0;
  }
  std::fprintf(stderr, "ifom_pingpong(pong): stopped after %llu echoes\n",
               static_cast<unsigned long long>(echoed));
  return 0;
}

ifom::msg::VehicleState make_sample() {
  ifom::msg::VehicleState s;
  s.vehicle_id("BENCH");
  s.track_id("T-UP");
  s.position_m(1234.5);
  s.speed_mps(16.7);
  s.mass_kg(36000.0);
  s.length_m(15.0);
  s.battery_soc(0.8);
  return s;
}

double percentile(const std::vector<double> &sorted, double p) {
  // nearest rank
  const auto rank = static_cast<size_t>(p / 100.0 * static_cast<double>(sorted.size()) + 0.999999);
  return sorted[std::clamp<size_t>(rank, 1, sorted.size()) - 1];
}

int run_ping(const Options &opt) {
  Endpoint endpoint(opt, kPingTopic, kPongTopic);
  if (!endpoint.wait_matched(Clock::now() + kMatchTimeout)) {
    std::fprintf(stderr,
                 "ifom_pingpong(ping): no pong matched on domain %u within 10 s "
                 "(is 'ifom_pingpong --role pong --domain %u' running?)\n",
                 opt.domain, opt.domain);
    return 1;
  }
  ifom::msg::VehicleState sample = make_sample();
  std::vector<double> rtt_us;
  rtt_us.reserve(opt.samples);
  const uint32_t total = opt.warmup + opt.samples;
  for (uint32_t k = 0; k < total; ++k) {
    sample.step(k);
    sample.sim_time_s(0.01 * k);
    const auto t0 = Clock::now();
    if (!endpoint.write(sample)) {
      std::fprintf(stderr, "ifom_pingpong(ping): write failed at sample %u\n", k);
      return 1;
    }
    const auto deadline = t0 + kEchoTimeout;
    std::optional<ifom::msg::VehicleState> echo;
    do { // skip stale echoes, if any
      echo = endpoint.wait_sample(deadline);
    } while (echo && echo->step() != k);
    const auto t1 = Clock::now();
    if (!echo) {
      std::fprintf(stderr, "ifom_pingpong(ping): no echo of sample %u within 10 s\n", k);
      return 1;
    }
    if (k >= opt.warmup) {
      rtt_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  std::sort(rtt_us.begin(), rtt_us.end());
  const double median = percentile(rtt_us, 50.0);
  std::printf("rtt_us median=%.1f p90=%.1f p99=%.1f min=%.1f max=%.1f samples=%zu\n", median,
              percentile(rtt_us, 90.0), percentile(rtt_us, 99.0), rtt_us.front(), rtt_us.back(),
              rtt_us.size());
  std::printf("RESULT rtt_median_us=%.1f\n", median);
  std::fflush(stdout);
  return 0;
}

// Starts `self --role pong` as a child process; returns its PID.
pid_t spawn_pong(const Options &opt) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // The child dies with the parent, whatever happens to it.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) {
      _exit(1);
    }
    const std::string domain = std::to_string(opt.domain);
    const char *args[] = {"ifom_pingpong",      "--role",       "pong",
                          "--domain",           domain.c_str(), "--qos",
                          opt.qos_file.c_str(), nullptr};
    execv("/proc/self/exe", const_cast<char *const *>(args));
    std::fprintf(stderr, "ifom_pingpong: exec failed: %s\n", std::strerror(errno));
    _exit(127);
  }
  return pid;
}

int stop_child(pid_t pid) {
  kill(pid, SIGTERM);
  int status = 0;
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() >= deadline) {
      std::fprintf(stderr, "ifom_pingpong: pong %d ignored SIGTERM, killing it\n",
                   static_cast<int>(pid));
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return (WIFEXITED(status) && WEXITSTATUS(status) == 0) ? 0 : 1;
}

int run(const Options &opt) {
  switch (opt.role) {
  case Role::kPong:
    return run_pong(opt);
  case Role::kPing:
    return run_ping(opt);
  case Role::kBoth: {
    const pid_t child = spawn_pong(opt);
    int rc = 1;
    try {
      rc = run_ping(opt);
    } catch (...) {
      stop_child(child);
      throw;
    }
    if (stop_child(child) != 0) {
      std::fprintf(stderr, "ifom_pingpong: the pong child did not exit cleanly\n");
    }
    return rc;
  }
  }
  return 1;
}

} // namespace

int main(int argc, char **argv) {
  int rc = 1;
  try {
    const std::optional<Options> opt = parse_options(argc, argv);
    if (!opt) {
      print_usage(argv[0]);
      return 0;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    rc = run(*opt);
  } catch (const std::exception &e) {
    std::fprintf(stderr, "ifom_pingpong: %s (see --help)\n", e.what());
    rc = 1;
  }
  fdds::Log::Flush();
  return rc;
}
