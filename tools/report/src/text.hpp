// Text helpers that several of the report's sources share.
#pragma once

#include <string>
#include <vector>

namespace ifom::report {

// The ids in their order, separated by ", " (empty for none), e.g. "V1, V2, V3".
inline std::string join_ids(const std::vector<std::string> &ids) {
  std::string out;
  for (const auto &id : ids) {
    out += (out.empty() ? "" : ", ") + id;
  }
  return out;
}

} // namespace ifom::report
