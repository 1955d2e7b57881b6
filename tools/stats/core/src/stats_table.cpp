#include "ifom/stats/stats_table.hpp"

#include "ifom/common/csv.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace ifom::stats {

std::optional<double> quantile(std::vector<float> values, double q) {
  if (values.empty()) {
    return std::nullopt;
  }
  const auto rank = static_cast<std::size_t>(
      std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size())));
  const std::size_t index = rank == 0 ? 0 : rank - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index),
                   values.end());
  return values[index];
}

void StatsTable::on_endpoint(const std::string &guid, const std::string &topic) {
  topic_of_[guid] = topic;
}

void StatsTable::on_latency(const std::string &writer_guid, const std::string &,
                            double latency_ns) {
  latency_by_writer_[writer_guid].push_back(static_cast<float>(latency_ns));
  ++latency_samples_;
}

void StatsTable::on_counter(Counter counter, const std::string &guid, std::uint64_t count,
                            double wall_s) {
  auto [entry, fresh] = counters_.try_emplace({counter, guid}, Count{count, count, wall_s, wall_s});
  if (!fresh) {
    entry->second.last = count;
    entry->second.last_wall_s = wall_s;
  }
}

void StatsTable::on_throughput(bool publication, const std::string &guid, double bytes_per_s) {
  throughput_[{publication, guid}] = bytes_per_s;
}

std::vector<TopicRow> StatsTable::rows() const {
  std::map<std::string, TopicRow> by_topic;
  auto row_of = [&](const std::string &guid) -> TopicRow * {
    const auto found = topic_of_.find(guid);
    if (found == topic_of_.end()) {
      return nullptr;
    }
    TopicRow &row = by_topic[found->second];
    row.topic = found->second;
    return &row;
  };
  std::map<std::string, std::vector<float>> values;
  for (const auto &[guid, latencies] : latency_by_writer_) {
    if (TopicRow *row = row_of(guid)) {
      auto &all = values[row->topic];
      all.insert(all.end(), latencies.begin(), latencies.end());
    }
  }
  for (const auto &[key, count] : counters_) {
    if (TopicRow *row = row_of(key.second)) {
      switch (key.first) {
      case Counter::datas:
        if (count.last_wall_s > count.first_wall_s) { // the rate between two counts
          row->data_per_s += static_cast<double>(count.last - count.first) /
                             (count.last_wall_s - count.first_wall_s);
        }
        break;
      case Counter::resent_datas:
        row->resent_datas += count.last;
        break;
      case Counter::heartbeats:
        row->heartbeats += count.last;
        break;
      case Counter::acknacks:
        row->acknacks += count.last;
        break;
      }
    }
  }
  for (const auto &[key, bytes_per_s] : throughput_) {
    if (TopicRow *row = row_of(key.second)) {
      (key.first ? row->publication_Bps : row->subscription_Bps) += bytes_per_s;
    }
  }
  std::vector<TopicRow> rows;
  for (auto &[topic, row] : by_topic) {
    if (const auto found = values.find(topic); found != values.end()) {
      row.latency_samples = found->second.size();
      const auto median_ns = quantile(found->second, 0.5);
      const auto p99_ns = quantile(found->second, 0.99);
      row.latency_median_us = *median_ns * 1e-3;
      row.latency_p99_us = *p99_ns * 1e-3;
    }
    rows.push_back(row);
  }
  return rows;
}

namespace {
std::string number(std::optional<double> value, int digits) {
  if (!value) {
    return "-";
  }
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << *value;
  return out.str();
}
} // namespace

std::string StatsTable::render() const {
  std::ostringstream out;
  out << std::left << std::setw(28) << "topic" << std::right << std::setw(10) << "samples"
      << std::setw(12) << "median[us]" << std::setw(12) << "p99[us]" << std::setw(10) << "DATA/s"
      << std::setw(12) << "pub[B/s]" << std::setw(12) << "sub[B/s]" << std::setw(9) << "resent"
      << std::setw(11) << "heartbeats" << std::setw(10) << "acknacks"
      << "\n";
  for (const TopicRow &row : rows()) {
    out << std::left << std::setw(28) << row.topic << std::right << std::setw(10)
        << row.latency_samples << std::setw(12) << number(row.latency_median_us, 1) << std::setw(12)
        << number(row.latency_p99_us, 1) << std::setw(10) << number(row.data_per_s, 0)
        << std::setw(12) << number(row.publication_Bps, 0) << std::setw(12)
        << number(row.subscription_Bps, 0) << std::setw(9) << row.resent_datas << std::setw(11)
        << row.heartbeats << std::setw(10) << row.acknacks << "\n";
  }
  return out.str();
}

std::string StatsTable::csv() const {
  std::string text = csv::header({"topic", "latency_samples", "latency_median_us", "latency_p99_us",
                                  "data_per_s", "publication_Bps", "subscription_Bps",
                                  "resent_datas", "heartbeats", "acknacks"}) +
                     "\n";
  for (const TopicRow &row : rows()) {
    text += csv::join({row.topic, std::to_string(row.latency_samples),
                       number(row.latency_median_us, 3), number(row.latency_p99_us, 3),
                       number(row.data_per_s, 3), number(row.publication_Bps, 3),
                       number(row.subscription_Bps, 3), std::to_string(row.resent_datas),
                       std::to_string(row.heartbeats), std::to_string(row.acknacks)}) +
            "\n";
  }
  return text;
}

} // namespace ifom::stats
