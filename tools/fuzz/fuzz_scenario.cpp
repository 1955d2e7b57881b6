// Fuzz target: the scenario loader (common/core scenario_loader.hpp, load_scenario) on the
// YAML text of a scenario, with the files it names fixed: the input is written as
// scenarios/fuzz.yaml of a scratch folder whose data/ and scenarios/forecasts/ are the
// repository's (symbolic links), so "../data/lines/reference_line.yaml" and
// "forecasts/morning_peak.csv" resolve as in scenarios/. A refused scenario throws
// ConfigError naming the file; anything else escaping is a bug.
#include "fuzz_target.hpp"

#include "ifom/common/scenario_loader.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// The scratch folder of this process, removed at exit (remove_all does not follow the
// links into the repository).
class Scratch {
public:
  Scratch()
      : root_(fs::temp_directory_path() / ("ifom-fuzz-scenario-" + std::to_string(::getpid()))) {
    fs::remove_all(root_);
    fs::create_directories(root_ / "scenarios");
    const fs::path source = IFOM_SOURCE_DIR;
    fs::create_directory_symlink(source / "data", root_ / "data");
    fs::create_directory_symlink(source / "scenarios" / "forecasts",
                                 root_ / "scenarios" / "forecasts");
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  Scratch(const Scratch &) = delete;
  Scratch &operator=(const Scratch &) = delete;
  fs::path scenario() const { return root_ / "scenarios" / "fuzz.yaml"; }

private:
  fs::path root_;
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  static const Scratch scratch;
  const fs::path file = scratch.scenario();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)ifom::config::load_scenario(file);
  } catch (const ifom::config::ConfigError &error) {
    if (error.file().empty()) {
      std::cerr << "fuzz_scenario: a ConfigError without a file: " << error.what() << "\n";
      std::abort();
    }
  }
  return 0;
}
