#include "ifom/report/campaign.hpp"

#include "ifom/common/csv.hpp"
#include "ifom/report/compare.hpp"

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>

namespace ifom::report {

namespace {

// The result of every Table 1 row whose key matches, folded with `pick`.
std::optional<double> fold(const json::Json &table, const std::regex &key,
                           const std::function<double(double, double)> &pick) {
  std::optional<double> out;
  for (const auto &[name, row] : table.items()) {
    if (!std::regex_match(name, key) || !row.contains("result") || !row["result"].is_number()) {
      continue;
    }
    const double value = row["result"].get<double>();
    out = out ? pick(*out, value) : value;
  }
  return out;
}

double smaller(double a, double b) {
  return std::min(a, b);
}
double larger(double a, double b) {
  return std::max(a, b);
}

std::string text(const std::optional<double> &value, int decimals) {
  return value ? json::fixed_text(*value, decimals) : std::string("-");
}

std::string percent(double share) {
  return json::fixed_text(100.0 * share, 1);
}

std::string lost_text(const CampaignRow &r) {
  if (r.v2v_due == 0) {
    return "-";
  }
  return percent(static_cast<double>(r.v2v_lost) / static_cast<double>(r.v2v_due));
}

// Decimals of the table: lengths, speeds and jerk as the report gives them.
constexpr int kDecimals = 3;

// The loss probabilities of the runs, in the order they come: one picture curve each.
std::vector<double> loss_blocks(const std::vector<CampaignRow> &rows) {
  std::vector<double> losses;
  for (const auto &r : rows) {
    if (std::find(losses.begin(), losses.end(), r.setting.loss_probability) == losses.end()) {
      losses.push_back(r.setting.loss_probability);
    }
  }
  return losses;
}

std::string plot_value(const std::optional<double> &value) {
  return value ? json::fixed_text(*value, kDecimals) : std::string("NaN");
}

} // namespace

CampaignRow campaign_row(const CampaignRun &run) {
  const json::Json report = read_report(run.run);
  const json::Json &t = report["table_1"];
  CampaignRow r;
  r.setting = run;
  r.status = report.contains("run_status") && report["run_status"].is_string()
                 ? report["run_status"].get<std::string>()
                 : "?";
  r.min_gap_m = fold(t, std::regex("d_v[0-9]+_[0-9]+_min"), smaller);
  r.min_margin_m = fold(t, std::regex("d_v[0-9]+_[0-9]+_margin"), smaller);
  r.max_k_plus_mps = fold(t, std::regex("k_v[0-9]+_[0-9]+_max_pos"), larger);
  r.min_k_minus_mps = fold(t, std::regex("k_v[0-9]+_[0-9]+_max_neg"), smaller);
  r.max_jerk_mps3 = fold(t, std::regex("j_v[0-9]+"), larger);
  r.max_spacing_error_m = fold(t, std::regex("e_[0-9]+_[0-9]+_max"), larger);
  for (const auto &[name, row] : t.items()) {
    if (row.contains("pass") && row["pass"].is_boolean() && !row["pass"].get<bool>()) {
      ++r.failed;
    }
  }
  // The VOBCs' end logs: "V2V channel V1->V2: N samples arrived, L lost (.. of D due)".
  const std::regex channel_line("V2V channel \\S+: [0-9]+ samples arrived, ([0-9]+) lost "
                                "\\([^)]* of ([0-9]+) due\\)");
  const std::filesystem::path logs = run.run / "logs";
  if (std::filesystem::is_directory(logs)) {
    std::vector<std::filesystem::path> files;
    for (const auto &entry : std::filesystem::directory_iterator(logs)) {
      if (entry.path().filename().string().rfind("vobc.", 0) == 0) {
        files.push_back(entry.path());
      }
    }
    std::sort(files.begin(), files.end());
    for (const auto &file : files) {
      std::ifstream in(file);
      for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, channel_line)) {
          r.v2v_lost += std::stoll(m[1].str());
          r.v2v_due += std::stoll(m[2].str());
        }
      }
    }
  }
  return r;
}

