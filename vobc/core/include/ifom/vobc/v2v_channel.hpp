// The V2V channel between a sender's VOBC and this receiving VOBC (scenario key
// v2v_channel, docs/configuration.md; docs/v2v_channel.md). The lock-step still
// delivers every V2V sample over DDS (a missing sample is a fault of the lock-step);
// this core decides, inside the receiver, what the radio would have let through:
//   loss   the sample sent at step j on link sender->receiver is lost when
//          u(seed, link, j) < loss_probability, u a deterministic uniform draw in [0, 1)
//          (splitmix64 over the seed, FNV-1a of "sender->receiver" and j: the same
//          scenario loses the same samples run after run, links independent);
//   delay  d = delay_s / period_s whole periods: at step k the receiver sees the
//          sample of step k - 1 - d instead of k - 1 (a ring buffer per link).
// A lost sample is simply not seen: the receiver keeps the last one it saw, ageing
// (the follower carries it forward and, after v2v_timeout_s, protects itself on its
// radar: follower.hpp). Without v2v_channel the node uses no channel at all.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/vobc/follower.hpp"

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace ifom::vobc {

// The random stream of the link sender -> receiver under `seed` (the draw of the header
// comment, its part that does not depend on the step): computed once per link.
std::uint64_t v2v_link_stream(std::uint32_t seed, const std::string &sender_id,
                              const std::string &receiver_id);
// Whether the sample broadcast at `step` on the link of `link_stream` is lost
// (probability 0 never, 1 always).
bool v2v_sample_lost(std::uint64_t link_stream, std::uint32_t step, double loss_probability);

// What the channel did on one link.
struct V2VLinkCounts {
  std::uint64_t arrived{};   // samples the lock-step brought [-]
  std::uint64_t lost{};      // of those due, lost [-]
  std::uint64_t delivered{}; // due and not lost [-]
  std::uint32_t delay_steps{};
};

class V2VChannel {
public:
  // Throws std::invalid_argument if a link's delay is not a whole number of periods
  // (the loader checks the scenario's; this guards hand-built parameters).
  V2VChannel(const config::V2VChannelParams &params, std::string receiver_id, double period_s);

  // The lock-step's sample of `step` from sender_id arrives: returns the sample the
  // receiver sees now (of step - delay), or none (lost, or nothing due yet).
  std::optional<FrontVehicle> pass(const std::string &sender_id, std::uint32_t step,
                                   const FrontVehicle &sample);

  // Per sender, in name order.
  const std::map<std::string, V2VLinkCounts> &counts() const { return counts_; }

private:
  struct Link {
    double loss_probability{};
    std::uint32_t delay_steps{};
    std::uint64_t stream{};                                    // v2v_link_stream of this link
    std::deque<std::pair<std::uint32_t, FrontVehicle>> buffer; // (step, sample), oldest first
  };
  Link &link(const std::string &sender_id);

  config::V2VChannelParams params_;
  std::string receiver_id_;
  double period_s_;
  std::map<std::string, Link> links_;
  std::map<std::string, V2VLinkCounts> counts_;
};

} // namespace ifom::vobc
