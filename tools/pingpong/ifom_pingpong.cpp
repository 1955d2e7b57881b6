// ifom_pingpong: the round-trip time of one lock-step DDS hop, measured the way the
// simulator's nodes exchange samples, and the delivery options measured side by side.
//
// By default both sides use the project's QoS profiles (participant `ifom_participant`,
// writer `step_data_writer`, reader `step_data_reader`), the real ifom::msg::VehicleState
// type, and wait the way a lock-step node waits: a DataReaderListener takes the sample
// in on_data_available and notifies a condition variable that the main thread waits
// on. The pong's main thread writes the echo, so one round trip is two such hops.
// The variant options change one thing each (how the thread waits, the payload's shape,
// history depth, heartbeat period, transport, data sharing); `--compare` runs every
// variant in turn, round after round, and prints medians and ratios to the baseline.
//
//   ifom_pingpong --role pong --domain N
//   ifom_pingpong --role ping --domain N --samples 5000 --warmup 500
//   ifom_pingpong --role both --domain N   (forks the pong, runs the ping, stops it)
//   ifom_pingpong --compare --domain N --rounds 3

#include "ifom/common/cli.hpp"

#include <ifom/bench/bench.h>
#include <ifom/bench/benchPubSubTypes.h>
#include <ifom/msg/ifom.h>
#include <ifom/msg/ifomPubSubTypes.h>

#include <fastdds/dds/core/condition/WaitSet.hpp>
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
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include <sys/prctl.h>
#include <sys/resource.h>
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
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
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

constexpr auto kMatchTimeout = std::chrono::seconds(10);
constexpr auto kEchoTimeout = std::chrono::seconds(10);
constexpr auto kStopPoll = std::chrono::milliseconds(100); // a signal cannot notify

std::atomic<bool> g_stop{false};

void on_signal(int /*signum*/) {
  g_stop.store(true);
}

// ---------------------------------------------------------------- options

enum class Role { kPing, kPong, kBoth };
enum class Delivery { kListener, kWaitSet };
// kState: VehicleState; kStateAndSensors: VehicleState and SensorData, two samples per
// hop on two topics (a plant's step); kMerged: the two in one sample (StateSensors);
// kUnkeyed: VehicleState's payload on a topic without key (UnkeyedState).
enum class Payload { kState, kStateAndSensors, kMerged, kUnkeyed };
enum class Transport { kProfile, kUdp };

// One delivery option set: what a variant changes against the lock-step's profiles.
struct Variant {
  std::string name = "baseline";
  Delivery delivery = Delivery::kListener;
  Payload payload = Payload::kState;
  uint32_t depth = 0;        // history depth of writer and reader; 0: the profile's
  int32_t heartbeat_ms = -1; // writer heartbeat period [ms]; -1: the profile's
  Transport transport = Transport::kProfile;
  bool data_sharing = false; // data sharing ON (Payload::kUnkeyed only); else OFF
};

struct Options {
  Role role = Role::kBoth;
  uint32_t domain = 0;
  uint32_t samples = 5000;
  uint32_t warmup = 500;
  std::string qos_file = IFOM_QOS_PROFILES;
  Variant variant;
  bool compare = false;
  uint32_t rounds = 3;
};

// The variants that --compare measures, each against the baseline in the same run.
std::vector<Variant> compared_variants() {
  std::vector<Variant> v(10);
  v[1].name = "waitset";
  v[1].delivery = Delivery::kWaitSet;
  v[2].name = "state+sensors (2 samples)";
  v[2].payload = Payload::kStateAndSensors;
  v[3].name = "state+sensors (1 sample)";
  v[3].payload = Payload::kMerged;
  v[4].name = "depth 1";
  v[4].depth = 1;
  v[5].name = "heartbeat 10 ms";
  v[5].heartbeat_ms = 10;
  v[6].name = "heartbeat 1000 ms";
  v[6].heartbeat_ms = 1000;
  v[7].name = "UDP loopback only";
  v[7].transport = Transport::kUdp;
  v[8].name = "unkeyed, no data sharing";
  v[8].payload = Payload::kUnkeyed;
  v[9].name = "unkeyed, data sharing";
  v[9].payload = Payload::kUnkeyed;
  v[9].data_sharing = true;
  return v;
}

