#include "ifom/vobc/v2v_channel.hpp"

#include "ifom/common/seed_mix.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ifom::vobc {

namespace {

// A delay as whole periods; the loader states the rule (check_whole_multiple) [steps].
std::uint32_t delay_steps(const config::V2VLinkParams &p, double period_s) {
  const double periods = p.delay_s / period_s;
  const double whole = std::round(periods);
  constexpr double kTolerance = 1e-9; // the loader's whole-multiple tolerance [-]
  if (!(p.delay_s >= 0.0) || std::abs(periods - whole) > kTolerance * std::max(1.0, periods)) {
    throw std::invalid_argument("V2V channel: delay_s must be a whole number of periods >= 0");
  }
  return static_cast<std::uint32_t>(whole);
}

} // namespace

std::uint64_t v2v_link_stream(std::uint32_t seed, const std::string &sender_id,
                              const std::string &receiver_id) {
  const std::uint64_t link = fnv1a64(sender_id + "->" + receiver_id);
  return splitmix64_finalise(splitmix64_finalise(seed + kGoldenGamma) ^ link);
}

bool v2v_sample_lost(std::uint64_t link_stream, std::uint32_t step, double loss_probability) {
  const std::uint64_t draw =
      splitmix64_finalise(link_stream + (static_cast<std::uint64_t>(step) + 1) * kGoldenGamma);
  return unit_interval_of(draw) < loss_probability;
}

V2VChannel::V2VChannel(const config::V2VChannelParams &params, std::string receiver_id,
                       double period_s)
    : params_(params), receiver_id_(std::move(receiver_id)), period_s_(period_s) {
  if (!(period_s > 0.0)) {
    throw std::invalid_argument("V2V channel: period_s must be > 0");
  }
  (void)delay_steps(params_.link, period_s_); // throws for a broken delay
  for (const auto &o : params_.links) {
    (void)delay_steps(o.params, period_s_);
  }
}

V2VChannel::Link &V2VChannel::link(const std::string &sender_id) {
  const auto found = links_.find(sender_id);
  if (found != links_.end()) {
    return found->second;
  }
  const config::V2VLinkParams &p = params_.link_of(sender_id, receiver_id_);
  Link &made = links_[sender_id];
  made.loss_probability = p.loss_probability;
  made.delay_steps = delay_steps(p, period_s_);
  made.stream = v2v_link_stream(static_cast<std::uint32_t>(params_.seed), sender_id, receiver_id_);
  counts_[sender_id].delay_steps = made.delay_steps;
  return made;
}

std::optional<FrontVehicle> V2VChannel::pass(const std::string &sender_id, std::uint32_t step,
                                             const FrontVehicle &sample) {
  Link &l = link(sender_id);
  V2VLinkCounts &count = counts_[sender_id];
  ++count.arrived;
  l.buffer.emplace_back(step, sample);
  if (step < l.delay_steps) {
    return std::nullopt; // nothing sent d periods ago
  }
  const std::uint32_t due = step - l.delay_steps;
  while (!l.buffer.empty() && l.buffer.front().first < due) {
    l.buffer.pop_front(); // older than due: a gap in the readings (a reader changed)
  }
  if (l.buffer.empty() || l.buffer.front().first != due) {
    return std::nullopt; // the sample of step `due` never arrived here
  }
  const FrontVehicle out = l.buffer.front().second;
  l.buffer.pop_front();
  if (v2v_sample_lost(l.stream, due, l.loss_probability)) {
    ++count.lost;
    return std::nullopt;
  }
  ++count.delivered;
  return out;
}

} // namespace ifom::vobc
