// One DDS participant per process, created from the repository's XML QoS profiles,
// with typed writers and readers. The only place that knows Fast DDS entity plumbing;
// nodes use Writer<PubSub> and Reader<PubSub>.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace ifom::dds {

// QoS profile names in config/qos_profiles.xml (docs/topics.md says which topic uses which).
// The monitor_* kinds are readers only, best effort and volatile (operator monitors: no
// writer waits for them); their topics are written with step_data, durable_state, event.
enum class QosKind { step_data, durable_state, event, monitor_latest, monitor_event };

class DdsError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class Participant {
public:
  // Loads `qos_file` (once per process) and creates the participant named `name` on
  // `domain_id` from the profile "ifom_participant". `listener`, if given, gets the
  // discovery callbacks only (status mask none: the readers' listeners keep their
  // data). Throws DdsError.
  Participant(const std::string &name, int domain_id, const std::filesystem::path &qos_file,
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

  // Topic of the given type (registered on first use).
  eprosima::fastdds::dds::Topic *topic(const std::string &topic_name,
                                       eprosima::fastdds::dds::TypeSupport type);
  // partition: the DDS partition of the writer's publisher; empty: the default one.
  // A vehicle's lock-step samples are written in the partition named by its id, so a
  // reader that wants vehicle V2 only (its VOBC, the radar of the vehicle behind it) is
  // not even matched with the other vehicles' writers: no data, no GAP, no heartbeat.
  // (A content filter does not do that: a writer still sends every filtered reader a GAP
  // for each sample it leaves out.)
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
  // A content-filtered view of `topic` (DDS-SQL, e.g. "vehicle_id = %0" with {"'V1'"}):
  // the writers evaluate the filter and do not send what the reader does not want.
  eprosima::fastdds::dds::ContentFilteredTopic *
  filtered_topic(eprosima::fastdds::dds::Topic *topic, const std::string &expression,
                 const std::vector<std::string> &parameters);

private:
  std::string name_;
  int domain_id_;
  eprosima::fastdds::dds::DomainParticipant *participant_{nullptr};
  eprosima::fastdds::dds::Publisher *publisher(const std::string &partition);
  eprosima::fastdds::dds::Subscriber *subscriber(const std::vector<std::string> &partitions);

  std::map<std::string, eprosima::fastdds::dds::Publisher *> publishers_; // by partition
  std::map<std::vector<std::string>, eprosima::fastdds::dds::Subscriber *> subscribers_;
  std::map<std::string, eprosima::fastdds::dds::Topic *> topics_;
  int filtered_topics_{0};
};

// Which instances a reader wants (empty expression = all).
struct ContentFilter {
  std::string expression;              // DDS-SQL over the type's fields
  std::vector<std::string> parameters; // %0, %1, ... (strings quoted: "'V1'")
};

template <class PubSub> class Writer {
public:
  using Sample = typename PubSub::type;
  Writer(Participant &participant, const std::string &topic_name, QosKind kind,
         const std::string &partition = {})
      : writer_(participant.create_writer(
            participant.topic(topic_name, eprosima::fastdds::dds::TypeSupport(new PubSub())), kind,
            partition)),
        topic_name_(topic_name) {}

  void write(Sample &sample) {
    if (!writer_->write(&sample)) {
      throw DdsError("write failed on " + topic_name_ +
                     " (a matched reader stopped acknowledging for the blocking time, or the "
                     "sample could not be serialized)");
    }
  }
  // Waits until every matched reader acknowledged every sample (before exiting).
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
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
         const ContentFilter &filter = {}, const std::vector<std::string> &partitions = {})
      : participant_(participant), on_sample_(std::move(on_sample)),
        step_data_(kind == QosKind::step_data) {
    auto *topic = participant.topic(topic_name, eprosima::fastdds::dds::TypeSupport(new PubSub()));
    eprosima::fastdds::dds::TopicDescription *description = topic;
    if (!filter.expression.empty()) {
      description = participant.filtered_topic(topic, filter.expression, filter.parameters);
    }
    reader_ = participant.create_reader(description, kind, this, partitions);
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
