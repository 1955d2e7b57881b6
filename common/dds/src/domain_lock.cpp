#include "ifom/dds/domain_lock.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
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
      remove_shared_memory_ports(id); // what an earlier owner left
      return DomainLock(id, fd);
    }
    ::close(fd);
  }
  throw std::runtime_error("no free DDS domain id in " + std::to_string(first) + ".." +
                           std::to_string(last));
}

DomainLock::DomainLock(DomainLock &&other) noexcept
    : id_(other.id_), fd_(other.fd_), shared_(other.shared_) {
  other.fd_ = -1;
}

DomainLock::~DomainLock() {
  if (fd_ >= 0 && !shared_) { // the domain was this process's alone: its ports are done
    remove_shared_memory_ports(id_);
  }
  release();
}

namespace {

// The /dev/shm files some process maps now (/proc/<pid>/maps).
std::set<std::string> mapped_shm_files() {
  std::set<std::string> files;
  std::error_code error;
  for (const auto &entry : std::filesystem::directory_iterator("/proc", error)) {
    const std::string pid = entry.path().filename().string();
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    std::ifstream maps(entry.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      if (const auto at = line.find("/dev/shm/"); at != std::string::npos) {
        files.insert(line.substr(at));
      }
    }
  }
  return files;
}

} // namespace

int remove_shared_memory_ports(int domain_id) {
  constexpr int kPortBase = 7400;                          // RTPS PB
  constexpr int kDomainPortGain = 250;                     // RTPS DG
  const std::set<std::string> mapped = mapped_shm_files(); // in use: kept
  int removed = 0;
  for (int port = kPortBase + kDomainPortGain * domain_id;
       port < kPortBase + kDomainPortGain * (domain_id + 1); ++port) {
    const std::string name = "/dev/shm/fastrtps_port" + std::to_string(port);
    for (const std::string &file :
         {name, "/dev/shm/sem.fastrtps_port" + std::to_string(port) + "_mutex"}) {
      std::error_code error;
      removed += mapped.count(file) == 0 && std::filesystem::remove(file, error) ? 1 : 0;
    }
  }
  return removed;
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
  shared_ = true; // the launchers of the run's parts use the domain after this process
}

} // namespace ifom::dds
