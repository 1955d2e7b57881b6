// Reading a file's parameters by their spec (private to ifom_core).
#pragma once

#include "ifom/common/param_spec.hpp"
#include "yaml_reader.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace ifom::config::detail {

// The keys of a spec, followed by extra (the file's other keys), for a MapReader.
template <typename Params>
std::vector<std::string> spec_keys(const std::vector<ParamSpec<Params>> &spec,
                                   std::vector<std::string> extra) {
  std::vector<std::string> keys;
  for (const auto &row : spec) {
    keys.emplace_back(row.key);
  }
  keys.insert(keys.end(), extra.begin(), extra.end());
  return keys;
}

// The value of the member named key (of a double member; a missing optional: none).
template <typename Params>
std::optional<double> spec_value(const std::vector<ParamSpec<Params>> &spec, const Params &p,
                                 const std::string &key) {
  for (const auto &row : spec) {
    if (key == row.key) {
      return std::visit(
          [&p](auto member) -> std::optional<double> { return std::optional<double>(p.*member); },
          row.member);
    }
  }
  return std::nullopt;
}

// The message of a broken relation ("must be >= 0.9 (max_deceleration_mps2), got 0.8"), or
// "" if value keeps it.
template <typename Params>
std::string relation_problem(const std::vector<ParamSpec<Params>> &spec, const Params &p,
                             const ParamSpec<Params> &row, double value) {
  if (row.relation.kind == Relation::Kind::none) {
    return {};
  }
  const std::optional<double> other = spec_value(spec, p, row.relation.other_key);
  if (!other) {
    return {};
  }
  const bool at_least = row.relation.kind == Relation::Kind::at_least;
  if (at_least ? value >= *other : value <= *other) {
    return {};
  }
  return std::string("must be ") + (at_least ? ">= " : "<= ") + number_text(*other) + " (" +
         row.relation.other_key + "), got " + number_text(value);
}

// The document of a parameter file, its keys the spec's, "description" (optional text,
// read here) and extra; p.source_file is set.
template <typename Params>
MapReader param_file(const std::filesystem::path &path, const std::vector<ParamSpec<Params>> &spec,
                     std::vector<std::string> extra, Params &p) {
  p.source_file = display(path);
  extra.insert(extra.begin(), "description");
  MapReader r(parse_file(path), p.source_file, "", spec_keys(spec, std::move(extra)));
  (void)r.string_or("description", "");
  return r;
}

// Reads every row of spec from r into p, in spec order.
template <typename Params>
void read_params(const MapReader &r, const std::vector<ParamSpec<Params>> &spec, Params &p) {
  for (const auto &row : spec) {
    if (!row.required && !r.has(row.key)) {
      continue;
    }
    double value{};
    if (std::holds_alternative<int Params::*>(row.member)) {
      const auto lo = static_cast<std::int64_t>(row.bounds.lo);
      const auto hi = static_cast<std::int64_t>(row.bounds.hi);
      const std::int64_t whole =
          row.source_required ? r.int_param(row.key, lo, hi) : r.integer(row.key, lo, hi);
      p.*std::get<int Params::*>(row.member) = static_cast<int>(whole);
      value = static_cast<double>(whole);
    } else {
      value = row.source_required ? r.param(row.key, row.bounds) : r.number(row.key, row.bounds);
      if (std::holds_alternative<double Params::*>(row.member)) {
        p.*std::get<double Params::*>(row.member) = value;
      } else {
        p.*std::get<std::optional<double> Params::*>(row.member) = value;
      }
    }
    if (const std::string problem = relation_problem(spec, p, row, value); !problem.empty()) {
      r.fail(std::string(row.key) + (row.source_required ? ".value" : ""), problem);
    }
  }
}

} // namespace ifom::config::detail
