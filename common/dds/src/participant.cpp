#include "ifom/dds/participant.hpp"

#include <cstdlib>

#include "ifom/common/log.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>

#include <ifom/msg/ifomTypeObject.h>

#include <mutex>
#include <regex>

namespace ifom::dds {
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

constexpr const char *kParticipantProfile = "ifom_participant";

std::filesystem::path &tap_directory() {
  static std::filesystem::path dir;
  return dir;
}

bool &tap_appends() {
  static bool append = false;
  return append;
}

const char *writer_profile(QosKind kind) {
  switch (kind) {
  case QosKind::step_data:
    return "step_data_writer";
  case QosKind::durable_state:
    return "durable_state_writer";
  case QosKind::event:
    return "event_writer";
  case QosKind::monitor_latest:
  case QosKind::monitor_event:
    break; // readers only
  }
  return nullptr;
}

const char *reader_profile(QosKind kind) {
  switch (kind) {
  case QosKind::step_data:
    return "step_data_reader";
  case QosKind::durable_state:
    return "durable_state_reader";
  case QosKind::event:
    return "event_reader";
  case QosKind::monitor_latest:
    return "monitor_latest_reader";
  case QosKind::monitor_event:
    return "monitor_event_reader";
  }
  return "";
}

void load_profiles_once(const std::filesystem::path &qos_file) {
  static std::mutex mutex;
  static std::filesystem::path loaded;
  std::lock_guard lock(mutex);
  if (!loaded.empty()) {
    if (loaded != qos_file) {
      throw DdsError("QoS profiles already loaded from " + loaded.string() + ", not " +
                     qos_file.string());
    }
    return;
  }
  // Fast DDS's own warnings (e.g. a shared-memory port found not healthy and removed)
  // go to the process's log with its errors: they explain start-up faults that the
  // lock-step waits only see as silence (docs/design.md, "Diagnosis").
  // Not the three that every run gives by design: readers and writers in other
  // partitions (per vehicle) do not match, proxies are unmatched at the end, and with
  // DDS Security a remote endpoint's first messages come before its keys (a burst per
  // match during the key exchange, then none).
  fdds::Log::SetVerbosity(fdds::Log::Warning);
  fdds::Log::SetErrorStringFilter(std::regex(
      "^(?!.*Different Partitions)(?!.*Automatically unmatching)(?!.*No key material yet)"));
  if (!std::filesystem::is_regular_file(qos_file)) {
    throw DdsError("QoS profile file not found: " + qos_file.string());
  }
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(qos_file.string()) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot load QoS profiles from " + qos_file.string());
  }
  loaded = qos_file;
}

} // namespace

void set_tap_directory(const std::filesystem::path &dir, bool append) {
  tap_directory() = dir;
  tap_appends() = append;
}

tap::TapWriter *Participant::tap() {
  if (!tap_ && !tap_directory().empty()) {
    try {
      tap_ = std::make_unique<tap::TapWriter>(tap_directory() / (name_ + ".tap"),
                                              tap_appends() ? tap::TapWriter::Open::append
                                                            : tap::TapWriter::Open::create);
    } catch (const tap::TapError &failure) {
      throw DdsError(failure.what());
    }
  }
  return tap_.get();
}

Participant::Participant(const std::string &name, int domain_id,
                         const std::filesystem::path &qos_file,
                         fdds::DomainParticipantListener *listener)
    : Participant(name, domain_id, qos_file, security_from_environment(name), listener) {}

Participant::Participant(const std::string &name, int domain_id,
                         const std::filesystem::path &qos_file,
                         const std::optional<SecurityIdentity> &security,
                         fdds::DomainParticipantListener *listener)
    : name_(name), domain_id_(domain_id), secure_(security.has_value()) {
  load_profiles_once(qos_file);
  static std::once_flag types_registered;
  std::call_once(types_registered, [] { registerifomTypes(); });
  auto *factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(kParticipantProfile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError(std::string("participant profile '") + kParticipantProfile + "' missing in " +
                   qos_file.string());
  }
  qos.name(name);
  // IFOM_PARTICIPANT_ID: a fixed RTPS participant id (and so fixed shared-memory ports)
  // instead of the first free one. The launcher gives it to the fault notifiers it starts
  // (ifom_fault), from the top of the range down: with the first free id a notifier took
  // the id, and so the ports, of the process that had just died, reset them as "zombie"
  // ports, and the plant that had been sending to the dead process never got the notice
  // (docs/design.md, "Faults").
  if (const char *id = std::getenv("IFOM_PARTICIPANT_ID"); id != nullptr && *id != '\0') {
    qos.wire_protocol().participant_id = std::stoi(id);
  }
  if (security) {
    const auto policy = security_properties(*security);
    for (const auto &property : policy.properties()) {
      qos.properties().properties().push_back(property);
    }
  }
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id), qos,
                                             listener, fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw DdsError("cannot create participant " + name + " on domain " + std::to_string(domain_id) +
                   (security ? " with the security identity '" + security->kind + "' of " +
                                   security->dir.string() + " (its log says why)"
                             : std::string()));
  }
}

