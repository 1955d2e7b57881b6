// One DDS participant per process, created from the repository's XML QoS profiles,
// with typed writers and readers. The only place that knows Fast DDS entity plumbing;
// nodes use Writer<PubSub> and Reader<PubSub>.
#pragma once

#include "ifom/common/tap.hpp"
#include "ifom/dds/cdr.hpp"
#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/security.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastdds/rtps/common/Time_t.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace ifom::dds {

// QoS profile names in config/qos_profiles.xml (docs/topics.md says which topic uses which).
// The monitor_* kinds are readers only, best effort and volatile (operator monitors: no
// writer waits for them); their topics are written with step_data, durable_state, event.
enum class QosKind { step_data, durable_state, event, monitor_latest, monitor_event };

class DdsError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// The write-side tap (ifom/common/tap.hpp, tools/record/README.md "Taps"): once set, every
// participant of the process appends each lock-step (step_data) sample it writes to
// `dir`/<participant name>.tap, for ifom_record to merge after the run. Set by the node
// mains from --tap before any participant is created; empty: no tap (the default).
// `append`: a restarted node (--resume) goes on with the file its first run left.
void set_tap_directory(const std::filesystem::path &dir, bool append = false);

class Participant {
public:
  // Loads `qos_file` (once per process) and creates the participant named `name` on
  // `domain_id` from the profile "ifom_participant". `listener`, if given, gets the
  // discovery callbacks only (status mask none: the readers' listeners keep their
  // data). Secure with the identity of security_from_environment(name), if any.
  // Throws DdsError.
  Participant(const std::string &name, int domain_id, const std::filesystem::path &qos_file,
              eprosima::fastdds::dds::DomainParticipantListener *listener = nullptr);
  // The same with the given identity (none: not secure), whatever the environment says.
  Participant(const std::string &name, int domain_id, const std::filesystem::path &qos_file,
              const std::optional<SecurityIdentity> &security,
              eprosima::fastdds::dds::DomainParticipantListener *listener = nullptr);
  ~Participant();
  Participant(const Participant &) = delete;
  Participant &operator=(const Participant &) = delete;

  // Deletes every entity of the participant; no listener is called afterwards. Nodes
  // call it first in their destructor, before the readers they own go away.
  void close();
  // Deletes one reader (its listener is not called afterwards); nothing once closed.
  void delete_reader(eprosima::fastdds::dds::DataReader *reader);

  const std::string &name() const { return name_; }
  int domain_id() const { return domain_id_; }
  // Created with a security identity (DDS Security on).
  bool secure() const { return secure_; }
  // The participant's tap file, created on first use; null when the process has no tap
  // directory (set_tap_directory). Throws DdsError when the file cannot be created.
  tap::TapWriter *tap();

  // Topic of the given type (registered on first use).
  eprosima::fastdds::dds::Topic *topic(const std::string &topic_name,
                                       eprosima::fastdds::dds::TypeSupport type);
  // partition: the DDS partition of the writer's publisher; empty: the default one.
  // A vehicle's lock-step samples are written in the partition named by its id, so a
  // reader that wants vehicle V2 only (its VOBC, the radar of the vehicle behind it) is
  // not even matched with the other vehicles' writers: no data, no GAP, no heartbeat.
  // (A content filter does not do that: a writer still sends every filtered reader a GAP
  // for each sample it leaves out; and Fast DDS 2.9.1's writer-side filtering crashes the
  // writing process when a filtered reader goes away during a write: docs/design.md,
  // "Partitions, not content filters". The project uses no content filter.)
  eprosima::fastdds::dds::DataWriter *create_writer(eprosima::fastdds::dds::Topic *topic,
                                                    QosKind kind,
                                                    const std::string &partition = {});
  // partitions: those of the reader's subscriber; empty: the default partition.
  eprosima::fastdds::dds::DataReader *
  create_reader(eprosima::fastdds::dds::TopicDescription *topic, QosKind kind,
                eprosima::fastdds::dds::DataReaderListener *listener,
                const std::vector<std::string> &partitions = {});
  // Changes the partitions of the subscriber of `reader` at run time (the subscriber
  // then serves no other reader created later): the writers of the partitions it leaves
  // are unmatched, those of the partitions it joins are matched and, transient local,
  // send it their history. Throws DdsError.
  void set_partitions(eprosima::fastdds::dds::DataReader *reader,
                      const std::vector<std::string> &partitions);

private:
  std::string name_;
  int domain_id_;
  bool secure_;
  eprosima::fastdds::dds::DomainParticipant *participant_{nullptr};
  eprosima::fastdds::dds::Publisher *publisher(const std::string &partition);
  eprosima::fastdds::dds::Subscriber *subscriber(const std::vector<std::string> &partitions);

  std::map<std::string, eprosima::fastdds::dds::Publisher *> publishers_; // by partition
  std::map<std::vector<std::string>, eprosima::fastdds::dds::Subscriber *> subscribers_;
  std::map<std::string, eprosima::fastdds::dds::Topic *> topics_;
  std::unique_ptr<tap::TapWriter> tap_;
};