constexpr const char *kDescription =
    "Round-trip time of one lock-step DDS hop (VehicleState, step_data_writer/reader).\n"
    "Variant options (the pong must be given the same; --role both passes them on): "
    "--delivery, --payload, --depth, --heartbeat-ms, --transport, --data-sharing.\n"
    "Output (ping): 'rtt_us median=.. p90=.. p99=.. min=.. max=..', the CPU time of both\n"
    "processes per round trip, and 'RESULT rtt_median_us=.. cpu_per_rtt_us=..'.\n"
    "Exit status: 0 measured; 1 a bad command line or a failure; 2 with --compare, a variant "
    "lost a sample.";
constexpr int kExitUsage = 1;

// An option that takes a positive integer of at most `max`.
template <typename T>
void add_count(ifom::cli::CommandLine &command_line, const std::string &name, T &target,
               long long max, const std::string &description) {
  command_line.add_integer(name, target, description)
      ->type_name("N")
      ->check(CLI::Validator(
          [name, max](const std::string &text) {
            const auto value = ifom::cli::parse_integer(text);
            return value && *value >= 1 && *value <= max
                       ? std::string()
                       : name + " must be 1.." + std::to_string(max) + ", got '" + text + "'";
          },
          "", "count"));
}

// Reads the command line into `opt`; an exit status instead when the program should end
// (0 after --help or --version; kExitUsage for a bad command line, printed).
std::optional<int> parse_options(int argc, char **argv, Options &opt) {
  ifom::cli::CommandLine command_line("ifom_pingpong", kDescription);
  CLI::App &app = command_line.app();
  app.add_option("--role", opt.role,
                 "ping: send, wait for the echo, print statistics; pong: echo every sample until "
                 "SIGINT/SIGTERM; both: start a pong child process, run the ping, stop the child "
                 "(default)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, Role>{{"ping", Role::kPing},
                                                                      {"pong", Role::kPong},
                                                                      {"both", Role::kBoth}},
                                          CLI::ignore_case))
      ->type_name("ROLE");
  int domain = 0;
  command_line.add_domain(domain);
  add_count(command_line, "--samples", opt.samples, UINT32_MAX,
            "measured round trips (default 5000)");
  command_line
      .add_integer("--warmup", opt.warmup,
                   "round trips sent first and not measured "
                   "(default 500)")
      ->type_name("N");
  add_count(command_line, "--rounds", opt.rounds, UINT32_MAX,
            "with --compare: rounds of every variant (default 3)");
  app.add_option("--qos", opt.qos_file,
                 std::string("QoS profile XML (default ") + IFOM_QOS_PROFILES + ")")
      ->type_name("FILE");
  app.add_option("--delivery", opt.variant.delivery,
                 "listener: on_data_available queues, a condition variable wakes the thread (the "
                 "nodes' way, default); waitset: the thread waits on a WaitSet with the reader's "
                 "StatusCondition and takes the samples itself")
      ->transform(CLI::CheckedTransformer(std::map<std::string, Delivery>{
          {"listener", Delivery::kListener}, {"waitset", Delivery::kWaitSet}}))
      ->type_name("D");
  app.add_option("--payload", opt.variant.payload,
                 "state: VehicleState (default); state+sensors: VehicleState and SensorData, two "
                 "samples on two topics per hop; merged: both in one sample; unkeyed: "
                 "VehicleState's payload on a topic without key")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, Payload>{{"state", Payload::kState},
                                         {"state+sensors", Payload::kStateAndSensors},
                                         {"merged", Payload::kMerged},
                                         {"unkeyed", Payload::kUnkeyed}}))
      ->type_name("P");
  add_count(command_line, "--depth", opt.variant.depth, UINT32_MAX,
            "KEEP_LAST depth of writer and reader (default: the profile's, 1000)");
  add_count(command_line, "--heartbeat-ms", opt.variant.heartbeat_ms, 60000,
            "writer heartbeat period [ms] (default: the profile's, 50)");
  app.add_option("--transport", opt.variant.transport,
                 "profile: Fast DDS's built-in transports, shared memory between local processes "
                 "(default); udp: UDPv4 on loopback only")
      ->transform(CLI::CheckedTransformer(std::map<std::string, Transport>{
          {"profile", Transport::kProfile}, {"udp", Transport::kUdp}}))
      ->type_name("T");
  app.add_flag("--data-sharing", opt.variant.data_sharing,
               "data-sharing delivery ON (needs --payload unkeyed: Fast DDS 2.9 shares only "
               "bounded types without key); else OFF");
  app.add_flag("--compare", opt.compare,
               "run every variant in turn with its own pong, --rounds times; exit status 2 if a "
               "variant lost a sample (no echo within 10 s)");
  if (const auto status = command_line.parse(argc, argv, kExitUsage)) {
    return status;
  }
  opt.domain = static_cast<uint32_t>(domain);
  if (opt.variant.data_sharing && opt.variant.payload != Payload::kUnkeyed) {
    std::fprintf(stderr, "ifom_pingpong: --data-sharing needs --payload unkeyed (Fast DDS 2.9 "
                         "shares only bounded types without key)\n");
    return kExitUsage;
  }
  return std::nullopt;
}

