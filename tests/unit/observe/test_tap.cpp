// The tap file of a recording (ifom/common/tap.hpp): what a node appends is read back
// record for record, also while the file is still open (a process killed before its
// close leaves every completed record readable), across the growth of the mapping.
#include "ifom/common/tap.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

fs::path fresh_tap(const std::string &name) {
  const fs::path file = fs::path(IFOM_BUILD_DIR) / "tests" / "unit" /
                        (name + "-" + std::to_string(::getpid()) + ".tap");
  fs::create_directories(file.parent_path());
  fs::remove(file);
  return file;
}

ifom::tap::Guid guid(std::uint8_t seed) {
  ifom::tap::Guid g{};
  for (std::size_t i = 0; i < g.size(); ++i) {
    g[i] = static_cast<std::uint8_t>(seed + i);
  }
  return g;
}

std::vector<std::uint8_t> cdr(std::size_t length, std::uint8_t seed) {
  std::vector<std::uint8_t> bytes(length);
  for (std::size_t i = 0; i < length; ++i) {
    bytes[i] = static_cast<std::uint8_t>(seed * 31 + i);
  }
  return bytes;
}

TEST(Tap, ReadsBackEveryRecordWithItsFields) {
  const fs::path file = fresh_tap("tap_fields");
  {
    ifom::tap::TapWriter writer(file);
    // lengths 1..7 exercise the 4-byte alignment of the records behind them
    for (std::uint8_t i = 0; i < 7; ++i) {
      const auto bytes = cdr(i + 1U, i);
      writer.append(i % 2 == 0 ? "ifom/vehicle/state" : "ifom/vehicle/command", 1000 + i, guid(i),
                    bytes.data(), bytes.size());
    }
    EXPECT_EQ(writer.records(), 7U);
  }
  const auto records = ifom::tap::read(file);
  ASSERT_EQ(records.size(), 7U);
  for (std::uint8_t i = 0; i < 7; ++i) {
    EXPECT_EQ(records[i].topic, i % 2 == 0 ? "ifom/vehicle/state" : "ifom/vehicle/command");
    EXPECT_EQ(records[i].source_timestamp_ns, 1000 + i);
    EXPECT_EQ(records[i].writer_guid, guid(i));
    EXPECT_EQ(records[i].cdr, cdr(i + 1U, i));
  }
  fs::remove(file);
}

TEST(Tap, AFileNotClosedHoldsEveryCompletedRecordAcrossItsGrowth) {
  const fs::path file = fresh_tap("tap_open");
  ifom::tap::TapWriter writer(file);
  const auto bytes = cdr(1500, 3);
  constexpr int kRecords = 6000; // about 9 MB: beyond the first 4 MB mapping
  for (int i = 0; i < kRecords; ++i) {
    writer.append("ifom/vehicle/multibody", i, guid(1), bytes.data(), bytes.size());
  }
  // read while the writer still has it mapped, as after a SIGKILL: the zero length behind
  // the last record ends it
  const auto records = ifom::tap::read(file);
  ASSERT_EQ(records.size(), static_cast<std::size_t>(kRecords));
  EXPECT_EQ(records.back().source_timestamp_ns, kRecords - 1);
  EXPECT_EQ(records.back().cdr, bytes);
  EXPECT_GT(fs::file_size(file), 9'000'000U);
  writer.close();
  EXPECT_EQ(ifom::tap::read(file).size(), static_cast<std::size_t>(kRecords));
  fs::remove(file);
}

TEST(Tap, RefusesAnExistingFileAndWhatIsNoTap) {
  const fs::path file = fresh_tap("tap_refuse");
  { std::ofstream(file) << "not a tap file at all"; }
  EXPECT_THROW(ifom::tap::TapWriter writer(file), ifom::tap::TapError);
  EXPECT_THROW(ifom::tap::read(file), ifom::tap::TapError);
  EXPECT_THROW(ifom::tap::read(file.string() + ".missing"), ifom::tap::TapError);
  fs::remove(file);
}

// A restarted process goes on with its file (the OC's journal, oc/README.md): behind the
// last complete record; the bytes of a record a kill cut short (its length still zero)
// must not be read as records once new ones are appended before them.
TEST(Tap, AppendingGoesOnBehindTheLastCompleteRecordAndClearsOneCutShort) {
  const fs::path file = fresh_tap("tap_append");
  const auto bytes = cdr(40, 7);
  {
    ifom::tap::TapWriter writer(file, ifom::tap::TapWriter::Open::append); // made
    for (int i = 0; i < 3; ++i) {
      writer.append("journal", i, guid(3), bytes.data(), bytes.size());
    }
  }
  {
    // what a kill in the middle of the next record leaves: a zero length, then its body
    std::ofstream out(file, std::ios::binary | std::ios::app);
    const std::vector<char> body(300, '\xab');
    out.write(body.data(), static_cast<std::streamsize>(body.size()));
  }
  {
    ifom::tap::TapWriter writer(file, ifom::tap::TapWriter::Open::append);
    EXPECT_EQ(writer.records(), 3U);
    for (int i = 3; i < 5; ++i) {
      const auto small = cdr(4, static_cast<std::uint8_t>(i));
      writer.append("journal", i, guid(3), small.data(), small.size());
    }
    EXPECT_EQ(writer.records(), 5U);
  }
  const auto records = ifom::tap::read(file);
  ASSERT_EQ(records.size(), 5U);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(records[i].source_timestamp_ns, i);
  }
  EXPECT_EQ(records[2].cdr, bytes);
  EXPECT_EQ(records[4].cdr, cdr(4, 4));
  fs::remove(file);
}

TEST(Tap, ARecordCutShortIsAnError) {
  const fs::path file = fresh_tap("tap_cut");
  {
    ifom::tap::TapWriter writer(file);
    const auto bytes = cdr(64, 5);
    writer.append("ifom/vehicle/state", 1, guid(2), bytes.data(), bytes.size());
  }
  fs::resize_file(file, fs::file_size(file) - 20); // into the record's CDR bytes
  EXPECT_THROW(ifom::tap::read(file), ifom::tap::TapError);
  fs::remove(file);
}

} // namespace
