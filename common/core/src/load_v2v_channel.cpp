#include "load_v2v_channel.hpp"

#include "param_reader.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ifom::config::detail {

namespace {

// A delay of 0 or a whole number of periods (the ring buffer's unit): not rounded.
void check_delay(const MapReader &r, double delay_s, const Scenario &s) {
  const double periods = delay_s / s.period_s;
  constexpr double kTolerance = 1e-9; // as the scenario's other whole multiples [-]
  if (std::abs(periods - std::round(periods)) > kTolerance * std::max(1.0, periods)) {
    r.fail("delay_s", "must be a whole number of periods (period_s " + number_text(s.period_s) +
                          " s of " + s.source_file + "), got " + number_text(delay_s) + " s");
  }
}

bool is_vehicle(const Scenario &s, const std::string &id) {
  return std::any_of(s.vehicles.begin(), s.vehicles.end(),
                     [&id](const ScenarioVehicle &v) { return v.id == id; });
}

} // namespace

V2VChannelParams read_v2v_channel(const MapReader &root, const Scenario &s) {
  const MapReader block =
      root.map("v2v_channel", spec_keys(v2v_link_spec(), spec_keys(v2v_channel_spec(), {"links"})));
  V2VChannelParams p;
  read_params(block, v2v_channel_spec(), p);
  read_params(block, v2v_link_spec(), p.link);
  check_delay(block, p.link.delay_s, s);
  for (const auto &r : block.maps("links", spec_keys(v2v_link_spec(), {"from", "to"}), false)) {
    V2VLinkOverride o;
    o.from = r.string("from");
    o.to = r.string("to");
    for (const auto &[key, id] : {std::pair{"from", o.from}, std::pair{"to", o.to}}) {
      if (!is_vehicle(s, id)) {
        r.fail(key, "must be a vehicle id of the scenario, got '" + id + "'");
      }
    }
    if (o.from == o.to) {
      r.fail("to", "a link joins two different vehicles, got '" + o.to + "' twice");
    }
    if (std::any_of(p.links.begin(), p.links.end(), [&o](const V2VLinkOverride &other) {
          return other.from == o.from && other.to == o.to;
        })) {
      r.fail("from", "link " + o.from + "->" + o.to + " is given twice");
    }
    o.params = p.link; // what the link does not say it takes from the block
    read_params(r, v2v_link_spec(), o.params);
    check_delay(r, o.params.delay_s, s);
    p.links.push_back(o);
  }
  return p;
}

} // namespace ifom::config::detail
