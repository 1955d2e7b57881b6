// ifom_stats's table (tools/stats/core): latencies gathered per topic through the
// writers' GUIDs, counters and throughput summed per topic, DATA per second from two
// counts, quantiles by nearest rank.
#include "ifom/stats/stats_table.hpp"

#include <gtest/gtest.h>

namespace {

using ifom::stats::Counter;
using ifom::stats::StatsTable;

TEST(StatsTable, Quantiles) {
  EXPECT_FALSE(ifom::stats::quantile({}, 0.5).has_value());
  std::vector<float> values;
  for (int v = 100; v >= 1; --v) {
    values.push_back(static_cast<float>(v));
  }
  EXPECT_DOUBLE_EQ(*ifom::stats::quantile(values, 0.5), 50.0);
  EXPECT_DOUBLE_EQ(*ifom::stats::quantile(values, 0.99), 99.0);
  EXPECT_DOUBLE_EQ(*ifom::stats::quantile(values, 1.0), 100.0);
  EXPECT_DOUBLE_EQ(*ifom::stats::quantile(values, 0.0), 1.0);
}

TEST(StatsTable, GathersPerTopicThroughTheEndpoints) {
  StatsTable table;
  table.on_endpoint("w1", "ifom/vehicle/state");
  table.on_endpoint("w2", "ifom/vehicle/state");
  table.on_endpoint("r1", "ifom/vehicle/state");
  table.on_endpoint("w3", "ifom/vehicle/command");
  // 1..10 us on two writers of the state, 5 us once on the command
  for (int i = 1; i <= 10; ++i) {
    table.on_latency(i % 2 == 0 ? "w1" : "w2", "r1", i * 1000.0);
  }
  table.on_latency("w3", "r1", 5000.0);
  table.on_latency("unknown", "r1", 1e9); // no topic known: left out of the rows
  table.on_counter(Counter::resent_datas, "w1", 3, 1.0);
  table.on_counter(Counter::resent_datas, "w1", 4, 2.0); // a count since creation: the latest
  table.on_counter(Counter::resent_datas, "w2", 1, 1.0);
  table.on_counter(Counter::heartbeats, "w1", 7, 1.0);
  table.on_counter(Counter::acknacks, "r1", 9, 1.0);
  // DATA: 100 per second on w1 (200 in 2 s), 50 on w2; one count alone gives no rate
  table.on_counter(Counter::datas, "w1", 1000, 10.0);
  table.on_counter(Counter::datas, "w1", 1200, 12.0);
  table.on_counter(Counter::datas, "w2", 10, 10.0);
  table.on_counter(Counter::datas, "w2", 60, 11.0);
  table.on_counter(Counter::datas, "w3", 10, 10.0);
  table.on_throughput(true, "w1", 100.0);
  table.on_throughput(true, "w2", 50.0);
  table.on_throughput(false, "r1", 20.0);

  const auto rows = table.rows();
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_EQ(rows[0].topic, "ifom/vehicle/command");
  EXPECT_EQ(rows[0].latency_samples, 1U);
  EXPECT_DOUBLE_EQ(*rows[0].latency_median_us, 5.0);
  const auto &state = rows[1];
  EXPECT_EQ(state.topic, "ifom/vehicle/state");
  EXPECT_EQ(state.latency_samples, 10U);
  EXPECT_DOUBLE_EQ(*state.latency_median_us, 5.0);
  EXPECT_DOUBLE_EQ(*state.latency_p99_us, 10.0);
  EXPECT_DOUBLE_EQ(state.data_per_s, 150.0);
  EXPECT_DOUBLE_EQ(rows[0].data_per_s, 0.0);
  EXPECT_EQ(state.resent_datas, 5U);
  EXPECT_EQ(state.heartbeats, 7U);
  EXPECT_EQ(state.acknacks, 9U);
  EXPECT_DOUBLE_EQ(state.publication_Bps, 150.0);
  EXPECT_DOUBLE_EQ(state.subscription_Bps, 20.0);
  EXPECT_EQ(table.latency_samples(), 12U);

  const std::string csv = table.csv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "topic,latency_samples,latency_median_us,latency_p99_us,data_per_s,"
            "publication_Bps,subscription_Bps,resent_datas,heartbeats,acknacks");
  EXPECT_NE(csv.find("ifom/vehicle/state,10,5.000,10.000,150.000,150.000,20.000,5,7,9"),
            std::string::npos);
  EXPECT_NE(table.render().find("ifom/vehicle/command"), std::string::npos);
}

} // namespace
