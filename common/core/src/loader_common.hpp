// Helpers shared by the loaders of the configuration files (private to ifom_core).
#pragma once

#include "ifom/common/config.hpp"
#include "yaml_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace ifom::config::detail {

inline constexpr double kmh_per_mps = 3.6;

// The file named by field key of r, relative to the file r comes from; it must exist.
std::filesystem::path referenced_file(const MapReader &r, const std::string &key);

std::string interval_text(double start_m, double end_m); // "[start, end]"

// Ids contain only letters, digits, '_' and '-' (and are not empty).
bool valid_id(const std::string &id);
std::string read_id(const MapReader &r, const std::string &key);

// A stretch [start_m, end_m] of a track of length track_length_m, in file order after
// previous (segments must be sorted and must not overlap).
struct Stretch {
  double start_m;
  double end_m;
};
Stretch read_stretch(const MapReader &r, double track_length_m, const std::string &length_field,
                     const Stretch *previous);

template <typename T> bool contains_id(const std::vector<T> &items, const std::string &id) {
  return std::any_of(items.begin(), items.end(), [&](const T &t) { return t.id == id; });
}

} // namespace ifom::config::detail
