#include "loader_edit.hpp"

#include <cctype>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace ifom::config::test {

namespace {

namespace fs = std::filesystem;

// The path's steps: keys and [index] items.
struct Step {
  std::string key; // empty for an item
  std::size_t index{};
};

std::vector<Step> steps_of(const std::string &path) {
  std::vector<Step> steps;
  std::size_t at = 0;
  while (at < path.size()) {
    if (path[at] == '.') {
      ++at;
    } else if (path[at] == '[') {
      const std::size_t close = path.find(']', at);
      steps.push_back({"", std::stoul(path.substr(at + 1, close - at - 1))});
      at = close + 1;
    } else {
      const std::size_t end = path.find_first_of(".[", at);
      steps.push_back({path.substr(at, end - at), 0});
      at = end == std::string::npos ? path.size() : end;
    }
  }
  return steps;
}

void apply(YAML::Node node, const std::vector<Step> &steps, std::size_t k,
           const std::string &value) {
  const Step &step = steps[k];
  const bool item = step.key.empty();
  if (item && (!node.IsSequence() || step.index >= node.size())) {
    throw std::invalid_argument("no item " + std::to_string(step.index));
  }
  if (k + 1 < steps.size()) {
    apply(item ? node[step.index] : node[step.key], steps, k + 1, value);
  } else if (value == kRemove) {
    item ? (void)node.remove(step.index) : (void)node.remove(step.key);
  } else if (item) {
    node[step.index] = YAML::Load(value);
  } else {
    node[step.key] = YAML::Load(value);
  }
}

void resolve(YAML::Node node, const char *key, const fs::path &folder) {
  if (node.IsMap() && node[key] && node[key].IsScalar()) {
    const fs::path ref(node[key].Scalar());
    if (ref.is_relative()) {
      node[key] = (folder / ref).lexically_normal().string();
    }
  }
}

} // namespace

fs::path edited_copy(const fs::path &good_file, const std::vector<Edit> &edits,
                     const std::string &name) {
  YAML::Node root = YAML::LoadFile(good_file.string());
  for (const Edit &edit : edits) {
    apply(root, steps_of(edit.path), 0, edit.value);
  }
  const fs::path folder = good_file.parent_path();
  for (const char *key : {"line", "controller", "supervision", "service_plan"}) {
    resolve(root, key, folder);
  }
  if (root["vehicles"] && root["vehicles"].IsSequence()) {
    for (YAML::Node vehicle : root["vehicles"]) {
      resolve(vehicle, "vehicle", folder);
      resolve(vehicle, "speed_curve", folder);
    }
  }
  const fs::path dir =
      fs::temp_directory_path() / ("ifom_loader_edits_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path out = dir / (name + good_file.extension().string());
  YAML::Emitter emitter;
  emitter << root;
  std::ofstream(out) << emitter.c_str() << "\n";
  return out;
}

std::string test_name(std::string name) {
  for (char &ch : name) {
    ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  }
  return name;
}

} // namespace ifom::config::test
