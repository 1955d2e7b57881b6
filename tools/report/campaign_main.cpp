// ifom_campaign: the table and picture of a campaign of reported runs under varied V2V
// channels (campaign.hpp; launch_scripts/v2v_campaign.sh runs the campaign).
#include "ifom/common/cli.hpp"
#include "ifom/report/campaign.hpp"
#include "ifom/report/plots.hpp"
#include "ifom/report/time_series.hpp"

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr int kExitOk = 0;
constexpr int kExitOutputError = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitUsage = 64;

// "LOSS:DELAY_S:DIR" -> a run; false if a number does not read.
bool parse_run(const std::string &text, ifom::report::CampaignRun &run) {
  const std::size_t first = text.find(':');
  const std::size_t second = first == std::string::npos ? first : text.find(':', first + 1);
  if (second == std::string::npos) {
    return false;
  }
  const auto loss = ifom::cli::parse_number(text.substr(0, first));
  const auto delay = ifom::cli::parse_number(text.substr(first + 1, second - first - 1));
  if (!loss || !delay || text.size() == second + 1) {
    return false;
  }
  run = {*loss, *delay, text.substr(second + 1)};
  return true;
}

bool write(const std::filesystem::path &file, const std::string &text) {
  std::ofstream out(file);
  out << text;
  if (!out) {
    std::cerr << "ifom_campaign: cannot write " << file.string() << "\n";
    return false;
  }
  return true;
}

} // namespace

int main(int argc, char **argv) {
  ifom::cli::CommandLine command_line(
      "ifom_campaign",
      "The table (PREFIX.md, PREFIX.csv) and picture (PREFIX.png from PREFIX.dat and PREFIX.gp) "
      "of reported runs under varied V2V channels, from each run's report.json and its VOBCs' "
      "end logs.\nExit status: 0 ok; 1 an output could not be written; 2 bad input; 64 bad "
      "command line.");
  CLI::App &app = command_line.app();
  std::filesystem::path prefix;
  app.add_option("--out", prefix, "output files' path without extension")
      ->required()
      ->type_name("PREFIX");
  std::vector<std::string> specs;
  app.add_option("runs", specs, "each run as LOSS_PROBABILITY:DELAY_S:RUN_DIR, in table order")
      ->required()
      ->type_name("RUN");
  if (const auto status = command_line.parse(argc, argv)) {
    return *status;
  }
  std::vector<ifom::report::CampaignRow> rows;
  for (const auto &spec : specs) {
    ifom::report::CampaignRun run;
    if (!parse_run(spec, run)) {
      std::cerr << "ifom_campaign: expected LOSS:DELAY_S:DIR, got '" << spec << "'\n";
      return kExitUsage;
    }
    try {
      rows.push_back(ifom::report::campaign_row(run));
    } catch (const ifom::report::InputError &e) {
      std::cerr << "ifom_campaign: bad input: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  const std::string stem = prefix.filename().string();
  const std::filesystem::path dir = prefix.has_parent_path() ? prefix.parent_path() : ".";
  if (!write(prefix.string() + ".md", ifom::report::campaign_markdown(rows)) ||
      !write(prefix.string() + ".csv", ifom::report::campaign_csv(rows)) ||
      !write(prefix.string() + ".dat", ifom::report::campaign_plot_data(rows)) ||
      !write(prefix.string() + ".gp", ifom::report::campaign_plot_script(stem, rows))) {
    return kExitOutputError;
  }
  const std::filesystem::path gnuplot = ifom::report::find_on_path("gnuplot");
  if (gnuplot.empty()) {
    std::cerr << "ifom_campaign: gnuplot not found on PATH: no picture (run gnuplot " << stem
              << ".gp in " << dir.string() << ")\n";
    return kExitOutputError;
  }
  if (ifom::report::run_gnuplot(gnuplot, dir, stem + ".gp") != 0) {
    std::cerr << "ifom_campaign: gnuplot failed (see " << (dir / "gnuplot.log").string() << ")\n";
    return kExitOutputError;
  }
  std::cout << "ifom_campaign: wrote " << prefix.string() << ".md, .csv and .png\n";
  return kExitOk;
}
