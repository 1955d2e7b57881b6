// A campaign of reported runs of one scenario under varied V2V channels (ifom_campaign,
// launch_scripts/v2v_campaign.sh, docs/v2v_channel.md): each run's index system read
// from its report.json (nothing recomputed) and what its VOBCs' channels did (their end
// logs), as one table (Markdown and CSV) and one picture (gnuplot).
#pragma once

#include "ifom/common/json.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ifom::report {

// One run of the campaign: its setting and folder.
struct CampaignRun {
  double loss_probability{}; // [-]
  double delay_s{};          // [s]
  std::filesystem::path run; // reported run folder
};

// The row of one run: extremes over the pairs and vehicles of its Table 1.
struct CampaignRow {
  CampaignRun setting;
  std::string status;                        // status.txt's first line
  std::optional<double> min_gap_m;           // min of d_v*_min [m]
  std::optional<double> min_margin_m;        // min of d_v*_margin, D_v - D_vmin [m]
  std::optional<double> max_k_plus_mps;      // max of k_*_max_pos [m/s]
  std::optional<double> min_k_minus_mps;     // min of k_*_max_neg [m/s]
  std::optional<double> max_jerk_mps3;       // max of j_v* [m/s^3]
  std::optional<double> max_spacing_error_m; // max of e_*_max [m]
  int failed{};                              // Table 1 rows that fail their limit
  long long v2v_lost{};                      // over every link, from the VOBCs' end logs
  long long v2v_due{};
};

// The row of a reported run folder. Throws InputError naming the file if report.json is
// missing or has no table_1 (compare.hpp's reader).
CampaignRow campaign_row(const CampaignRun &run);

std::string campaign_markdown(const std::vector<CampaignRow> &rows);
std::string campaign_csv(const std::vector<CampaignRow> &rows);
// The picture's data (one block per loss probability, rows by delay) and its script,
// which draws <stem>.png from <stem>.dat: min D_v - D_vmin and max spacing error
// against the delay, a line per loss probability.
std::string campaign_plot_data(const std::vector<CampaignRow> &rows);
std::string campaign_plot_script(const std::string &stem, const std::vector<CampaignRow> &rows);

} // namespace ifom::report