// The command-line options that give a pong the ping's variant.
std::vector<std::string> variant_args(const Variant &v) {
  std::vector<std::string> args;
  args.insert(args.end(),
              {"--delivery", v.delivery == Delivery::kWaitSet ? "waitset" : "listener"});
  const char *payload = v.payload == Payload::kStateAndSensors ? "state+sensors"
                        : v.payload == Payload::kMerged        ? "merged"
                        : v.payload == Payload::kUnkeyed       ? "unkeyed"
                                                               : "state";
  args.insert(args.end(), {"--payload", payload});
  if (v.depth != 0) {
    args.insert(args.end(), {"--depth", std::to_string(v.depth)});
  }
  if (v.heartbeat_ms > 0) {
    args.insert(args.end(), {"--heartbeat-ms", std::to_string(v.heartbeat_ms)});
  }
  args.insert(args.end(), {"--transport", v.transport == Transport::kUdp ? "udp" : "profile"});
  if (v.data_sharing) {
    args.emplace_back("--data-sharing");
  }
  return args;
}

// ---------------------------------------------------------------- DDS plumbing

// The wake-up that every reader of an endpoint shares (listener delivery).
struct Wakeup {
  std::mutex mutex;
  std::condition_variable cv;
};

// One reader: the steps whose sample has arrived. With listener delivery the middleware's
// thread takes the samples; with WaitSet delivery the endpoint's thread does (poll()).
class Channel : public fdds::DataReaderListener {
public:
  Channel(Wakeup &wakeup, fdds::TypeSupport type)
      : wakeup_(wakeup), type_(std::move(type)), step_of_(step_reader(type_.get_type_name())) {}
  Channel(const Channel &) = delete;
  Channel &operator=(const Channel &) = delete;
  ~Channel() override {
    if (sample_ != nullptr) {
      type_.delete_data(sample_);
    }
  }

  void attach(fdds::DataReader *reader) {
    reader_ = reader;
    sample_ = type_.create_data();
  }
  fdds::DataReader *reader() const { return reader_; }

  void on_data_available(fdds::DataReader * /*reader*/) override {
    {
      std::lock_guard<std::mutex> lock(wakeup_.mutex);
      take_all();
    }
    wakeup_.cv.notify_all();
  }
  void on_subscription_matched(fdds::DataReader * /*reader*/,
                               const fdds::SubscriptionMatchedStatus &status) override {
    {
      std::lock_guard<std::mutex> lock(wakeup_.mutex);
      matched_ = status.current_count;
    }
    wakeup_.cv.notify_all();
  }

  // With the wakeup's mutex held (listener delivery), or from the only thread (WaitSet).
  void take_all() {
    fdds::SampleInfo info;
    while (reader_->take_next_sample(sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        steps_.insert(step_of_(sample_));
      }
    }
  }
  bool has(uint32_t step) const { return steps_.count(step) != 0; }
  // The steps up to `step` are used.
  void consume(uint32_t step) { steps_.erase(steps_.begin(), steps_.upper_bound(step)); }
  bool matched() const { return matched_ > 0; }
  std::optional<uint32_t> latest() const {
    return steps_.empty() ? std::nullopt : std::optional<uint32_t>(*steps_.rbegin());
  }

private:
  using StepOf = uint32_t (*)(const void *);
  template <class T> static uint32_t step_as(const void *data) {
    return static_cast<const T *>(data)->step();
  }
  static StepOf step_reader(const std::string &type_name) {
    if (type_name == "ifom::msg::VehicleState") {
      return &step_as<ifom::msg::VehicleState>;
    }
    if (type_name == "ifom::msg::SensorData") {
      return &step_as<ifom::msg::SensorData>;
    }
    if (type_name == "ifom::bench::StateSensors") {
      return &step_as<ifom::bench::StateSensors>;
    }
    if (type_name == "ifom::bench::UnkeyedState") {
      return &step_as<ifom::bench::UnkeyedState>;
    }
    throw std::logic_error("no step reader for type " + type_name);
  }

