#include "ifom/common/tap.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ifom::tap {

namespace {

constexpr char kMagic[8] = {'I', 'F', 'O', 'M', 'T', 'A', 'P', '1'};
constexpr std::size_t kFirstChunk = std::size_t{4} << 20; // [bytes]
constexpr std::size_t kLargestChunk = std::size_t{64} << 20;

std::size_t aligned(std::size_t bytes) {
  return (bytes + 3) & ~std::size_t{3};
}

std::string system_error(const std::string &what, const std::filesystem::path &file) {
  return what + " " + file.string() + ": " + std::strerror(errno);
}

// A file read through a read-only mapping, unmapped when it goes.
struct ReadMapping {
  ReadMapping(int fd, std::size_t length) : size(length) {
    void *map = length > 0 ? ::mmap(nullptr, length, PROT_READ, MAP_PRIVATE, fd, 0) : MAP_FAILED;
    bytes = map == MAP_FAILED ? nullptr : static_cast<const std::uint8_t *>(map);
  }
  ~ReadMapping() {
    if (bytes != nullptr) {
      ::munmap(const_cast<std::uint8_t *>(bytes), size);
    }
  }
  ReadMapping(const ReadMapping &) = delete;
  ReadMapping &operator=(const ReadMapping &) = delete;
  const std::uint8_t *bytes{nullptr};
  std::size_t size;
};

template <class T> void put(std::uint8_t *&at, const T &value) {
  std::memcpy(at, &value, sizeof value);
  at += sizeof value;
}

template <class T> T get(const std::uint8_t *bytes, std::size_t &at) {
  T value;
  std::memcpy(&value, bytes + at, sizeof value);
  at += sizeof value;
  return value;
}

// Calls `on_record` with every complete record of the tap file `bytes` (`size` bytes,
// read from `file`); returns the offset behind the last one. Throws TapError.
std::size_t scan(const std::uint8_t *bytes, std::size_t size, const std::filesystem::path &file,
                 const std::function<void(const Record &)> &on_record) {
  if (size < sizeof kMagic || bytes == nullptr || std::memcmp(bytes, kMagic, sizeof kMagic) != 0) {
    throw TapError(file.string() + " is no tap file");
  }
  const auto beyond = [&](std::size_t at, std::size_t length) {
    if (at + length > size) {
      throw TapError(file.string() + ": a record runs beyond the end of the file");
    }
  };
  Record record;
  std::size_t at = sizeof kMagic;
  while (at + sizeof(std::uint32_t) <= size) {
    const std::size_t start = at;
    const auto body = get<std::uint32_t>(bytes, at);
    if (body == 0) {
      return start;
    }
    beyond(at, body);
    const auto topic_length = get<std::uint16_t>(bytes, at);
    beyond(at, topic_length);
    record.topic.assign(reinterpret_cast<const char *>(bytes + at), topic_length);
    at += topic_length;
    beyond(at,
           sizeof record.source_timestamp_ns + record.writer_guid.size() + sizeof(std::uint32_t));
    record.source_timestamp_ns = get<std::int64_t>(bytes, at);
    std::memcpy(record.writer_guid.data(), bytes + at, record.writer_guid.size());
    at += record.writer_guid.size();
    const auto cdr_length = get<std::uint32_t>(bytes, at);
    if (at + cdr_length != start + sizeof(std::uint32_t) + body) {
      throw TapError(file.string() + ": a record's lengths disagree");
    }
    record.cdr.assign(bytes + at, bytes + at + cdr_length);
    on_record(record);
    at = start + aligned(sizeof(std::uint32_t) + body);
  }
  return std::min(at, size);
}

} // namespace

