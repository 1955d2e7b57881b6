// The write-side tap of a recording (tools/record/README.md, "Taps"): a node started
// with --tap DIR appends every lock-step sample it writes, as the CDR bytes it sends,
// to a file of its own participant; ifom_record merges the files into the recording
// after the run. One file format, written and read here; no DDS.
//
// File: the 8 bytes "IFOMTAP1", then records, each at a 4-byte boundary:
//   u32 body length [bytes] (0: no more records), then the body:
//   u16 topic length, topic, i64 source timestamp [ns since 1970],
//   16 bytes writer GUID (prefix 12, entity id 4), u32 CDR length, CDR bytes.
// The file is a shared memory mapping that grows in chunks; a record's length is stored
// after its body, so a process killed at any point (SIGKILL) leaves every record it
// completed readable and no torn one: the kernel keeps the mapped pages.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ifom::tap {

class TapError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

using Guid = std::array<std::uint8_t, 16>;

struct Record {
  std::string topic;
  std::int64_t source_timestamp_ns{0}; // [ns since 1970]
  Guid writer_guid{};
  std::vector<std::uint8_t> cdr; // encapsulation header included
};

// Appends records to one tap file. Thread-safe (a participant's writers may be used
// from more than one thread).
class TapWriter {
public:
  // create: makes `file` (an existing file is refused). append: opens an existing
  // `file` (or makes it) and appends behind its last complete record; what follows that
  // record (one cut short by a kill) is cleared. Throws TapError.
  enum class Open { create, append };
  explicit TapWriter(const std::filesystem::path &file, Open open = Open::create);
  ~TapWriter();
  TapWriter(const TapWriter &) = delete;
  TapWriter &operator=(const TapWriter &) = delete;

  // Throws TapError when the file cannot grow (a full disk).
  void append(std::string_view topic, std::int64_t source_timestamp_ns, const Guid &writer_guid,
              const std::uint8_t *cdr, std::size_t cdr_length);
  // Cuts the file to what was written and unmaps it; nothing is appended afterwards.
  void close();
  std::uint64_t records() const;

private:
  void reserve(std::size_t bytes); // with mutex_ held
  mutable std::mutex mutex_;
  std::filesystem::path file_;
  int fd_{-1};
  std::uint8_t *map_{nullptr};
  std::size_t mapped_{0}; // [bytes]
  std::size_t used_{0};   // [bytes]
  std::uint64_t records_{0};
};

// Calls `on_record` with every complete record of a tap file, in the order written,
// reading the file through a read-only mapping (a tap of hours is gigabytes: nothing
// but the current record is copied). Returns the number of records. Throws TapError for
// a file that is no tap file or whose record lies beyond its end.
std::uint64_t for_each(const std::filesystem::path &file,
                       const std::function<void(const Record &)> &on_record);
// Every complete record of a (small) tap file, in the order written; as for_each.
std::vector<Record> read(const std::filesystem::path &file);

} // namespace ifom::tap
