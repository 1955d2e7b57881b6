// Checked access to one YAML map of a configuration file (private to ifom_core).
// Every access names the file and the field path in its error; unknown and
// duplicate keys are rejected when the reader is made.
#pragma once

#include "ifom/common/param_spec.hpp"
#include "ifom/common/scenario_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ifom::config::detail {

// Parses a whole file; unreadable files and YAML syntax errors become ConfigError
// (with yaml-cpp's line and column, 1-based).
YAML::Node parse_file(const std::filesystem::path &file);

// Display name of a file in messages.
std::string display(const std::filesystem::path &file);

// The bounds and number texts of the parameter specs (param_spec.hpp).
using config::any_finite;
using config::Bounds;
using config::describe;
using config::efficiency;
using config::inside;
using config::non_negative;
using config::number_text;
using config::positive;
using config::unit_interval;

class MapReader {
public:
  // node must be a map whose keys are all in allowed (else ConfigError).
  // path is the field path of the map itself ("" for the document root).
  MapReader(const YAML::Node &node, std::string file, std::string path,
            std::vector<std::string> allowed);

  const std::string &file() const { return file_; }
  const std::string &path() const { return path_; }
  std::string field(const std::string &key) const; // path of a member

  bool has(const std::string &key) const;

  double number(const std::string &key, const Bounds &bounds = any_finite) const;
  double number_or(const std::string &key, double fallback,
                   const Bounds &bounds = any_finite) const;
  std::int64_t integer(const std::string &key, std::int64_t lo, std::int64_t hi) const;
  std::string string(const std::string &key) const; // non-empty scalar
  std::string string_or(const std::string &key, const std::string &fallback) const;
  bool boolean_or(const std::string &key, bool fallback) const;
  // A sequence of non-empty scalars (absent: missing field); item i is named key[i].
  std::vector<std::string> strings(const std::string &key) const;
  // One of the words in choices; returns its index.
  std::size_t choice(const std::string &key, const std::vector<std::string> &choices) const;

  // A documented parameter {value: <number>, source: <text>}.
  double param(const std::string &key, const Bounds &bounds = any_finite) const;
  std::int64_t int_param(const std::string &key, std::int64_t lo, std::int64_t hi) const;

  MapReader map(const std::string &key, std::vector<std::string> allowed) const;
  // Items of an optional sequence (absent: empty); each must be a map.
  std::vector<MapReader> maps(const std::string &key, std::vector<std::string> allowed,
                              bool required) const;

  [[noreturn]] void fail(const std::string &key, const std::string &message) const;

private:
  YAML::Node get(const std::string &key) const; // required, non-null scalar or node
  void check_allowed(const std::string &key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::vector<std::string> allowed_;
};

} // namespace ifom::config::detail