TapWriter::TapWriter(const std::filesystem::path &file, Open open) : file_(file) {
  if (open == Open::append && std::filesystem::exists(file)) {
    fd_ = ::open(file.c_str(), O_RDWR | O_CLOEXEC);
    if (fd_ < 0) {
      throw TapError(system_error("cannot open the tap file", file));
    }
    struct stat status {};
    const std::size_t size =
        ::fstat(fd_, &status) == 0 ? static_cast<std::size_t>(status.st_size) : 0;
    {
      const ReadMapping mapping(fd_, size);
      used_ = scan(mapping.bytes, size, file, [this](const Record &) { ++records_; });
    }
    reserve(sizeof(std::uint32_t));
    std::memset(map_ + used_, 0, mapped_ - used_); // a record cut short goes
    return;
  }
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw TapError(system_error("cannot create the tap file", file));
  }
  reserve(kFirstChunk);
  std::memcpy(map_, kMagic, sizeof kMagic);
  used_ = sizeof kMagic;
}

TapWriter::~TapWriter() {
  close();
}

void TapWriter::reserve(std::size_t bytes) {
  if (used_ + bytes <= mapped_) {
    return;
  }
  std::size_t size = mapped_ == 0 ? kFirstChunk : mapped_;
  while (used_ + bytes > size) {
    size += std::min(size, kLargestChunk);
  }
  if (::ftruncate(fd_, static_cast<off_t>(size)) != 0) {
    throw TapError(system_error("cannot grow the tap file", file_));
  }
  void *map = map_ == nullptr ? ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, 0)
                              : ::mremap(map_, mapped_, size, MREMAP_MAYMOVE);
  if (map == MAP_FAILED) {
    throw TapError(system_error("cannot map the tap file", file_));
  }
  map_ = static_cast<std::uint8_t *>(map);
  mapped_ = size;
}

void TapWriter::append(std::string_view topic, std::int64_t source_timestamp_ns,
                       const Guid &writer_guid, const std::uint8_t *cdr, std::size_t cdr_length) {
  const std::size_t body = sizeof(std::uint16_t) + topic.size() + sizeof source_timestamp_ns +
                           writer_guid.size() + sizeof(std::uint32_t) + cdr_length;
  const std::size_t record = aligned(sizeof(std::uint32_t) + body);
  std::lock_guard lock(mutex_);
  if (fd_ < 0) {
    return; // closed
  }
  reserve(record + sizeof(std::uint32_t)); // and room for the zero length behind it
  std::uint8_t *at = map_ + used_ + sizeof(std::uint32_t);
  put(at, static_cast<std::uint16_t>(topic.size()));
  std::memcpy(at, topic.data(), topic.size());
  at += topic.size();
  put(at, source_timestamp_ns);
  std::memcpy(at, writer_guid.data(), writer_guid.size());
  at += writer_guid.size();
  put(at, static_cast<std::uint32_t>(cdr_length));
  std::memcpy(at, cdr, cdr_length);
  // the length last: a record is complete once its length is there
  __atomic_store_n(reinterpret_cast<std::uint32_t *>(map_ + used_),
                   static_cast<std::uint32_t>(body), __ATOMIC_RELEASE);
  used_ += record;
  ++records_;
}

void TapWriter::close() {
  std::lock_guard lock(mutex_);
  if (fd_ < 0) {
    return;
  }
  ::munmap(map_, mapped_);
  map_ = nullptr;
  // keep a zero length behind the last record (the reader's end mark)
  const std::size_t size = std::min(mapped_, used_ + sizeof(std::uint32_t));
  if (::ftruncate(fd_, static_cast<off_t>(size)) != 0) {
    // the file keeps its zero tail: still readable
  }
  ::close(fd_);
  fd_ = -1;
}

std::uint64_t TapWriter::records() const {
  std::lock_guard lock(mutex_);
  return records_;
}

std::uint64_t for_each(const std::filesystem::path &file,
                       const std::function<void(const Record &)> &on_record) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw TapError(system_error("cannot open the tap file", file));
  }
  struct stat status {};
  const std::size_t size = ::fstat(fd, &status) == 0 ? static_cast<std::size_t>(status.st_size) : 0;
  const ReadMapping mapping(fd, size);
  ::close(fd);
  std::uint64_t count = 0;
  scan(mapping.bytes, size, file, [&](const Record &record) {
    on_record(record);
    ++count;
  });
  return count;
}

std::vector<Record> read(const std::filesystem::path &file) {
  std::vector<Record> records;
  for_each(file, [&records](const Record &record) { records.push_back(record); });
  return records;
}

} // namespace ifom::tap