template <class PubSub> class Writer {
public:
  using Sample = typename PubSub::type;
  Writer(Participant &participant, const std::string &topic_name, QosKind kind,
         const std::string &partition = {})
      : writer_(participant.create_writer(
            participant.topic(topic_name, eprosima::fastdds::dds::TypeSupport(new PubSub())), kind,
            partition)),
        topic_name_(topic_name), tap_(kind == QosKind::step_data ? participant.tap() : nullptr) {
    const auto &guid = writer_->guid();
    std::copy(guid.guidPrefix.value, guid.guidPrefix.value + 12, guid_.begin());
    std::copy(guid.entityId.value, guid.entityId.value + 4, guid_.begin() + 12);
  }

  void write(Sample &sample) {
    bool written = false;
    if (tap_ == nullptr) {
      written = writer_->write(&sample);
    } else {
      // the tap's record carries the source timestamp the readers get
      eprosima::fastrtps::Time_t now;
      eprosima::fastrtps::Time_t::now(now);
      written = writer_->write_w_timestamp(&sample, eprosima::fastdds::dds::HANDLE_NIL, now) ==
                eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
      if (written) {
        const bool serialized =
            with_cdr(type_, sample, [&](const std::uint8_t *cdr, std::size_t length) {
              try {
                tap_->append(topic_name_, now.to_ns(), guid_, cdr, length);
              } catch (const tap::TapError &failure) {
                throw DdsError(failure.what());
              }
            });
        if (!serialized) {
          throw DdsError("the tap cannot serialize a sample of " + topic_name_);
        }
      }
    }
    if (!written) {
      throw DdsError("write failed on " + topic_name_ +
                     " (a matched reader stopped acknowledging for the blocking time, or the "
                     "sample could not be serialized)");
    }
  }
  // Waits until every matched reader acknowledged every sample (before exiting).
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    const BeaconWait waiting; // on the readers (lockstep.hpp: not a stall)
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(timeout);
    const auto nanos = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout - seconds);
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<int32_t>(seconds.count()), static_cast<uint32_t>(nanos.count()))) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }
  int matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

private:
  eprosima::fastdds::dds::DataWriter *writer_;
  std::string topic_name_;
  tap::TapWriter *tap_; // the participant's, for a step_data writer of a tapped process
  tap::Guid guid_{};    // the writer's GUID, for the tap
  PubSub type_;         // serializes a tapped sample
};

// A reader's partition that matches every vehicle's (DDS partition wildcard; vehicle ids
// hold no wildcard characters: the scenario loader allows letters, digits, '-', '_'), for
// observers that do not know the fleet (tests, tools): not the default partition.
inline constexpr const char *kEveryVehiclePartition = "*";

// One writer per vehicle, each in the partition of the vehicle's id, for a topic that the
// wayside writes for every vehicle and that each vehicle reads for itself only (orders,
// movement authorities, radar sets): a vehicle's reader subscribes to its own partition
// and is matched with its own writer only. The cycle's completion marker goes through
// every vehicle's writer after that vehicle's samples, so each reader gets its marker
// in order behind its samples (one writer, one ordered stream).
template <class PubSub> class VehicleWriters {
public:
  using Sample = typename PubSub::type;
  VehicleWriters(Participant &participant, const std::string &topic_name, QosKind kind,
                 const std::vector<std::string> &vehicle_ids) {
    for (const auto &id : vehicle_ids) {
      writers_.emplace(std::piecewise_construct, std::forward_as_tuple(id),
                       std::forward_as_tuple(participant, topic_name, kind, id));
    }
  }
  // To the writer of sample.vehicle_id(); throws DdsError for a vehicle it has none of.
  void write(Sample &sample) {
    const auto found = writers_.find(sample.vehicle_id().to_string());
    if (found == writers_.end()) {
      throw DdsError("no writer for vehicle " + sample.vehicle_id().to_string());
    }
    found->second.write(sample);
  }
  // The same sample (a marker) through every vehicle's writer.
  void write_to_every_vehicle(Sample &sample) {
    for (auto &[id, writer] : writers_) {
      writer.write(sample);
    }
  }
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    bool all = true;
    for (auto &[id, writer] : writers_) {
      all = writer.wait_for_acknowledgments(timeout) && all;
    }
    return all;
  }

private:
  std::map<std::string, Writer<PubSub>> writers_;
};

// The lock-step samples (QosKind::step_data readers) the readers of this process took
// since it started, the figure of the "deliveries" log line (RunReporter::finished).
std::uint64_t step_samples_received();
void count_step_samples(std::uint64_t samples);

// A reader that hands every valid sample to `on_sample` on the middleware's thread.
template <class PubSub> class Reader : public eprosima::fastdds::dds::DataReaderListener {
public:
  using Sample = typename PubSub::type;
  using Callback = std::function<void(const Sample &)>;
  // partitions: see Participant::create_reader.
  Reader(Participant &participant, const std::string &topic_name, QosKind kind, Callback on_sample,
         const std::vector<std::string> &partitions = {})
      : participant_(participant), on_sample_(std::move(on_sample)),
        step_data_(kind == QosKind::step_data) {
    reader_ = participant.create_reader(
        participant.topic(topic_name, eprosima::fastdds::dds::TypeSupport(new PubSub())), kind,
        this, partitions);
  }
  Reader(const Reader &) = delete;
  Reader &operator=(const Reader &) = delete;
  // A reader that goes away during a run is deleted from its participant (a node that
  // changes its subscriptions); after Participant::close() there is nothing to delete.
  ~Reader() override { participant_.delete_reader(reader_); }

  void on_data_available(eprosima::fastdds::dds::DataReader *reader) override {
    Sample sample;
    eprosima::fastdds::dds::SampleInfo info;
    std::uint64_t taken = 0;
    while (reader->take_next_sample(&sample, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        ++taken;
        on_sample_(sample);
      }
    }
    if (step_data_) {
      count_step_samples(taken);
    }
  }
  eprosima::fastdds::dds::DataReader *entity() const { return reader_; }
  // The writers this reader is matched with now.
  int matched_writers() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

private:
  Participant &participant_;
  Callback on_sample_;
  bool step_data_;
  eprosima::fastdds::dds::DataReader *reader_{nullptr};
};

// Flushes Fast DDS's asynchronous log (call before exit, or its errors are lost).
void flush_middleware_log();

} // namespace ifom::dds