fdds::Publisher *Participant::publisher(const std::string &partition) {
  if (auto found = publishers_.find(partition); found != publishers_.end()) {
    return found->second;
  }
  fdds::PublisherQos qos = fdds::PUBLISHER_QOS_DEFAULT;
  if (!partition.empty()) {
    qos.partition().push_back(partition.c_str());
  }
  fdds::Publisher *created = participant_->create_publisher(qos);
  if (created == nullptr) {
    throw DdsError("cannot create a publisher in partition '" + partition + "' for " + name_);
  }
  publishers_.emplace(partition, created);
  return created;
}

fdds::Subscriber *Participant::subscriber(const std::vector<std::string> &partitions) {
  if (auto found = subscribers_.find(partitions); found != subscribers_.end()) {
    return found->second;
  }
  fdds::SubscriberQos qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  for (const auto &partition : partitions) {
    qos.partition().push_back(partition.c_str());
  }
  fdds::Subscriber *created = participant_->create_subscriber(qos);
  if (created == nullptr) {
    throw DdsError("cannot create a subscriber for " + name_);
  }
  subscribers_.emplace(partitions, created);
  return created;
}

Participant::~Participant() {
  close();
}

void Participant::close() {
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    participant_ = nullptr;
    topics_.clear();
    publishers_.clear();
    subscribers_.clear();
  }
  if (tap_) {
    tap_->close();
  }
}

fdds::Topic *Participant::topic(const std::string &topic_name, fdds::TypeSupport type) {
  if (auto found = topics_.find(topic_name); found != topics_.end()) {
    return found->second;
  }
  // Announce the TypeObject (what Fast DDS dynamic tools decode with) but not the XTypes
  // TYPE_INFORMATION, which Cyclone DDS 0.10 rejects (docs/interoperability.md).
  type->auto_fill_type_information(false);
  type->auto_fill_type_object(true);
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot register type " + type.get_type_name());
  }
  fdds::Topic *created =
      participant_->create_topic(topic_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (created == nullptr) {
    throw DdsError("cannot create topic " + topic_name);
  }
  topics_.emplace(topic_name, created);
  return created;
}

fdds::DataWriter *Participant::create_writer(fdds::Topic *topic, QosKind kind,
                                             const std::string &partition) {
  const char *profile = writer_profile(kind);
  if (profile == nullptr) {
    throw DdsError("no writer profile for a monitor's QoS (readers only), topic " +
                   topic->get_name());
  }
  fdds::DataWriter *writer = publisher(partition)->create_datawriter_with_profile(topic, profile);
  if (writer == nullptr) {
    throw DdsError("cannot create writer on " + topic->get_name() + " with profile " + profile);
  }
  return writer;
}

void Participant::delete_reader(fdds::DataReader *reader) {
  if (participant_ == nullptr || reader == nullptr) {
    return;
  }
  reader->set_listener(nullptr);
  // Called from destructors: a failure is logged, not thrown.
  // Fast DDS 2.9 hands out the subscriber as const only; deleting through it is its API.
  auto *subscriber = const_cast<fdds::Subscriber *>(reader->get_subscriber());
  if (subscriber->delete_datareader(reader) != ReturnCode_t::RETCODE_OK) {
    log::warn("cannot delete a reader of ", reader->get_topicdescription()->get_name());
  }
}

fdds::DataReader *Participant::create_reader(fdds::TopicDescription *topic, QosKind kind,
                                             fdds::DataReaderListener *listener,
                                             const std::vector<std::string> &partitions) {
  fdds::DataReader *reader =
      subscriber(partitions)
          ->create_datareader_with_profile(topic, reader_profile(kind), listener,
                                           fdds::StatusMask::data_available());
  if (reader == nullptr) {
    throw DdsError("cannot create reader on " + topic->get_name() + " with profile " +
                   reader_profile(kind));
  }
  return reader;
}

void Participant::set_partitions(fdds::DataReader *reader,
                                 const std::vector<std::string> &partitions) {
  auto *subscriber = const_cast<fdds::Subscriber *>(reader->get_subscriber());
  for (auto it = subscribers_.begin(); it != subscribers_.end(); ++it) {
    if (it->second == subscriber) {
      subscribers_.erase(it);
      break;
    }
  }
  fdds::SubscriberQos qos = subscriber->get_qos();
  qos.partition().clear();
  for (const auto &partition : partitions) {
    qos.partition().push_back(partition.c_str());
  }
  if (subscriber->set_qos(qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot change the partitions of a subscriber of " + name_);
  }
}

namespace {
std::atomic<std::uint64_t> step_samples{0};
} // namespace

std::uint64_t step_samples_received() {
  return step_samples.load();
}

void count_step_samples(std::uint64_t samples) {
  step_samples.fetch_add(samples, std::memory_order_relaxed);
}

void flush_middleware_log() {
  fdds::Log::Flush();
}

} // namespace ifom::dds
