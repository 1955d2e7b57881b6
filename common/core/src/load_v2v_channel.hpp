// The scenario's V2V channel block (key v2v_channel; private to ifom_core).
#pragma once

#include "ifom/common/config.hpp"
#include "yaml_reader.hpp"

namespace ifom::config::detail {

// Reads root's v2v_channel block by v2v_channel_spec() and v2v_link_spec(): the links'
// overrides name two different vehicles of s, each link once; every delay is a whole
// number of s.period_s.
V2VChannelParams read_v2v_channel(const MapReader &root, const Scenario &s);

} // namespace ifom::config::detail
