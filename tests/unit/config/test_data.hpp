// What the config tests share: their own data files (tests/unit/config/data, given by
// IFOM_TEST_DATA_DIR) and the km/h in which the lines' speed limits are written.
#pragma once

#include <filesystem>

namespace ifom::config::test {

inline const std::filesystem::path kDataDir = IFOM_TEST_DATA_DIR;
inline constexpr double kmh = 1.0 / 3.6; // one km/h [m/s]

} // namespace ifom::config::test
