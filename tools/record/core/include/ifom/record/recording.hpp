// A recording of a run (ifom_record, tools/record/README.md): one SQLite file, laid out
// the way rosbag2 stores its bags (a table of topics, a table of samples): each sample's
// CDR bytes as its writer serialized them, with its topic, key, step, source timestamp
// and writer GUID. No DDS here: the node serializes and deserializes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace ifom::record {

class RecordingError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// The QoS a topic is written with (config/qos_profiles.xml): the replay writes it the same.
enum class TopicQos { step_data, durable_state, event };
const char *qos_name(TopicQos qos);
std::optional<TopicQos> qos_from_name(const std::string &name);

// One topic of the data model (docs/topics.md).
struct TopicInfo {
  std::string name; // "ifom/vehicle/state"
  std::string type; // "ifom::msg::VehicleState"
  TopicQos qos;     // the writers' profile
  // Written in the DDS partition named by the sample's key; a marker (key "*") of the
  // wayside's per-vehicle topics goes through every vehicle's writer (dds::VehicleWriters).
  bool partitioned;
};

// Every topic of idl/ifom.idl's data model, in docs/topics.md's order.
const std::vector<TopicInfo> &catalog();
const TopicInfo *find_topic(const std::string &name);
// The first of `topics` that is no topic of the catalog; null when all are.
const std::string *first_unknown_topic(const std::vector<std::string> &topics);

// One recorded sample.
struct Sample {
  std::string topic;
  std::string key;                  // the key field (vehicle id, participant, route, ...) as text
  std::optional<std::int64_t> step; // the sample's step [-] (none: the type has no step)
  std::int64_t source_timestamp_ns; // the writer's source timestamp [ns since 1970]
  std::string writer_guid;          // "prefix|entity", as Fast DDS prints a GUID
  std::vector<std::uint8_t> cdr;    // the serialized payload (encapsulation header included)
};

// Writes a recording. Samples are inserted in transactions of kBatch samples (and at
// close), so that a recorder costs a few microseconds per sample.
class Writer {
public:
  // Creates `file` (an existing file is refused: a recording is never overwritten).
  explicit Writer(const std::filesystem::path &file);
  ~Writer();
  Writer(const Writer &) = delete;
  Writer &operator=(const Writer &) = delete;

  void set_meta(const std::string &key, const std::string &value);
  void add(const Sample &sample);
  // Renumbers every sample added so far in the order of their source timestamps (ties:
  // in the order added): after merging the nodes' taps behind the samples received.
  void sort_by_source_time();
  // Commits what is pending and closes the file.
  void close();
  std::uint64_t samples() const { return samples_; }

  static constexpr int kBatch = 1000;

private:
  std::int64_t topic_id(const std::string &topic);
  void exec(const char *sql);
  sqlite3 *db_{nullptr};
  sqlite3_stmt *insert_{nullptr};
  std::map<std::string, std::int64_t> topic_ids_;
  int pending_{0};
  std::uint64_t samples_{0};
};

// What a recording holds, per topic.
struct TopicSummary {
  TopicInfo topic;
  std::uint64_t samples{0};
  std::uint64_t keys{0}; // distinct instances [-]
  std::optional<std::int64_t> first_step, last_step;
  std::int64_t first_time_ns{0}, last_time_ns{0}; // source timestamps [ns]
};

class Reader {
public:
  explicit Reader(const std::filesystem::path &file);
  ~Reader();
  Reader(const Reader &) = delete;
  Reader &operator=(const Reader &) = delete;

  std::map<std::string, std::string> meta() const;
  std::vector<TopicSummary> summary() const;
  // The distinct (topic, key) pairs of `topics` (all when empty).
  std::vector<std::pair<std::string, std::string>>
  instances(const std::vector<std::string> &topics) const;
  // Every sample of `topics` (all when empty) in the recording's order (as received, or
  // by source timestamp when the recording merged taps: Writer::sort_by_source_time);
  // `on_sample` returns false to stop.
  void for_each(const std::vector<std::string> &topics,
                const std::function<bool(const Sample &)> &on_sample) const;

private:
  sqlite3 *db_{nullptr};
};

// The text of ifom_record --info.
std::string info_text(const std::filesystem::path &file, const Reader &reader);

// The samples a recorder never got, from its writers' sequence numbers: a writer numbers
// its samples 1, 2, 3, ... and a reliable reader gets them in that order, so a jump after
// the first sample received from a writer is a loss (in Fast DDS 2.9 samples that left the
// writer's history before a reader had them are not reported as SampleLostStatus).
class LossCounter {
public:
  // A sample numbered `sequence` of `writer` (its GUID) arrived; returns how many of the
  // writer's samples before it were skipped.
  std::uint64_t arrived(const std::string &writer, std::uint64_t sequence);
  std::uint64_t lost() const { return lost_; }

private:
  std::map<std::string, std::uint64_t> last_; // per writer
  std::uint64_t lost_{0};
};

// Replay pacing: the wall time [ns after the replay's start] at which a sample with
// source timestamp `source_ns` is written, at `rate` times the recorded pace (first
// sample at 0; rate 0: as fast as possible, always 0).
std::int64_t replay_offset_ns(std::int64_t first_source_ns, std::int64_t source_ns, double rate);

} // namespace ifom::record