std::string campaign_markdown(const std::vector<CampaignRow> &rows) {
  std::ostringstream md;
  md << "| loss [%] | delay [ms] | run | V2V lost [%] | min D_v [m] | min D_v - D_vmin [m] | "
        "max K+ [m/s] | min K- [m/s] | max jerk [m/s^3] | max spacing error [m] | Table 1 "
        "fails |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto &r : rows) {
    md << "| " << percent(r.setting.loss_probability) << " | "
       << json::fixed_text(1000.0 * r.setting.delay_s, 0) << " | " << r.status << " | "
       << lost_text(r) << " | " << text(r.min_gap_m, kDecimals) << " | "
       << text(r.min_margin_m, kDecimals) << " | " << text(r.max_k_plus_mps, kDecimals) << " | "
       << text(r.min_k_minus_mps, kDecimals) << " | " << text(r.max_jerk_mps3, kDecimals) << " | "
       << text(r.max_spacing_error_m, kDecimals) << " | " << r.failed << " |\n";
  }
  return md.str();
}

std::string campaign_csv(const std::vector<CampaignRow> &rows) {
  std::string out = csv::header({"loss_probability", "delay_s", "run_status", "v2v_lost", "v2v_due",
                                 "min_gap_m", "min_margin_m", "max_k_plus_mps", "min_k_minus_mps",
                                 "max_jerk_mps3", "max_spacing_error_m", "table_1_fails"}) +
                    "\n";
  for (const auto &r : rows) {
    out += csv::join({json::fixed_text(r.setting.loss_probability, 4),
                      json::fixed_text(r.setting.delay_s, 3), r.status, std::to_string(r.v2v_lost),
                      std::to_string(r.v2v_due), text(r.min_gap_m, kDecimals),
                      text(r.min_margin_m, kDecimals), text(r.max_k_plus_mps, kDecimals),
                      text(r.min_k_minus_mps, kDecimals), text(r.max_jerk_mps3, kDecimals),
                      text(r.max_spacing_error_m, kDecimals), std::to_string(r.failed)}) +
           "\n";
  }
  return out;
}

std::string campaign_plot_data(const std::vector<CampaignRow> &rows) {
  std::ostringstream out;
  const std::vector<double> losses = loss_blocks(rows);
  for (std::size_t b = 0; b < losses.size(); ++b) {
    out << (b == 0 ? "" : "\n\n") << "# loss " << percent(losses[b])
        << " %: delay_ms min_margin_m max_spacing_error_m min_gap_m\n";
    for (const auto &r : rows) {
      if (r.setting.loss_probability == losses[b]) {
        out << json::fixed_text(1000.0 * r.setting.delay_s, 0) << " " << plot_value(r.min_margin_m)
            << " " << plot_value(r.max_spacing_error_m) << " " << plot_value(r.min_gap_m) << "\n";
      }
    }
  }
  return out.str();
}

std::string campaign_plot_script(const std::string &stem, const std::vector<CampaignRow> &rows) {
  const std::vector<double> losses = loss_blocks(rows);
  const auto curves = [&](int column) {
    std::string plot = "plot ";
    for (std::size_t b = 0; b < losses.size(); ++b) {
      plot += (b == 0 ? "'" : ", '") + stem + ".dat' index " + std::to_string(b) +
              " using 1:" + std::to_string(column) + " with linespoints title 'loss " +
              percent(losses[b]) + " %'";
    }
    return plot + "\n";
  };
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1100,450 font ',10'\n"
     << "set output '" << stem << ".png'\n"
     << "set multiplot layout 1,2 title 'Reference formation under a lossy, delayed V2V "
        "channel'\n"
     << "set xlabel 'V2V delay [ms]'\nset grid\nset key bottom left\n"
     << "set ylabel 'min D_v - D_{vmin} (Eq. 9) [m]'\nset yrange [0:*]\n"
     << curves(2) << "set ylabel 'max spacing error [m]'\n"
     << curves(3) << "unset multiplot\n";
  return gp.str();
}

} // namespace ifom::report