  Wakeup &wakeup_;
  fdds::TypeSupport type_;
  StepOf step_of_;
  fdds::DataReader *reader_ = nullptr;
  void *sample_ = nullptr;
  std::set<uint32_t> steps_;
  int32_t matched_ = 0;
};

// The samples one hop writes: one or two, of the variant's types.
class Samples {
public:
  explicit Samples(Payload payload) : payload_(payload) {
    state_.vehicle_id("BENCH");
    state_.track_id("T-UP");
    state_.position_m(1234.5);
    state_.speed_mps(16.7);
    state_.mass_kg(36000.0);
    state_.length_m(15.0);
    state_.battery_soc(0.8);
    sensors_.vehicle_id("BENCH");
    sensors_.radar_range_m(150.0);
    merged_.vehicle_id("BENCH");
    merged_.track_id("T-UP");
    unkeyed_.vehicle_id("BENCH");
    unkeyed_.track_id("T-UP");
  }
  // The samples of `step`, one per writer, in the writers' order.
  std::vector<void *> at(uint32_t step) {
    switch (payload_) {
    case Payload::kState:
      state_.step(step);
      return {&state_};
    case Payload::kStateAndSensors:
      state_.step(step);
      sensors_.step(step);
      return {&state_, &sensors_};
    case Payload::kMerged:
      merged_.step(step);
      return {&merged_};
    case Payload::kUnkeyed:
      unkeyed_.step(step);
      return {&unkeyed_};
    }
    return {};
  }

private:
  Payload payload_;
  ifom::msg::VehicleState state_;
  ifom::msg::SensorData sensors_;
  ifom::bench::StateSensors merged_;
  ifom::bench::UnkeyedState unkeyed_;
};

std::vector<fdds::TypeSupport> types_of(Payload payload) {
  switch (payload) {
  case Payload::kState:
    return {fdds::TypeSupport(new ifom::msg::VehicleStatePubSubType())};
  case Payload::kStateAndSensors:
    return {fdds::TypeSupport(new ifom::msg::VehicleStatePubSubType()),
            fdds::TypeSupport(new ifom::msg::SensorDataPubSubType())};
  case Payload::kMerged:
    return {fdds::TypeSupport(new ifom::bench::StateSensorsPubSubType())};
  case Payload::kUnkeyed:
    return {fdds::TypeSupport(new ifom::bench::UnkeyedStatePubSubType())};
  }
  return {};
}

