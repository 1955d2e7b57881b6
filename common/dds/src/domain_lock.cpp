#include "ifom/dds/domain_lock.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace ifom::dds {

DomainLock DomainLock::acquire(int first, int last) {
  const char *tmp = std::getenv("TMPDIR");
  const std::filesystem::path dir =
      std::filesystem::path(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") / "ifom-domains";
  std::filesystem::create_directories(dir);
  const int span = last - first + 1;
  const int start = static_cast<int>(getpid()) % span; // spread parallel tests
  for (int offset = 0; offset < span; ++offset) {
    const int id = first + (start + offset) % span;
    const std::string file = (dir / (std::to_string(id) + ".lock")).string();
    const int fd = ::open(file.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
    if (fd < 0) {
      continue;
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      return DomainLock(id, fd);
    }
    ::close(fd);
  }
  throw std::runtime_error("no free DDS domain id in " + std::to_string(first) + ".." +
                           std::to_string(last));
}

DomainLock::DomainLock(DomainLock &&other) noexcept : id_(other.id_), fd_(other.fd_) {
  other.fd_ = -1;
}

DomainLock::~DomainLock() {
  release();
}

void DomainLock::release() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

void DomainLock::share() {
  // flock converts the exclusive lock in place; a non-blocking request of another
  // process between its two steps fails as before (it sees the id as taken)
  if (fd_ < 0 || ::flock(fd_, LOCK_SH | LOCK_NB) != 0) {
    throw std::runtime_error("cannot share the lock of DDS domain " + std::to_string(id_));
  }
}

} // namespace ifom::dds
