// ifom_stats's table (tools/stats/README.md): Fast DDS statistics samples, keyed by
// entity GUIDs, gathered per topic of the run. No DDS here: the node hands over GUIDs as
// text and the topic of every endpoint it discovered.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ifom::stats {

// The counters of Fast DDS's statistics module this table reads (EntityCount samples,
// each the entity's count since it was created): DATA sent (one per matched reader),
// DATA resent, HEARTBEATs (writers), ACKNACKs (readers).
enum class Counter { datas, resent_datas, heartbeats, acknacks };

struct TopicRow {
  std::string topic;
  std::uint64_t latency_samples{0};                        // latency samples taken [-]
  std::optional<double> latency_median_us, latency_p99_us; // [us]
  double data_per_s{0.0};        // DATA sent per second of wall time, all writers [1/s]
  double publication_Bps{0.0};   // latest publication throughput, all writers [B/s]
  double subscription_Bps{0.0};  // latest subscription throughput, all readers [B/s]
  std::uint64_t resent_datas{0}; // DATA resent, all writers [-]
  std::uint64_t heartbeats{0};   // HEARTBEATs sent, all writers [-]
  std::uint64_t acknacks{0};     // ACKNACKs sent, all readers [-]
};

class StatsTable {
public:
  // An endpoint (writer or reader) of `topic` with the GUID `guid`, as discovered.
  void on_endpoint(const std::string &guid, const std::string &topic);
  // One latency sample of the pair (writer, reader) [ns]. Fast DDS's statistics writers
  // keep the last 10 samples per pair and send them through a flow controller, so these
  // are a sample of the deliveries, not every one.
  void on_latency(const std::string &writer_guid, const std::string &reader_guid,
                  double latency_ns);
  // A counter of the entity `guid`, received at `wall_s` [s] (any steady clock).
  void on_counter(Counter counter, const std::string &guid, std::uint64_t count, double wall_s);
  // Throughput of a writer (publication) or a reader (subscription) [B/s].
  void on_throughput(bool publication, const std::string &guid, double bytes_per_s);

  // One row per topic with any sample; samples of endpoints not (yet) discovered are
  // kept and counted once their topic is known. Sorted by topic.
  std::vector<TopicRow> rows() const;
  std::string render() const;
  // The rows as CSV (ifom_csv), with a header line.
  std::string csv() const;
  std::uint64_t latency_samples() const { return latency_samples_; }

private:
  struct Count {
    std::uint64_t first{0}, last{0};            // [-]
    double first_wall_s{0.0}, last_wall_s{0.0}; // [s]
  };
  std::map<std::string, std::string> topic_of_;                 // GUID -> topic
  std::map<std::string, std::vector<float>> latency_by_writer_; // [ns]
  std::map<std::pair<Counter, std::string>, Count> counters_;
  std::map<std::pair<bool, std::string>, double> throughput_;
  std::uint64_t latency_samples_{0};
};

// The q-quantile (0..1) of `values` (nearest rank); none when empty.
std::optional<double> quantile(std::vector<float> values, double q);

} // namespace ifom::stats
