// Bad configuration files made from a good one: the good file, loaded with yaml-cpp,
// with fields set or removed, written to a temporary file. The tests' rows name the
// good file, the edits and the error the loader must give.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

namespace ifom::config::test {

// Sets the field at path ("a.b", "list[2].key") to value, a YAML text ("0", "fast",
// "{value: 1, source: x}"); the value "~remove" removes the field.
struct Edit {
  const char *path;
  const char *value;
};
inline constexpr const char *kRemove = "~remove";

// The good file with the edits applied, written as `name`.yaml into a temporary folder
// of this process. Relative file names in a scenario (line, controller, supervision,
// service_plan, vehicles[].vehicle, vehicles[].speed_curve), the edits' included, are
// then resolved against the good file's folder, so that the edited copy names the same
// files.
std::filesystem::path edited_copy(const std::filesystem::path &good_file,
                                  const std::vector<Edit> &edits, const std::string &name);

// A test's name from a case's: every character but letters and digits becomes '_'.
std::string test_name(std::string name);

} // namespace ifom::config::test
