// What the system tests share: where the sources and the build are, the launcher's
// command line, a fresh run folder, and waiting for a line in a file the run writes.
#pragma once

#include "process.hpp"
#include "source_dir.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace ifom::test {

using namespace std::chrono_literals;

inline const std::filesystem::path kBuild = IFOM_BUILD_DIR;
inline const std::filesystem::path kLauncher = kSource / "launch_scripts" / "run_scenario.sh";
inline constexpr auto kRunTimeout = 800s;       // under the ctest TIMEOUT of 900 s
inline constexpr double kStopTolerance_m = 0.5; // issue 2: a stop within 0.5 m

inline std::filesystem::path fresh_dir(const std::string &name) {
  const std::filesystem::path dir = kBuild / "tests" / "system" / "runs" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir.parent_path());
  return dir;
}

inline std::vector<std::string> launch(const std::filesystem::path &scenario,
                                       const std::filesystem::path &out,
                                       std::vector<std::string> extra = {}) {
  std::vector<std::string> argv{"/bin/bash",  kLauncher.string(), scenario.string(), "--out",
                                out.string(), "--build-dir",      kBuild.string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

// Waits (polling a file the launcher writes) until a line matches `pattern`; returns
// the first capture group (the whole match when there is none).
inline std::string wait_for_line(const std::filesystem::path &file, const std::regex &pattern,
                                 std::chrono::seconds timeout, ChildProcess &launcher) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
      std::smatch match;
      if (std::regex_search(line, match, pattern)) {
        return match.size() > 1 ? match[1].str() : match[0].str();
      }
    }
    if (launcher.wait_for(50ms)) {
      break;
    }
  }
  throw std::runtime_error("no line matching the pattern in " + file.string());
}

// The recordings of a run folder, relative to it and sorted: vehicles/*.csv and
// operation/*.csv (two runs of one scenario must record the same bytes).
inline std::vector<std::filesystem::path> recording_files(const std::filesystem::path &run) {
  std::vector<std::filesystem::path> files;
  for (const char *folder : {"vehicles", "operation"}) {
    for (const auto &entry : std::filesystem::directory_iterator(run / folder)) {
      if (entry.path().extension() == ".csv") {
        files.push_back(std::filesystem::path(folder) / entry.path().filename());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

} // namespace ifom::test
