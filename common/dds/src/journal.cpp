#include "ifom/dds/journal.hpp"

#include <cstring>

namespace ifom::dds {
namespace {

constexpr const char *kCycleTopic = "cycle"; // the tap record's topic of every cycle

tap::TapWriter open_journal(const std::filesystem::path &file, bool resume) {
  try {
    return tap::TapWriter(file,
                          resume ? tap::TapWriter::Open::append : tap::TapWriter::Open::create);
  } catch (const tap::TapError &failure) {
    throw JournalError(std::string("the journal: ") + failure.what());
  }
}

} // namespace

void CycleRecord::put_u32(std::uint32_t value) {
  const auto *at = reinterpret_cast<const std::uint8_t *>(&value);
  bytes_.insert(bytes_.end(), at, at + sizeof value);
}

std::uint32_t CycleRecord::take_u32() {
  const auto bytes = take_bytes(sizeof(std::uint32_t));
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data(), sizeof value);
  return value;
}

std::vector<std::uint8_t> CycleRecord::take_bytes(std::uint32_t length) {
  if (at_ + length > bytes_.size()) {
    throw JournalError(file_ + ": a cycle's record is cut short");
  }
  const auto from = bytes_.begin() + static_cast<std::ptrdiff_t>(at_);
  at_ += length;
  return {from, from + length};
}

Journal::Journal(const std::filesystem::path &file, bool resume)
    : writer_(open_journal(file, resume)) {}

void Journal::append(std::uint32_t step, const CycleRecord &record) {
  try {
    writer_.append(kCycleTopic, step, tap::Guid{}, record.bytes().data(), record.bytes().size());
  } catch (const tap::TapError &failure) {
    throw JournalError(std::string("the journal: ") + failure.what());
  }
}

std::uint32_t
Journal::replay(const std::filesystem::path &file, std::uint32_t grid_steps,
                const std::function<void(std::uint32_t step, CycleRecord &record)> &on_cycle) {
  std::uint32_t next = 0;
  try {
    tap::for_each(file, [&](const tap::Record &record) {
      if (record.topic != kCycleTopic || record.source_timestamp_ns != next) {
        throw JournalError(file.string() + ": not the journal of this run (a record of " +
                           record.topic + " at step " + std::to_string(record.source_timestamp_ns) +
                           ", expected step " + std::to_string(next) + ")");
      }
      CycleRecord cycle(record.cdr, file.string());
      on_cycle(next, cycle);
      next += grid_steps;
    });
  } catch (const tap::TapError &failure) {
    throw JournalError(std::string("the journal: ") + failure.what());
  }
  return next;
}

} // namespace ifom::dds
