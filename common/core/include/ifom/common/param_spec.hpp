// The parameter specs of the configuration files: one table per file format, each row
// a key with its member, type, unit, bounds, whether it is required, its meaning and
// whether it needs a source. The loaders read and check every value by these tables,
// the cores check hand-built parameters by them at start-up (check_params), and the
// parameter tables of docs/configuration.md are generated from them
// (tools/validate/ifom_param_doc, checked by tests/unit/config/test_param_spec.cpp).
#pragma once

#include "ifom/common/config.hpp"

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ifom::config {

// A closed or open interval a value must lie in.
struct Bounds {
  double lo{-std::numeric_limits<double>::infinity()};
  double hi{std::numeric_limits<double>::infinity()};
  bool lo_open{false};
  bool hi_open{false};
};
inline constexpr Bounds any_finite{};
inline constexpr Bounds positive{0.0, std::numeric_limits<double>::infinity(), true, false};
inline constexpr Bounds non_negative{0.0, std::numeric_limits<double>::infinity(), false, false};
inline constexpr Bounds unit_interval{0.0, 1.0, false, false}; // [0, 1]
inline constexpr Bounds efficiency{0.0, 1.0, true, false};     // (0, 1]

bool inside(double value, const Bounds &bounds);
std::string describe(const Bounds &bounds); // e.g. "must be > 0", "must be in (0, 1]"
std::string number_text(double value);      // shortest faithful decimal text

// A value bounded by another parameter of the same file (read before it).
struct Relation {
  enum class Kind { none, at_least, at_most } kind{Kind::none};
  const char *other_key{""};
};
inline constexpr Relation at_least(const char *key) {
  return {Relation::Kind::at_least, key};
}
inline constexpr Relation at_most(const char *key) {
  return {Relation::Kind::at_most, key};
}

// The process cores that check a parameter again when they start (on values that may be
// built in code, tests included): what they rely on.
struct Core {
  static constexpr unsigned none = 0;
  static constexpr unsigned vobc = 1;
  static constexpr unsigned plant = 2;
  static constexpr unsigned ats = 4;
};

// One parameter of a file format whose values land in Params.
template <typename Params> struct ParamSpec {
  using Member = std::variant<double Params::*, std::optional<double> Params::*, int Params::*>;

  const char *key;   // the YAML key (the member's name)
  Member member;     // where the value goes
  const char *unit;  // "m/s^2", "-" for none
  Bounds bounds;     // for an integer member: [lo, hi], both whole
  bool required;     // false: may be omitted (the member keeps its default)
  Relation relation; // a bound by another parameter, if any
  const char *description;
  unsigned checked_by{Core::none}; // Core bits: the cores that check it again
  bool source_required{true};      // {value, source} (else a bare number)
};

// The tables, in the order the loader reads the keys (a relation's other key first).
const std::vector<ParamSpec<VehicleParams>> &vehicle_spec();
const std::vector<ParamSpec<ControllerParams>> &controller_spec();
const std::vector<ParamSpec<SupervisionParams>> &supervision_spec();
// The `multibody:` block of a vehicle file (read after the vehicle's own keys).
const std::vector<ParamSpec<MultibodyParams>> &multibody_spec();
// A service plan file (data/service/*.yaml): its top-level parameters, each direction's
// (`up`, `down`), each band's per direction (`bands[].up`, `.down`), each station's.
const std::vector<ParamSpec<ServiceParams>> &service_spec();
const std::vector<ParamSpec<ServiceDirection>> &service_direction_spec();
const std::vector<ParamSpec<ServiceBandDirection>> &service_band_spec();
const std::vector<ParamSpec<StationWeights>> &station_weights_spec();
// The scenario's v2v_channel block: its own keys, and a link's (the block's defaults
// and each `links` item's override).
const std::vector<ParamSpec<V2VChannelParams>> &v2v_channel_spec();
const std::vector<ParamSpec<V2VLinkParams>> &v2v_link_spec();

// The values of hand-built (or loaded) parameters that core relies on against their
// spec (their bounds and relations): throws ConfigError(source_file or "<what>
// parameters", "<key>.value", "must be ..., got X") for the first one outside.
void check_params(const VehicleParams &params, unsigned core);
void check_params(const ControllerParams &params, unsigned core);
void check_params(const SupervisionParams &params, unsigned core);
// What the controller's follower_law needs beyond the spec's rows: ploeg_cacc needs
// cacc_kp_per_s2, cacc_kd_per_s and cacc_actuator_lag_s, time_gap_s > 0 and
// cacc_kd_per_s > cacc_kp_per_s2 x cacc_actuator_lag_s; throws ConfigError naming the key.
void check_follower_law(const ControllerParams &params);

// The markdown table of a spec (docs/configuration.md), one row per key.
std::string markdown_table(const std::vector<ParamSpec<VehicleParams>> &spec);
std::string markdown_table(const std::vector<ParamSpec<ControllerParams>> &spec);
std::string markdown_table(const std::vector<ParamSpec<SupervisionParams>> &spec);
std::string markdown_table(const std::vector<ParamSpec<MultibodyParams>> &spec);
std::string markdown_table(const std::vector<ParamSpec<ServiceParams>> &spec);
std::string markdown_table(const std::vector<ParamSpec<ServiceDirection>> &spec);
std::string markdown_table(const std::vector<ParamSpec<ServiceBandDirection>> &spec);
std::string markdown_table(const std::vector<ParamSpec<StationWeights>> &spec);
std::string markdown_table(const std::vector<ParamSpec<V2VChannelParams>> &spec);
std::string markdown_table(const std::vector<ParamSpec<V2VLinkParams>> &spec);

// The generated sections of docs/configuration.md: each begins with the line
// "<!-- generated from the parameter spec: NAME -->" and ends with
// "<!-- end of generated table -->"; NAME is vehicle, multibody, controller, supervision,
// service, service_direction, service_band, station_weights, v2v_channel or v2v_link.
// Returns text with every such section replaced by the table of its spec; throws
// std::runtime_error for an unknown NAME or a section without its end.
std::string with_generated_tables(const std::string &text);

} // namespace ifom::config
