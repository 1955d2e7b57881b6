// The recording file of ifom_record (tools/record/core): what is written is read back
// in order, byte for byte, with its columns; --info's summary; the replay's pacing.
#include "ifom/record/recording.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using ifom::record::Sample;

fs::path fresh_file(const std::string &name) {
  const fs::path dir = fs::path(IFOM_BUILD_DIR) / "tests" / "unit" / "observe";
  fs::create_directories(dir);
  const fs::path file = dir / (name + "-" + std::to_string(::getpid()) + ".db3");
  fs::remove(file);
  return file;
}

Sample sample(const std::string &topic, const std::string &key, std::optional<std::int64_t> step,
              std::int64_t time_ns, std::vector<std::uint8_t> cdr) {
  return {topic, key, step, time_ns, "01.0f.aa.bb|0.0.1.3", std::move(cdr)};
}

TEST(Recording, ReadsBackEverySampleInOrderWithItsColumns) {
  const fs::path file = fresh_file("order");
  std::vector<Sample> written;
  {
    ifom::record::Writer writer(file);
    writer.set_meta("domain", "42");
    // more than one transaction (kBatch) and two topics interleaved
    for (int k = 0; k < ifom::record::Writer::kBatch + 5; ++k) {
      written.push_back(sample("ifom/vehicle/state", k % 2 == 0 ? "V1" : "V2", k, 1000 + 10 * k,
                               {0, 1, static_cast<std::uint8_t>(k % 256), 0}));
      writer.add(written.back());
      if (k % 100 == 0) {
        written.push_back(sample("ifom/ats/forecast", "UP", std::nullopt, 1005 + 10 * k, {0, 1}));
        writer.add(written.back());
      }
    }
    writer.close();
    EXPECT_EQ(writer.samples(), written.size());
  }
  const ifom::record::Reader reader(file);
  EXPECT_EQ(reader.meta().at("domain"), "42");
  std::size_t index = 0;
  reader.for_each({}, [&](const Sample &read) {
    EXPECT_LT(index, written.size());
    const Sample &expected = written[index++];
    EXPECT_EQ(read.topic, expected.topic);
    EXPECT_EQ(read.key, expected.key);
    EXPECT_EQ(read.step, expected.step);
    EXPECT_EQ(read.source_timestamp_ns, expected.source_timestamp_ns);
    EXPECT_EQ(read.writer_guid, expected.writer_guid);
    EXPECT_EQ(read.cdr, expected.cdr);
    return true;
  });
  EXPECT_EQ(index, written.size());

  std::size_t forecasts = 0;
  reader.for_each({"ifom/ats/forecast"}, [&](const Sample &read) {
    EXPECT_EQ(read.topic, "ifom/ats/forecast");
    ++forecasts;
    return true;
  });
  EXPECT_EQ(forecasts, 11U);

  const auto topics = reader.summary();
  ASSERT_EQ(topics.size(), 2U);
  EXPECT_EQ(topics[0].topic.name, "ifom/vehicle/state");
  EXPECT_EQ(topics[0].topic.type, "ifom::msg::VehicleState");
  EXPECT_TRUE(topics[0].topic.partitioned);
  EXPECT_EQ(topics[0].samples, static_cast<std::uint64_t>(ifom::record::Writer::kBatch + 5));
  EXPECT_EQ(topics[0].keys, 2U);
  EXPECT_EQ(topics[0].first_step, 0);
  EXPECT_EQ(topics[0].last_step, ifom::record::Writer::kBatch + 4);
  EXPECT_FALSE(topics[1].first_step.has_value());
  EXPECT_EQ(reader.instances({"ifom/vehicle/state"}).size(), 2U);

  const std::string info = ifom::record::info_text(file, reader);
  EXPECT_NE(info.find("ifom/ats/forecast"), std::string::npos);
  EXPECT_NE(info.find("ifom::msg::PassengerFlowForecast"), std::string::npos);
  EXPECT_NE(info.find("samples: " + std::to_string(written.size()) + " on 2 topics"),
            std::string::npos);
  fs::remove(file);
}

TEST(Recording, NeverOverwritesAndRefusesWhatIsNoRecording) {
  const fs::path file = fresh_file("refuse");
  {
    ifom::record::Writer writer(file);
    EXPECT_THROW(writer.add(sample("ifom/no/such", "V1", 0, 0, {0})), ifom::record::RecordingError);
  }
  EXPECT_THROW(ifom::record::Writer{file}, ifom::record::RecordingError);
  EXPECT_THROW(ifom::record::Reader{file.string() + ".missing"}, ifom::record::RecordingError);
  fs::remove(file);
}

TEST(Recording, CatalogNamesEveryTopicOnce) {
  const auto &topics = ifom::record::catalog();
  EXPECT_EQ(topics.size(), 17U);
  for (const auto &topic : topics) {
    EXPECT_EQ(ifom::record::find_topic(topic.name), &topic);
    EXPECT_EQ(ifom::record::qos_from_name(ifom::record::qos_name(topic.qos)), topic.qos);
  }
  EXPECT_EQ(ifom::record::find_topic("ifom/none"), nullptr);
}

TEST(Recording, LossCounterCountsTheSequenceNumbersSkippedPerWriter) {
  ifom::record::LossCounter losses;
  // a recorder that matched late starts anywhere: nothing before the first is counted
  EXPECT_EQ(losses.arrived("w1", 1001), 0U);
  EXPECT_EQ(losses.arrived("w1", 1002), 0U);
  EXPECT_EQ(losses.arrived("w2", 1), 0U);    // writers are counted apart
  EXPECT_EQ(losses.arrived("w1", 1010), 7U); // 1003..1009 never came
  EXPECT_EQ(losses.arrived("w2", 2), 0U);
  EXPECT_EQ(losses.arrived("w1", 1010), 0U); // a repeat is no loss
  EXPECT_EQ(losses.arrived("w2", 5), 2U);
  EXPECT_EQ(losses.lost(), 9U);
}

TEST(Recording, ReplayPacing) {
  // 2 s after the first sample at rate 1 is 2 s; at rate 4, 0.5 s; rate 0: no wait
  EXPECT_EQ(ifom::record::replay_offset_ns(1'000, 2'000'001'000, 1.0), 2'000'000'000);
  EXPECT_EQ(ifom::record::replay_offset_ns(1'000, 2'000'001'000, 4.0), 500'000'000);
  EXPECT_EQ(ifom::record::replay_offset_ns(1'000, 2'000'001'000, 0.0), 0);
  // a sample stamped before the first (another writer's clock order) is not delayed
  EXPECT_EQ(ifom::record::replay_offset_ns(1'000, 500, 1.0), 0);
}

} // namespace
