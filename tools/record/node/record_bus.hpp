// The DDS part of ifom_record and ifom_replay. Recorder: one extra participant with a
// reader on every topic of the data model (ifom::record::catalog()), each with its
// writers' reliability and durability (the nodes' reader profiles), the vehicles'
// topics in every partition ("*"); each sample is serialized again with its type's
// PubSubType (the same CDR bytes as on the wire) and stored with its SampleInfo's source
// timestamp and writer GUID. Replayer: one writer per topic and partition with the
// topic's profile; each sample is deserialized into its compiled type and written
// again, so that keys, instances and the announced TypeObject are the real type's.
//
// The recorder publishes its progress on ifom/sim/status as participant "recorder": the
// step up to which it has every vehicle's state (the smallest of the vehicles' last
// recorded steps), every dds::kRecorderStatusSteps steps; plants started with
// --recorder-lag hold for it (ifom/dds/recorder_gate.hpp).
#pragma once

#include "ifom/dds/participant.hpp"
#include "ifom/record/recording.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace ifom::record {

class Recorder {
public:
  // Joins `domain_id` as participant `name` and stores every sample of `topics` (every
  // topic of the catalog when empty) into `store` (which must outlive the recorder).
  // With a `tap_dir` the lock-step (step_data) topics are not read from the bus: close()
  // merges the nodes' tap files of that folder instead (tools/record/README.md, "Taps").
  // Throws dds::DdsError.
  Recorder(Writer &store, int domain_id, const std::filesystem::path &qos_file,
           const std::vector<std::string> &topics = {}, const std::string &name = "recorder",
           const std::filesystem::path &tap_dir = {});
  ~Recorder();
  Recorder(const Recorder &) = delete;
  Recorder &operator=(const Recorder &) = delete;

  std::uint64_t samples() const;
  // Samples of the lock-step and event topics the recorder's readers never got
  // (LossCounter): they left their writer's history before the recorder had them.
  std::uint64_t lost() const;
  // Samples of the state topics (durable_state: the last value per instance) that the
  // recorder never got because a newer value of their instance replaced them first:
  // what that QoS promises a reader, no loss of the run's state.
  std::uint64_t superseded() const;
  // The first error of the store (a full disk), empty while there is none.
  std::string error() const;
  // Stops recording: deletes the participant (no callback afterwards), then merges the
  // tap files, if any, and sorts the recording by source time; the merged files are
  // removed. A tap that cannot be read is the recorder's error() (its files are kept).
  void close();
  // Samples merged from tap files, and the files.
  std::uint64_t tapped() const;
  std::uint64_t tap_files() const;

  struct TopicReader; // one reader with its listener (record_bus.cpp)

private:
  mutable std::mutex mutex_;
  Writer &store_;
  std::string error_;
  LossCounter losses_;     // step_data and event topics
  LossCounter superseded_; // durable_state topics
  bool closed_{false};
  std::vector<std::string> topics_;
  std::filesystem::path tap_dir_;
  std::uint64_t tapped_{0}, tap_files_{0};
  void merge_taps();
  // Whether the recording takes topic `name` (--topic; all when none was given).
  bool records(const std::string &name) const;
  std::map<std::string, std::int64_t> last_state_step_; // per vehicle
  std::int64_t published_step_{-1};                     // the last progress published
  dds::Participant participant_;
  std::mutex status_mutex_; // one status write at a time, steps increasing
  dds::Writer<ifom::msg::SimStatusPubSubType> status_writer_;
  std::vector<std::unique_ptr<TopicReader>> readers_;
  friend struct TopicReader;
  // `sequence`: its writer's sequence number; `durable`: a durable_state topic's
  void store(const Sample &sample, std::uint64_t sequence, bool durable);
  void publish_status(ifom::msg::ParticipantState state, std::int64_t step);
};

// Writes a recording's samples again.
class Replayer {
public:
  Replayer(int domain_id, const std::filesystem::path &qos_file,
           const std::string &name = "replay");
  ~Replayer();
  Replayer(const Replayer &) = delete;
  Replayer &operator=(const Replayer &) = delete;

  // Creates the writer of every (topic, key partition) of `recording` in `topics` (all
  // when empty) before the first sample is written, so that readers can match first.
  void prepare(const Reader &recording, const std::vector<std::string> &topics);
  // True when every writer has at least `readers` matched readers.
  bool matched(int readers) const;
  // Writes one sample (deserialized into its type). Throws dds::DdsError.
  void write(const Sample &sample);
  // Waits until every reader acknowledged what was written (reliable readers).
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout);
  std::uint64_t written() const { return written_; }

  struct TopicWriter; // one writer of one topic and partition (record_bus.cpp)

private:
  dds::Participant participant_;
  std::map<std::pair<std::string, std::string>, std::unique_ptr<TopicWriter>> writers_;
  TopicWriter &writer(const std::string &topic, const std::string &partition);
  // The partition of each recorded writer (GUID) of a partitioned topic, from its
  // vehicle's samples: a marker it wrote is replayed in the same partition.
  std::map<std::string, std::string> writer_partitions_;
  std::uint64_t written_{0};
};

} // namespace ifom::record
