// A main for a fuzz target without libFuzzer (any compiler): feeds each file given, and
// each file of each folder given, to LLVMFuzzerTestOneInput, one after the other. The
// main build's test replays the committed corpus (tools/fuzz/corpus/<target>/) so a
// change that breaks on a known input fails there too. Exit status: 0 all ran; 64 usage
// or an unreadable path. A finding aborts (the target's own check, or an uncaught
// exception).
#include "fuzz_target.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

int main(int argc, char **argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " FILE_OR_FOLDER...\n";
    return 64;
  }
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const fs::path path = argv[i];
    std::error_code error;
    if (fs::is_directory(path, error)) {
      for (const auto &entry : fs::directory_iterator(path)) {
        if (entry.is_regular_file()) {
          inputs.push_back(entry.path());
        }
      }
    } else if (fs::is_regular_file(path, error)) {
      inputs.push_back(path);
    } else {
      std::cerr << "error: " << path.string() << ": no such file or folder\n";
      return 64;
    }
  }
  std::sort(inputs.begin(), inputs.end());
  for (const fs::path &input : inputs) {
    std::ifstream in(input, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.eof() && in.fail()) {
      std::cerr << "error: " << input.string() << ": cannot be read\n";
      return 64;
    }
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
  }
  std::cout << argv[0] << ": " << inputs.size() << " input(s) replayed\n";
  return 0;
}
