// A wayside node's journal of its cycles' inputs (oc/README.md and ats/README.md,
// "Restart"): after a cycle's outputs are published the node appends what it took in, as
// one record; started again with --resume it reads the records in order and computes
// those cycles again without output, and so has the state it had when it died. The file
// is a tap file (ifom/common/tap.hpp): a record is whole or absent after a kill.
#pragma once

#include "ifom/common/tap.hpp"
#include "ifom/dds/cdr.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ifom::dds {

class JournalError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// The inputs of one cycle: numbers and lists of samples (each as its CDR), read back in
// the order they were put.
class CycleRecord {
public:
  CycleRecord() = default;
  CycleRecord(std::vector<std::uint8_t> bytes, std::string file)
      : bytes_(std::move(bytes)), file_(std::move(file)) {}

  void put_u32(std::uint32_t value);
  std::uint32_t take_u32();

  template <class PubSub> void put(std::vector<typename PubSub::type> &samples) {
    PubSub type;
    put_u32(static_cast<std::uint32_t>(samples.size()));
    for (auto &sample : samples) {
      const auto cdr = to_cdr(type, sample);
      if (!cdr) {
        throw JournalError("a journal cannot serialize a sample");
      }
      put_u32(static_cast<std::uint32_t>(cdr->size()));
      bytes_.insert(bytes_.end(), cdr->begin(), cdr->end());
    }
  }
  template <class PubSub> std::vector<typename PubSub::type> take() {
    PubSub type;
    std::vector<typename PubSub::type> samples(take_u32());
    for (auto &sample : samples) {
      if (!from_cdr(type, take_bytes(take_u32()), sample)) {
        throw JournalError(file_ + ": a sample of a cycle's record does not deserialize");
      }
    }
    return samples;
  }

  const std::vector<std::uint8_t> &bytes() const { return bytes_; }

private:
  std::vector<std::uint8_t> take_bytes(std::uint32_t length);
  std::vector<std::uint8_t> bytes_;
  std::size_t at_{0};
  std::string file_; // where it was read from, for errors
};

class Journal {
public:
  // Creates `file` (an existing one is refused), or with `resume` appends to it.
  // Throws JournalError.
  Journal(const std::filesystem::path &file, bool resume);

  // Appends the record of the cycle at `step`. Throws JournalError (a full disk).
  void append(std::uint32_t step, const CycleRecord &record);

  // Calls on_cycle(step, record) for every cycle of `file` in order; they must be those
  // of the grid 0, grid_steps, 2 grid_steps, ... Returns the step of the cycle after the
  // last. Throws JournalError for a file that is not such a journal.
  static std::uint32_t
  replay(const std::filesystem::path &file, std::uint32_t grid_steps,
         const std::function<void(std::uint32_t step, CycleRecord &record)> &on_cycle);

private:
  tap::TapWriter writer_;
};

} // namespace ifom::dds
