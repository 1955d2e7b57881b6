// The repository's top folder, for the tests that read its data files, scenarios and
// docs (IFOM_SOURCE_DIR, given by the test program's CMakeLists.txt).
#pragma once

#include <filesystem>

namespace ifom::test {

inline const std::filesystem::path kSource = IFOM_SOURCE_DIR;

} // namespace ifom::test
