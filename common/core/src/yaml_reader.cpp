#include "yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace ifom::config {

namespace {
std::string compose(const std::string &file, const std::string &field, const std::string &message) {
  return field.empty() ? file + ": " + message : file + ": " + field + ": " + message;
}
} // namespace

ConfigError::ConfigError(std::string file, std::string field, const std::string &message)
    : std::runtime_error(compose(file, field, message)), file_(std::move(file)),
      field_(std::move(field)) {}

bool inside(double value, const Bounds &b) {
  const bool above = b.lo_open ? value > b.lo : value >= b.lo;
  const bool below = b.hi_open ? value < b.hi : value <= b.hi;
  return std::isfinite(value) && above && below;
}

std::string number_text(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

std::string describe(const Bounds &b) {
  const bool lo_inf = std::isinf(b.lo);
  const bool hi_inf = std::isinf(b.hi);
  if (lo_inf && hi_inf) {
    return "must be a finite number";
  }
  if (hi_inf) {
    return std::string("must be ") + (b.lo_open ? "> " : ">= ") + number_text(b.lo);
  }
  if (lo_inf) {
    return std::string("must be ") + (b.hi_open ? "< " : "<= ") + number_text(b.hi);
  }
  return std::string("must be in ") + (b.lo_open ? "(" : "[") + number_text(b.lo) + ", " +
         number_text(b.hi) + (b.hi_open ? ")" : "]");
}

} // namespace ifom::config

namespace ifom::config::detail {

namespace {

std::string type_name(const YAML::Node &node) {
  switch (node.Type()) {
  case YAML::NodeType::Null:
    return "nothing (null)";
  case YAML::NodeType::Scalar:
    return "the scalar '" + node.Scalar() + "'";
  case YAML::NodeType::Sequence:
    return "a sequence";
  case YAML::NodeType::Map:
    return "a map";
  case YAML::NodeType::Undefined:
    break;
  }
  return "nothing";
}

// Levenshtein distance, for "did you mean" hints on unknown keys.
std::size_t edit_distance(const std::string &a, const std::string &b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string suggestion(const std::string &key, const std::vector<std::string> &allowed) {
  std::string best;
  std::size_t best_distance = 4; // hint only for close matches
  for (const auto &candidate : allowed) {
    std::size_t d = edit_distance(key, candidate);
    if (candidate.rfind(key, 0) == 0 || key.rfind(candidate, 0) == 0) {
      d = std::min<std::size_t>(d, 1); // a prefix: "radius" for "radius_m"
    }
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best.empty() ? std::string{} : " (did you mean '" + best + "'?)";
}

std::string join(const std::vector<std::string> &words) {
  std::string out;
  for (const auto &w : words) {
    out += (out.empty() ? "" : ", ") + w;
  }
  return out;
}

} // namespace

std::string display(const std::filesystem::path &file) {
  return file.lexically_normal().string();
}

YAML::Node parse_file(const std::filesystem::path &file) {
  const std::string name = display(file);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw ConfigError(name, "", "cannot open file (missing or not a regular file)");
  }
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::ParserException &e) {
    std::ostringstream msg;
    msg << "malformed YAML at line " << e.mark.line + 1 << ", column " << e.mark.column + 1 << ": "
        << e.msg;
    throw ConfigError(name, "", msg.str());
  } catch (const YAML::Exception &e) {
    throw ConfigError(name, "", std::string("cannot read YAML: ") + e.what());
  }
}

MapReader::MapReader(const YAML::Node &node, std::string file, std::string path,
                     std::vector<std::string> allowed)
    : node_(node), file_(std::move(file)), path_(std::move(path)), allowed_(std::move(allowed)) {
  if (!node_.IsMap()) {
    throw ConfigError(file_, path_, "expected a map, got " + type_name(node_));
  }
  std::set<std::string> seen;
  for (const auto &entry : node_) {
    if (!entry.first.IsScalar()) {
      throw ConfigError(file_, path_, "map keys must be plain words");
    }
    const std::string key = entry.first.Scalar();
    if (!seen.insert(key).second) {
      throw ConfigError(file_, field(key), "duplicate field");
    }
    if (std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end()) {
      const std::string hint = suggestion(key, allowed_);
      throw ConfigError(file_, field(key),
                        "unknown field" + (hint.empty() ? "; allowed: " + join(allowed_) : hint));
    }
  }
}

std::string MapReader::field(const std::string &key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void MapReader::fail(const std::string &key, const std::string &message) const {
  throw ConfigError(file_, key.empty() ? path_ : field(key), message);
}

void MapReader::check_allowed(const std::string &key) const {
  if (std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end()) {
    throw std::logic_error("config reader: field '" + field(key) +
                           "' read but not declared as allowed");
  }
}

bool MapReader::has(const std::string &key) const {
  check_allowed(key);
  const YAML::Node &n = node_;
  return static_cast<bool>(n[key]);
}

YAML::Node MapReader::get(const std::string &key) const {
  check_allowed(key);
  const YAML::Node &n = node_;
  YAML::Node value = n[key];
  if (!value) {
    fail(key, "missing field");
  }
  if (value.IsNull()) {
    fail(key, "field has no value");
  }
  return value;
}

double MapReader::number(const std::string &key, const Bounds &bounds) const {
  const YAML::Node value = get(key);
  double out{};
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, out)) {
    fail(key, "expected a number, got " + type_name(value));
  }
  if (!std::isfinite(out)) {
    fail(key, "must be a finite number, got " + value.Scalar());
  }
  if (!inside(out, bounds)) {
    fail(key, describe(bounds) + ", got " + number_text(out));
  }
  return out;
}

