// JSON documents on nlohmann/json, written with numbers of fixed decimals and a layout
// chosen by the caller, so that a document is byte-reproducible and easy to diff.
//
// nlohmann writes a double in the shortest form that reads back the same value
// ("0.01" for 0.010), and either everything on one line or one member per line. The
// report promises a fixed number of decimals per quantity and keeps small objects on
// one line, so a document here is an ordinary nlohmann::ordered_json whose fixed
// numbers are made by fixed() and which is written by dump() below (nlohmann's own
// dump() would write a fixed number as a binary value).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace ifom::json {

using Json = nlohmann::ordered_json;

// The subtype of the binary values that hold the text of a fixed number.
constexpr std::uint64_t kFixedNumberSubtype = 0xF1;

// `value` with exactly `decimals` decimals (printf "%.*f"); never "-0.000".
std::string fixed_text(double value, int decimals);
// A number written as fixed_text(value, decimals); null for none.
Json fixed(double value, int decimals);
Json fixed(const std::optional<double> &value, int decimals);

// Whether a container is written on one line: {"a": 1, "b": [2, 3]} rather than one
// member per line. `key` is the container's key in its parent object ("" in an array
// or at the top), `depth` 0 at the top. Everything inside a one-line container is on
// that line.
using OneLine = std::function<bool(const std::string &key, const Json &value, int depth)>;

// True for an object or array whose members are all scalars (no object, no array).
bool is_leaf(const Json &value);

// The document as text: containers on one line where `one_line` says so, otherwise one
// member per line indented by two spaces per level; ", " and ": " as separators; strings
// escaped by nlohmann (invalid UTF-8 replaced by U+FFFD); no newline at the end.
std::string dump(const Json &value, const OneLine &one_line);
// Everything on one line.
std::string dump_one_line(const Json &value);

} // namespace ifom::json
