// A link that delays and loses frames, in user space, for kernels without netem
// (tests/system/test_hosts.cpp, tools/bench/hosts_cost.sh): forwards every Ethernet
// frame that arrives on one device to the other and back (AF_PACKET, promiscuous),
// each one `delay_ms` later, losing each with probability `loss` (a seeded generator,
// independent per frame); frames of one direction keep their order. The two devices
// are the ends of two veth pairs in a namespace of their own, without addresses.
// IPv4 UDP checksums are cleared (see clear_udp_checksum). On SIGTERM or SIGINT it prints how many
// frames it forwarded and lost, and ends.
//
// usage: lossy_link DEVICE_A DEVICE_B DELAY_MS LOSS SEED
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include <arpa/inet.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace {

volatile std::sig_atomic_t stop = 0;

using Clock = std::chrono::steady_clock;

struct Frame {
  Clock::time_point due;
  std::vector<unsigned char> bytes;
};

// A packet socket on `device` that sees every frame arriving there, not its own.
int open_device(const char *device) {
  const int fd = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
  const unsigned index = ::if_nametoindex(device);
  if (fd < 0 || index == 0) {
    std::perror(device);
    std::exit(2);
  }
  sockaddr_ll address{};
  address.sll_family = AF_PACKET;
  address.sll_protocol = htons(ETH_P_ALL);
  address.sll_ifindex = static_cast<int>(index);
  packet_mreq promiscuous{};
  promiscuous.mr_ifindex = static_cast<int>(index);
  promiscuous.mr_type = PACKET_MR_PROMISC;
  const int one = 1;
  if (::bind(fd, reinterpret_cast<sockaddr *>(&address), sizeof address) != 0 ||
      ::setsockopt(fd, SOL_PACKET, PACKET_ADD_MEMBERSHIP, &promiscuous, sizeof promiscuous) != 0 ||
      ::setsockopt(fd, SOL_PACKET, PACKET_IGNORE_OUTGOING, &one, sizeof one) != 0) {
    std::perror(device);
    std::exit(2);
  }
  return fd;
}

// A veth hands a packet socket UDP datagrams whose checksum the sender left to the
// device (checksum offload); forwarded as they are, the receiver would drop them. An
// IPv4 UDP checksum of 0 means "none" (RFC 768): every first fragment gets it.
void clear_udp_checksum(std::vector<unsigned char> &frame) {
  constexpr std::size_t kEthernet = 14;
  if (frame.size() < kEthernet + 20 || frame[12] != 0x08 || frame[13] != 0x00 ||
      frame[kEthernet + 9] != 17 || ((frame[kEthernet + 6] & 0x1f) | frame[kEthernet + 7]) != 0) {
    return; // not IPv4, not UDP, or not the datagram's first fragment
  }
  const std::size_t udp = kEthernet + 4 * static_cast<std::size_t>(frame[kEthernet] & 0x0f);
  if (frame.size() >= udp + 8) {
    frame[udp + 6] = 0;
    frame[udp + 7] = 0;
  }
}

} // namespace

int main(int argc, char **argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: lossy_link DEVICE_A DEVICE_B DELAY_MS LOSS SEED\n");
    return 2;
  }
  const auto delay = std::chrono::microseconds(static_cast<long>(std::atof(argv[3]) * 1000.0));
  std::bernoulli_distribution lost(std::atof(argv[4]));
  std::mt19937 random(static_cast<unsigned>(std::atol(argv[5])));
  std::signal(SIGTERM, [](int) { stop = 1; });
  std::signal(SIGINT, [](int) { stop = 1; });
  const int fds[2] = {open_device(argv[1]), open_device(argv[2])};
  std::deque<Frame> queues[2]; // queues[i]: frames that arrived on fds[i], for the other
  long forwarded = 0;
  long dropped = 0;
  std::vector<unsigned char> buffer(65536);
  while (stop == 0) {
    int timeout_ms = 100;
    const auto now = Clock::now();
    for (const auto &queue : queues) {
      if (!queue.empty()) {
        const auto wait = std::chrono::ceil<std::chrono::milliseconds>(queue.front().due - now);
        timeout_ms = std::min(timeout_ms, std::max(0, static_cast<int>(wait.count())));
      }
    }
    pollfd polled[2] = {{fds[0], POLLIN, 0}, {fds[1], POLLIN, 0}};
    ::poll(polled, 2, timeout_ms);
    for (int i = 0; i < 2; ++i) {
      if ((polled[i].revents & POLLIN) == 0) {
        continue;
      }
      const ssize_t size = ::recv(fds[i], buffer.data(), buffer.size(), MSG_DONTWAIT);
      if (size <= 0) {
        continue;
      }
      if (lost(random)) {
        ++dropped;
        continue;
      }
      queues[i].push_back({Clock::now() + delay, {buffer.begin(), buffer.begin() + size}});
      clear_udp_checksum(queues[i].back().bytes);
    }
    for (int i = 0; i < 2; ++i) {
      while (!queues[i].empty() && queues[i].front().due <= Clock::now()) {
        const auto &frame = queues[i].front().bytes;
        if (::send(fds[1 - i], frame.data(), frame.size(), 0) ==
            static_cast<ssize_t>(frame.size())) {
          ++forwarded;
        }
        queues[i].pop_front();
      }
    }
  }
  std::printf("forwarded %ld frames, lost %ld\n", forwarded, dropped);
  return 0;
}
