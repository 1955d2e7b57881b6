// ifom_report: the report of one run folder, computed only from the recorded data.
#include "ifom/common/scenario_loader.hpp"
#include "ifom/report/run_report.hpp"
#include "ifom/report/time_series.hpp"

#include <charconv>
#include <cstring>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace {

constexpr int kExitOk = 0;
constexpr int kExitOutputError = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitUsage = 64;

constexpr const char *kUsage =
    "usage: ifom_report --run DIR [--scenario FILE] [--jerk-window S] [--formation IDS]...\n"
    "  --run DIR         run folder written by launch_scripts/run_scenario.sh\n"
    "  --scenario FILE   the scenario the run was made from (default DIR/scenario.yaml;\n"
    "                    that copy resolves its line/vehicle paths relative to DIR, so\n"
    "                    pass the original, as run_scenario.sh does)\n"
    "  --jerk-window S   width of the centred moving average on the acceleration\n"
    "                    before it is differentiated (default 0.1) [s]\n"
    "  --formation IDS   a formation, front to back, as comma-separated vehicle ids\n"
    "                    (e.g. V1,V2,V3); repeat it for several formations. The\n"
    "                    formations get the pair indices K_vij, D_vij/D_vmin, t_k and\n"
    "                    string stability. Default: the scenario's formations (none:\n"
    "                    SVOM); given, it replaces them\n"
    "  --help\n"
    "Writes DIR/report.md, DIR/report.json and DIR/plots/.\n"
    "Exit status: 0 ok; 1 an output could not be written; 2 bad input (the message\n"
    "names the file); 64 bad command line.\n";

// "V1,V2,V3" -> {"V1", "V2", "V3"}; false if an id is empty.
bool parse_ids(const std::string &text, std::vector<std::string> &ids) {
  ids.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string id =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (id.empty()) {
      return false;
    }
    ids.push_back(id);
    if (comma == std::string::npos) {
      return true;
    }
    start = comma + 1;
  }
}

bool parse_seconds(const char *text, double &value) {
  const char *end = text + std::strlen(text);
  const auto result = std::from_chars(text, end, value);
  return result.ec == std::errc() && result.ptr == end;
}

} // namespace

int main(int argc, char **argv) {
  ifom::report::ReportOptions options;
  bool scenario_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return kExitOk;
    }
    if (arg == "--run" && has_value) {
      options.run_dir = argv[++i];
    } else if (arg == "--scenario" && has_value) {
      options.scenario_file = argv[++i];
      scenario_given = true;
    } else if (arg == "--jerk-window" && has_value) {
      if (!parse_seconds(argv[++i], options.jerk_window_s)) {
        std::cerr << "ifom_report: --jerk-window needs a number of seconds, got '" << argv[i]
                  << "'\n";
        return kExitUsage;
      }
    } else if (arg == "--formation" && has_value) {
      std::vector<std::string> ids;
      if (!parse_ids(argv[++i], ids)) {
        std::cerr << "ifom_report: --formation needs comma-separated vehicle ids, got '" << argv[i]
                  << "'\n";
        return kExitUsage;
      }
      options.formations.push_back(std::move(ids));
    } else {
      std::cerr << "ifom_report: unknown option or missing value: " << arg << "\n" << kUsage;
      return kExitUsage;
    }
  }
  if (options.run_dir.empty()) {
    std::cerr << "ifom_report: --run is required\n" << kUsage;
    return kExitUsage;
  }
  if (!scenario_given) {
    options.scenario_file = options.run_dir / "scenario.yaml";
  }
  try {
    const auto files = ifom::report::make_report(options);
    std::cout << "ifom_report: wrote " << files.markdown.string() << " and " << files.json.string()
              << (files.pictures_drawn ? "" : " (not every picture; see the notes)") << "\n";
    return kExitOk;
  } catch (const ifom::report::InputError &e) {
    std::cerr << "ifom_report: bad input: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ifom::config::ConfigError &e) {
    std::cerr << "ifom_report: bad input: " << e.what() << "\n";
    if (!scenario_given) {
      std::cerr << "ifom_report: " << options.scenario_file.string()
                << " is the run folder's copy, whose relative paths are resolved from the run "
                   "folder; pass the original with --scenario FILE\n";
    }
    return kExitBadInput;
  } catch (const std::exception &e) {
    std::cerr << "ifom_report: " << e.what() << "\n";
    return kExitOutputError;
  }
}
