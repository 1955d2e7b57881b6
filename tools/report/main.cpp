// ifom_report: the report of one run folder, computed only from the recorded data.
#include "ifom/common/cli.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/report/compare.hpp"
#include "ifom/report/run_report.hpp"
#include "ifom/report/time_series.hpp"

#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace {

constexpr int kExitOk = 0;
constexpr int kExitOutputError = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitUsage = 64;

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

} // namespace

int main(int argc, char **argv) {
  ifom::report::ReportOptions options;
  ifom::cli::CommandLine command_line(
      "ifom_report",
      "The report of one run folder, computed only from the recorded data: writes DIR/report.md, "
      "DIR/report.json and DIR/plots/. With --compare RUN_A RUN_B instead: Table 1 of two "
      "reported runs side by side (Markdown, from their report.json).\n"
      "Exit status: 0 ok; 1 an output could not be written; 2 bad input (the message names the "
      "file); 64 bad command line.");
  CLI::App &app = command_line.app();
  CLI::Option *run =
      app.add_option("--run", options.run_dir,
                     "run folder written by launch_scripts/run_scenario.sh (required without "
                     "--compare)")
          ->type_name("DIR");
  std::vector<std::filesystem::path> compared;
  std::filesystem::path compare_out;
  CLI::Option *compare =
      app.add_option("--compare", compared,
                     "two run folders with their report.json: write Table 1 of both side by "
                     "side (A, B, B - A) instead of a report")
          ->expected(2)
          ->type_name("RUN_A RUN_B")
          ->excludes(run);
  app.add_option("--compare-out", compare_out,
                 "with --compare: write the table to FILE (default: standard output)")
      ->type_name("FILE")
      ->needs(compare);
  CLI::Option *scenario =
      app.add_option("--scenario", options.scenario_file,
                     "the scenario the run was made from (default DIR/scenario.yaml; that copy "
                     "resolves its line/vehicle paths relative to DIR, so pass the original, as "
                     "run_scenario.sh does)")
          ->type_name("FILE");
  command_line
      .add_number("--jerk-window", options.jerk_window_s,
                  "width of the centred moving average on the acceleration before it is "
                  "differentiated (default 0.1) [s]")
      ->type_name("S");
  app.add_option_function<std::vector<std::string>>(
         "--formation",
         [&options](const std::vector<std::string> &texts) {
           for (const auto &text : texts) {
             std::vector<std::string> ids;
             if (!parse_ids(text, ids)) {
               throw CLI::ValidationError("--formation",
                                          "needs comma-separated vehicle ids, got '" + text + "'");
             }
             options.formations.push_back(std::move(ids));
           }
         },
         "a formation, front to back, as comma-separated vehicle ids (e.g. V1,V2,V3); repeat it "
         "for several formations. The formations get the pair indices K_vij, D_vij/D_vmin, t_k "
         "and string stability. Default: the scenario's formations (none: SVOM); given, it "
         "replaces them")
      ->type_name("IDS")
      ->expected(1)
      ->allow_extra_args(false) // one value per --formation, as often as given
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);

  if (const auto status = command_line.parse(argc, argv)) {
    return *status;
  }
  if (compare->count() > 0) {
    try {
      const std::string table = ifom::report::compare_runs(compared[0], compared[1]);
      if (compare_out.empty()) {
        std::cout << table;
        return kExitOk;
      }
      std::ofstream out(compare_out);
      out << table;
      if (!out) {
        std::cerr << "ifom_report: cannot write " << compare_out.string() << "\n";
        return kExitOutputError;
      }
      std::cout << "ifom_report: wrote " << compare_out.string() << "\n";
      return kExitOk;
    } catch (const ifom::report::InputError &e) {
      std::cerr << "ifom_report: bad input: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  if (run->count() == 0) {
    std::cerr << "ifom_report: --run DIR is required (or --compare RUN_A RUN_B)\n";
    return kExitUsage;
  }
  const bool scenario_given = scenario->count() > 0;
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
