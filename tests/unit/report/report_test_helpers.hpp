// What the report's unit tests share: their tolerance, a row of an index table by key,
// and evenly spaced sample times.
#pragma once

#include "ifom/report/report.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ifom::report::test {

inline constexpr double kTight = 1e-9; // round-off of hand-computed values

inline const IndexRow &find_row(const std::vector<IndexRow> &rows, const std::string &key) {
  for (const auto &r : rows) {
    if (r.key == key) {
      return r;
    }
  }
  throw std::out_of_range(key);
}

// n sample times from 0 every dt_s [s].
inline std::vector<double> times(std::size_t n, double dt_s) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = static_cast<double>(i) * dt_s;
  }
  return t;
}

} // namespace ifom::report::test