// One participant with a writer and a reader per sample of the hop: it writes on
// "ifom/bench/<out>/<i>" and reads "ifom/bench/<in>/<i>".
class Endpoint {
public:
  Endpoint(const Options &opt, const char *out, const char *in)
      : variant_(opt.variant), samples_(opt.variant.payload) {
    auto *factory = fdds::DomainParticipantFactory::get_instance();
    if (factory->load_XML_profiles_file(opt.qos_file) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot load QoS profiles from " + opt.qos_file);
    }
    fdds::DomainParticipantQos pqos;
    factory->get_participant_qos_from_profile("ifom_participant", pqos);
    if (variant_.transport == Transport::kUdp) {
      pqos.transport().use_builtin_transports = false;
      pqos.transport().user_transports.push_back(
          std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
    }
    participant_ = factory->create_participant(opt.domain, pqos);
    if (participant_ == nullptr) {
      throw std::runtime_error("cannot create the participant (profile ifom_participant)");
    }
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (publisher_ == nullptr || subscriber_ == nullptr) {
      throw std::runtime_error("cannot create the publisher or subscriber");
    }
    const bool listen = variant_.delivery == Delivery::kListener;
    int index = 0;
    for (auto &type : types_of(variant_.payload)) {
      if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error("cannot register type " + type.get_type_name());
      }
      const std::string suffix = "/" + std::to_string(index++);
      auto *out_topic = participant_->create_topic(std::string("ifom/bench/") + out + suffix,
                                                   type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
      auto *in_topic = participant_->create_topic(std::string("ifom/bench/") + in + suffix,
                                                  type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
      if (out_topic == nullptr || in_topic == nullptr) {
        throw std::runtime_error("cannot create the topics of " + type.get_type_name());
      }
      auto *writer = publisher_->create_datawriter(out_topic, writer_qos());
      channels_.push_back(std::make_unique<Channel>(wakeup_, type));
      auto *reader = subscriber_->create_datareader(in_topic, reader_qos(),
                                                    listen ? channels_.back().get() : nullptr,
                                                    fdds::StatusMask::all());
      if (writer == nullptr || reader == nullptr) {
        throw std::runtime_error("cannot create the writer/reader of " + type.get_type_name() +
                                 " (step_data_writer/reader with the variant's changes)");
      }
      writers_.push_back(writer);
      channels_.back()->attach(reader);
      if (!listen) {
        auto &condition = reader->get_statuscondition();
        condition.set_enabled_statuses(fdds::StatusMask::data_available());
        wait_set_.attach_condition(condition);
      }
    }
  }

  Endpoint(const Endpoint &) = delete;
  Endpoint &operator=(const Endpoint &) = delete;

  ~Endpoint() {
    if (participant_ != nullptr) {
      for (const auto &channel : channels_) {
        if (variant_.delivery == Delivery::kWaitSet) {
          wait_set_.detach_condition(channel->reader()->get_statuscondition());
        }
      }
      participant_->delete_contained_entities();
      fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    }
  }

  // True when every reader has matched a writer and every writer a reader.
  bool wait_matched(Clock::time_point deadline) {
    for (const auto &channel : channels_) {
      while (!reader_matched(*channel)) {
        if (g_stop.load() || Clock::now() >= deadline) {
          return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    }
    for (auto *writer : writers_) {
      fdds::PublicationMatchedStatus status;
      while (writer->get_publication_matched_status(status) == ReturnCode_t::RETCODE_OK &&
             status.current_count == 0) {
        if (g_stop.load() || Clock::now() >= deadline) {
          return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    }
    return true;
  }

  // Writes the hop of `step` (every sample of it).
  bool write(uint32_t step) {
    const auto samples = samples_.at(step);
    for (std::size_t i = 0; i < writers_.size(); ++i) {
      if (!writers_[i]->write(samples[i])) {
        return false;
      }
    }
    return true;
  }

  // Waits until every reader has the sample of `step` (true) or `deadline` passes.
  bool wait_step(uint32_t step, Clock::time_point deadline) {
    const auto complete = [&] {
      return std::all_of(channels_.begin(), channels_.end(),
                         [step](const auto &channel) { return channel->has(step); });
    };
    if (variant_.delivery == Delivery::kListener) {
      std::unique_lock<std::mutex> lock(wakeup_.mutex);
      while (!complete()) {
        if (g_stop.load() || Clock::now() >= deadline) {
          return false;
        }
        wakeup_.cv.wait_until(lock, std::min(deadline, Clock::now() + kStopPoll));
      }
    } else {
      fdds::ConditionSeq active;
      for (;;) {
        for (const auto &channel : channels_) {
          channel->take_all();
        }
        if (complete()) {
          break;
        }
        if (g_stop.load() || Clock::now() >= deadline) {
          return false;
        }
        const auto wait = std::min(deadline - Clock::now(), Clock::duration(kStopPoll));
        const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count();
        wait_set_.wait(active,
                       eprosima::fastrtps::Duration_t(static_cast<int32_t>(ns / 1000000000),
                                                      static_cast<uint32_t>(ns % 1000000000)));
      }
    }
    consume(step);
    return true;
  }

  // The latest step every reader has (the pong echoes it), or nullopt within `deadline`.
  std::optional<uint32_t> wait_any(Clock::time_point deadline) {
    while (!g_stop.load() && Clock::now() < deadline) {
      std::optional<uint32_t> latest;
      {
        std::lock_guard<std::mutex> lock(wakeup_.mutex);
        if (variant_.delivery == Delivery::kWaitSet) {
          for (const auto &channel : channels_) {
            channel->take_all();
          }
        }
        latest = channels_.front()->latest();
      }
      if (latest && wait_step(*latest, deadline)) {
        return latest;
      }
      if (!latest) {
        wait_first(deadline);
      }
    }
    return std::nullopt;
  }

private:
  fdds::DataWriterQos writer_qos() const {
    fdds::DataWriterQos qos;
    publisher_->get_datawriter_qos_from_profile("step_data_writer", qos);
    apply_variant(qos);
    if (variant_.heartbeat_ms > 0) {
      qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(
          variant_.heartbeat_ms / 1000,
          static_cast<uint32_t>(variant_.heartbeat_ms % 1000) * 1000000U);
    }
    return qos;
  }
  fdds::DataReaderQos reader_qos() const {
    fdds::DataReaderQos qos;
    subscriber_->get_datareader_qos_from_profile("step_data_reader", qos);
    apply_variant(qos);
    return qos;
  }
  // What writer and reader change alike: history depth and data sharing.
  template <class Qos> void apply_variant(Qos &qos) const {
    if (variant_.depth != 0) {
      qos.history().depth = static_cast<int32_t>(variant_.depth);
      qos.resource_limits().max_samples_per_instance = static_cast<int32_t>(variant_.depth);
      qos.resource_limits().allocated_samples =
          std::min(qos.resource_limits().allocated_samples, static_cast<int32_t>(variant_.depth));
    }
    if (variant_.data_sharing) {
      qos.data_sharing().automatic();
      qos.endpoint().history_memory_policy =
          eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
      // A bounded history for the shared pool: max_samples 0 (unlimited) cannot be shared.
      qos.resource_limits().max_samples = qos.history().depth;
    } else {
      qos.data_sharing().off();
    }
  }

  bool reader_matched(const Channel &channel) {
    if (variant_.delivery == Delivery::kListener) {
      std::lock_guard<std::mutex> lock(wakeup_.mutex);
      return channel.matched();
    }
    fdds::SubscriptionMatchedStatus status;
    channel.reader()->get_subscription_matched_status(status);
    return status.current_count > 0;
  }

  void consume(uint32_t step) {
    std::unique_lock<std::mutex> lock(wakeup_.mutex, std::defer_lock);
    if (variant_.delivery == Delivery::kListener) {
      lock.lock();
    }
    for (const auto &channel : channels_) {
      channel->consume(step);
    }
  }

  // Waits until the first reader has some sample (or the deadline or a stop poll passes).
  void wait_first(Clock::time_point deadline) {
    const auto until = std::min(deadline, Clock::now() + kStopPoll);
    if (variant_.delivery == Delivery::kListener) {
      std::unique_lock<std::mutex> lock(wakeup_.mutex);
      wakeup_.cv.wait_until(lock, until,
                            [&] { return channels_.front()->latest().has_value() || g_stop; });
      return;
    }
    fdds::ConditionSeq active;
    const auto ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(until - Clock::now()).count();
    wait_set_.wait(active, eprosima::fastrtps::Duration_t(
                               static_cast<int32_t>(std::max<long long>(0, ns) / 1000000000),
                               static_cast<uint32_t>(std::max<long long>(0, ns) % 1000000000)));
  }

  Variant variant_;
  Samples samples_;
  Wakeup wakeup_;
  fdds::WaitSet wait_set_;
  fdds::DomainParticipant *participant_ = nullptr;
  fdds::Publisher *publisher_ = nullptr;
  fdds::Subscriber *subscriber_ = nullptr;
  std::vector<fdds::DataWriter *> writers_;
  std::vector<std::unique_ptr<Channel>> channels_;
};

// ---------------------------------------------------------------- roles

int run_pong(const Options &opt) {
  Endpoint endpoint(opt, "pong", "ping");
  uint64_t echoed = 0;
  while (!g_stop.load()) {
    const auto step = endpoint.wait_any(Clock::now() + std::chrono::seconds(1));
    if (step && !endpoint.write(*step)) {
      std::fprintf(stderr, "ifom_pingpong(pong): write failed\n");
      return 1;
    }
    echoed += step ? 1 : 0;
  }
  std::fprintf(stderr, "ifom_pingpong(pong): stopped after %llu echoes\n",
               static_cast<unsigned long long>(echoed));
  return 0;
}

double percentile(const std::vector<double> &sorted, double p) {
  // nearest rank
  const auto rank = static_cast<size_t>(p / 100.0 * static_cast<double>(sorted.size()) + 0.999999);
  return sorted[std::clamp<size_t>(rank, 1, sorted.size()) - 1];
}

double cpu_seconds(int who) {
  rusage usage{};
  getrusage(who, &usage);
  const auto seconds = [](const timeval &t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// The CPU time [s] of every thread of process `pid` so far (/proc/PID/stat, clock ticks).
double process_cpu_seconds(pid_t pid) {
  std::FILE *file = std::fopen(("/proc/" + std::to_string(pid) + "/stat").c_str(), "r");
  if (file == nullptr) {
    return 0.0;
  }
  char text[1024] = {};
  const std::size_t n = std::fread(text, 1, sizeof text - 1, file);
  std::fclose(file);
  const char *after_name = std::strrchr(text, ')'); // the name may hold spaces
  if (n == 0 || after_name == nullptr) {
    return 0.0;
  }
  // After the name: state (field 3) ... utime (14), stime (15).
  unsigned long long utime = 0;
  unsigned long long stime = 0;
  if (std::sscanf(after_name + 1, " %*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %llu %llu", &utime,
                  &stime) != 2) {
    return 0.0;
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

struct PingResult {
  double median_us = 0.0;
  double p90_us = 0.0;
  double cpu_s = 0.0; // CPU time of the ping (and its pong) over the measured round trips [s]
};

// pong: the pong child's PID, whose CPU time is counted with the ping's; 0: none.
std::optional<PingResult> run_ping(const Options &opt, pid_t pong = 0) {
  Endpoint endpoint(opt, "ping", "pong");
  if (!endpoint.wait_matched(Clock::now() + kMatchTimeout)) {
    std::fprintf(stderr,
                 "ifom_pingpong(ping): no pong matched on domain %u within 10 s "
                 "(is 'ifom_pingpong --role pong --domain %u' running with the same variant?)\n",
                 opt.domain, opt.domain);
    return std::nullopt;
  }
  std::vector<double> rtt_us;
  rtt_us.reserve(opt.samples);
  const uint32_t total = opt.warmup + opt.samples;
  double cpu_start_s = 0.0;
  for (uint32_t k = 0; k < total; ++k) {
    if (k == opt.warmup) {
      cpu_start_s = cpu_seconds(RUSAGE_SELF) + (pong != 0 ? process_cpu_seconds(pong) : 0.0);
    }
    const auto t0 = Clock::now();
    if (!endpoint.write(k)) {
      std::fprintf(stderr, "ifom_pingpong(ping): write failed at sample %u\n", k);
      return std::nullopt;
    }
    if (!endpoint.wait_step(k, t0 + kEchoTimeout)) {
      std::fprintf(stderr, "ifom_pingpong(ping): no echo of sample %u within 10 s\n", k);
      return std::nullopt;
    }
    const auto t1 = Clock::now();
    if (k >= opt.warmup) {
      rtt_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  PingResult result;
  result.cpu_s =
      cpu_seconds(RUSAGE_SELF) + (pong != 0 ? process_cpu_seconds(pong) : 0.0) - cpu_start_s;
  std::sort(rtt_us.begin(), rtt_us.end());
  result.median_us = percentile(rtt_us, 50.0);
  result.p90_us = percentile(rtt_us, 90.0);
  std::printf("rtt_us median=%.1f p90=%.1f p99=%.1f min=%.1f max=%.1f samples=%zu\n",
              result.median_us, result.p90_us, percentile(rtt_us, 99.0), rtt_us.front(),
              rtt_us.back(), rtt_us.size());
  std::fflush(stdout);
  return result;
}

// Starts `self --role pong` with the ping's variant as a child process; returns its PID.
pid_t spawn_pong(const Options &opt) {
  std::vector<std::string> args = {
      "ifom_pingpong", "--role",    "pong", "--domain", std::to_string(opt.domain),
      "--qos",         opt.qos_file};
  for (auto &arg : variant_args(opt.variant)) {
    args.push_back(std::move(arg));
  }
  std::vector<char *> argv;
  for (auto &arg : args) {
    argv.push_back(arg.data());
  }
  argv.push_back(nullptr);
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
    execv("/proc/self/exe", argv.data());
    std::fprintf(stderr, "ifom_pingpong: exec failed: %s\n", std::strerror(errno));
    _exit(127);
  }
  return pid;
}

// Stops the pong; false if it did not exit cleanly.
bool stop_child(pid_t pid) {
  kill(pid, SIGTERM);
  int status = 0;
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() >= deadline) {
      std::fprintf(stderr, "ifom_pingpong: pong %d ignored SIGTERM, killing it\n",
                   static_cast<int>(pid));
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// A ping against its own pong child. cpu_per_rtt_us: the CPU time of both processes
// (every thread) per measured round trip.
struct Measured {
  PingResult ping;
  double cpu_per_rtt_us = 0.0;
};

std::optional<Measured> run_both(const Options &opt) {
  const pid_t child = spawn_pong(opt);
  std::optional<PingResult> ping;
  try {
    ping = run_ping(opt, child);
  } catch (...) {
    stop_child(child);
    throw;
  }
  if (!stop_child(child)) {
    std::fprintf(stderr, "ifom_pingpong: the pong child did not exit cleanly\n");
  }
  if (!ping) {
    return std::nullopt;
  }
  Measured m;
  m.ping = *ping;
  m.cpu_per_rtt_us = 1e6 * ping->cpu_s / opt.samples;
  return m;
}

double median_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Every variant in turn, round after round, each with its own pong; the ratios are taken
// per round against that round's baseline (the machine's load changes between rounds).
int run_compare(const Options &opt) {
  const std::vector<Variant> variants = compared_variants();
  std::vector<std::vector<double>> rtt(variants.size());
  std::vector<std::vector<double>> cpu(variants.size());
  std::vector<std::vector<double>> ratio(variants.size());
  std::vector<uint32_t> failures(variants.size(), 0);
  for (uint32_t round = 0; round < opt.rounds; ++round) {
    for (std::size_t i = 0; i < variants.size(); ++i) {
      Options one = opt;
      one.variant = variants[i];
      std::printf("round %u, %s: ", round + 1, variants[i].name.c_str());
      std::fflush(stdout);
      const auto measured = run_both(one);
      if (!measured) {
        // A lost sample is a result too: the lock-step would stop on it (a fault).
        std::printf("failed\n");
        ++failures[i];
        continue;
      }
      rtt[i].push_back(measured->ping.median_us);
      cpu[i].push_back(measured->cpu_per_rtt_us);
      if (!rtt[0].empty()) {
        ratio[i].push_back(measured->ping.median_us / rtt[0].back());
      }
    }
  }
  std::printf("\n| variant | round-trip median [us] | ratio to baseline | CPU per round trip [us] "
              "| failed runs |\n|---|---:|---:|---:|---:|\n");
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if (rtt[i].empty()) {
      std::printf("| %s | - | - | - | %u of %u |\n", variants[i].name.c_str(), failures[i],
                  opt.rounds);
      continue;
    }
    std::printf("| %s | %.1f | %.2f | %.0f | %u of %u |\n", variants[i].name.c_str(),
                median_of(rtt[i]), ratio[i].empty() ? 0.0 : median_of(ratio[i]), median_of(cpu[i]),
                failures[i], opt.rounds);
  }
  std::printf("(medians of %u rounds of %u round trips each; ratio: per round against that "
              "round's baseline; CPU: both processes, every thread)\n",
              opt.rounds, opt.samples);
  return std::any_of(failures.begin(), failures.end(), [](uint32_t f) { return f != 0; }) ? 2 : 0;
}

int run(const Options &opt) {
  if (opt.compare) {
    return run_compare(opt);
  }
  switch (opt.role) {
  case Role::kPong:
    return run_pong(opt);
  case Role::kPing: {
    const auto ping = run_ping(opt);
    if (ping) {
      std::printf("RESULT rtt_median_us=%.1f\n", ping->median_us);
    }
    return ping ? 0 : 1;
  }
  case Role::kBoth: {
    const auto measured = run_both(opt);
    if (measured) {
      std::printf("cpu_us per round trip (both processes, every thread)=%.1f\n",
                  measured->cpu_per_rtt_us);
      std::printf("RESULT rtt_median_us=%.1f cpu_per_rtt_us=%.1f\n", measured->ping.median_us,
                  measured->cpu_per_rtt_us);
    }
    return measured ? 0 : 1;
  }
  }
  return 1;
}

} // namespace

int main(int argc, char **argv) {
  int rc = 1;
  try {
    Options opt;
    if (const auto status = parse_options(argc, argv, opt)) {
      return *status;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    rc = run(opt);
  } catch (const std::exception &e) {
    std::fprintf(stderr, "ifom_pingpong: %s (see --help)\n", e.what());
    rc = 1;
  }
  fdds::Log::Flush();
  return rc;
}