double MapReader::number_or(const std::string &key, double fallback, const Bounds &bounds) const {
  return has(key) ? number(key, bounds) : fallback;
}

std::int64_t MapReader::integer(const std::string &key, std::int64_t lo, std::int64_t hi) const {
  const YAML::Node value = get(key);
  long long out{};
  if (!value.IsScalar() || !YAML::convert<long long>::decode(value, out)) {
    fail(key, "expected an integer, got " + type_name(value));
  }
  if (out < lo || out > hi) {
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                  std::to_string(out));
  }
  return out;
}

std::string MapReader::string(const std::string &key) const {
  const YAML::Node value = get(key);
  if (!value.IsScalar()) {
    fail(key, "expected text, got " + type_name(value));
  }
  if (value.Scalar().empty()) {
    fail(key, "must not be empty");
  }
  return value.Scalar();
}

std::string MapReader::string_or(const std::string &key, const std::string &fallback) const {
  return has(key) ? string(key) : fallback;
}

std::vector<std::string> MapReader::strings(const std::string &key) const {
  const YAML::Node seq = get(key);
  if (!seq.IsSequence()) {
    fail(key, "expected a sequence, got " + type_name(seq));
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    if (!seq[i].IsScalar()) {
      fail(item, "expected text, got " + type_name(seq[i]));
    }
    if (seq[i].Scalar().empty()) {
      fail(item, "must not be empty");
    }
    out.push_back(seq[i].Scalar());
  }
  return out;
}

bool MapReader::boolean_or(const std::string &key, bool fallback) const {
  if (!has(key)) {
    return fallback;
  }
  const YAML::Node value = get(key);
  bool out{};
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, out)) {
    fail(key, "expected true or false, got " + type_name(value));
  }
  return out;
}

std::size_t MapReader::choice(const std::string &key,
                              const std::vector<std::string> &choices) const {
  const std::string word = string(key);
  const auto it = std::find(choices.begin(), choices.end(), word);
  if (it == choices.end()) {
    fail(key, "expected one of " + join(choices) + ", got '" + word + "'");
  }
  return static_cast<std::size_t>(it - choices.begin());
}

double MapReader::param(const std::string &key, const Bounds &bounds) const {
  const YAML::Node value = get(key);
  if (!value.IsMap()) {
    fail(key, "expected a documented parameter {value: <number>, source: <text>}, got " +
                  type_name(value));
  }
  const MapReader p(value, file_, field(key), {"value", "source"});
  const double out = p.number("value", bounds);
  (void)p.string("source");
  return out;
}

std::int64_t MapReader::int_param(const std::string &key, std::int64_t lo, std::int64_t hi) const {
  const YAML::Node value = get(key);
  if (!value.IsMap()) {
    fail(key, "expected a documented parameter {value: <integer>, source: <text>}, got " +
                  type_name(value));
  }
  const MapReader p(value, file_, field(key), {"value", "source"});
  const std::int64_t out = p.integer("value", lo, hi);
  (void)p.string("source");
  return out;
}

MapReader MapReader::map(const std::string &key, std::vector<std::string> allowed) const {
  return MapReader(get(key), file_, field(key), std::move(allowed));
}

std::vector<MapReader> MapReader::maps(const std::string &key, std::vector<std::string> allowed,
                                       bool required) const {
  std::vector<MapReader> out;
  if (!required && !has(key)) {
    return out;
  }
  const YAML::Node seq = get(key);
  if (!seq.IsSequence()) {
    fail(key, "expected a sequence, got " + type_name(seq));
  }
  for (std::size_t i = 0; i < seq.size(); ++i) {
    out.emplace_back(seq[i], file_, field(key) + "[" + std::to_string(i) + "]", allowed);
  }
  return out;
}

} // namespace ifom::config::detail
