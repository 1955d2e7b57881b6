#include "loader_common.hpp"

namespace ifom::config::detail {

namespace fs = std::filesystem;

fs::path referenced_file(const MapReader &r, const std::string &key) {
  const fs::path ref(r.string(key));
  const fs::path naming_file(r.file());
  const fs::path resolved = (ref.is_absolute() ? ref : naming_file.parent_path() / ref);
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec)) {
    r.fail(key, "file not found: '" + ref.string() + "' (resolved to '" +
                    detail::display(resolved) + "', relative to the file that names it)");
  }
  return resolved.lexically_normal();
}

std::string interval_text(double start_m, double end_m) {
  return "[" + number_text(start_m) + ", " + number_text(end_m) + "]";
}

bool valid_id(const std::string &id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

std::string read_id(const MapReader &r, const std::string &key) {
  const std::string id = r.string(key);
  if (!valid_id(id)) {
    r.fail(key, "ids may contain only letters, digits, '_' and '-', got '" + id + "'");
  }
  return id;
}

Stretch read_stretch(const MapReader &r, double track_length_m, const std::string &length_field,
                     const Stretch *previous) {
  const double start_m = r.number("start_m", non_negative);
  const double end_m = r.number("end_m");
  if (end_m <= start_m) {
    r.fail("end_m", "must be > start_m (" + number_text(start_m) + "), got " + number_text(end_m));
  }
  if (end_m > track_length_m) {
    r.fail("end_m", "lies outside the track: must be <= " + number_text(track_length_m) + " (" +
                        length_field + "), got " + number_text(end_m));
  }
  if (previous != nullptr && start_m < previous->end_m) {
    r.fail("start_m", "segment " + interval_text(start_m, end_m) +
                          " overlaps or precedes the previous one " +
                          interval_text(previous->start_m, previous->end_m) +
                          " (segments must be sorted and must not overlap)");
  }
  return {start_m, end_m};
}

} // namespace ifom::config::detail
