// A DDS domain id reserved for this process: an exclusive lock on
// $TMPDIR/ifom-domains/<id>.lock, the same scheme launch_scripts/run_scenario.sh uses,
// so that parallel runs and tests on one machine never share a domain.
#pragma once

#include <optional>

namespace ifom::dds {

class DomainLock {
public:
  // The first free id in [first, last]; throws std::runtime_error when none is free.
  // The domain's shared-memory ports that an earlier owner left and no process maps are
  // removed first (remove_shared_memory_ports).
  static DomainLock acquire(int first = 10, int last = 209);
  DomainLock(DomainLock &&other) noexcept;
  DomainLock &operator=(DomainLock &&) = delete;
  DomainLock(const DomainLock &) = delete;
  ~DomainLock();

  int id() const { return id_; }
  // Releases the lock now (e.g. to hand the id to a launcher started next); the
  // domain's shared-memory ports are left as they are.
  void release();
  // Keeps the id but shares it with the launchers of one run's parts (run_scenario.sh
  // --only takes a shared lock); a whole run still cannot take it.
  void share();

private:
  DomainLock(int id, int fd) : id_(id), fd_(fd) {}
  int id_;
  int fd_;
  bool shared_{false};
};

// Fast DDS 2.9 leaves a domain's shared-memory ports (/dev/shm/fastrtps_port<P> and
// /dev/shm/sem.fastrtps_port<P>_mutex) after its last participant, and `fastdds shm
// clean` removes only segments with a lock file. Removes those of `domain_id` (ports
// 7400 + 250 x domain + 0..249, the RTPS port mapping), except those a process still
// maps (/proc/<pid>/maps: a live participant's). DomainLock::acquire and the destructor
// of an exclusive DomainLock do. Returns how many files it removed.
int remove_shared_memory_ports(int domain_id);

} // namespace ifom::dds
