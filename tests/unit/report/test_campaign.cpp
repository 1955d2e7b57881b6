// The V2V campaign's table (campaign.hpp): a row folds a run's Table 1 over its pairs and
// vehicles and reads what the channels did from the VOBCs' end logs.
#include "ifom/report/campaign.hpp"
#include "ifom/report/time_series.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ifom::report {
namespace {

namespace fs = std::filesystem;

// A run folder with a report.json of two pairs and two VOBC end logs.
fs::path fake_run(const std::string &name) {
  const fs::path run = fs::temp_directory_path() / ("ifom_test_campaign_" + name);
  fs::remove_all(run);
  fs::create_directories(run / "logs");
  std::ofstream(run / "report.json") << R"({"run_status": "completed", "table_1": {
    "k_v1_2_max_pos": {"result": 0.5, "pass": true},
    "k_v2_3_max_pos": {"result": 0.7, "pass": true},
    "k_v1_2_max_neg": {"result": -0.6, "pass": true},
    "k_v2_3_max_neg": {"result": -0.9, "pass": true},
    "d_v1_2_margin": {"result": 2.4, "pass": true},
    "d_v2_3_margin": {"result": 1.9, "pass": true},
    "d_v1_2_min": {"result": 4.9, "pass": true},
    "d_v2_3_min": {"result": 5.1, "pass": true},
    "d_v1_2_max": {"result": 13.0, "pass": null},
    "j_v1": {"result": 0.6, "pass": true},
    "j_v2": {"result": 0.8, "pass": false},
    "e_1_2_max": {"result": 3.2, "pass": null},
    "e_2_3_max": {"result": 3.5, "pass": null},
    "t_k1_2": {"result": null, "pass": null}}})";
  std::ofstream(run / "logs" / "vobc.V2.log")
      << "[  1.0 s] [vobc.V2] INFO  V2V channel V1->V2: 100 samples arrived, 20 lost (20 % of "
         "90 due), 70 seen 10 periods late\n";
  std::ofstream(run / "logs" / "vobc.V3.log")
      << "[  1.0 s] [vobc.V3] INFO  V2V channel V2->V3: 100 samples arrived, 10 lost (10 % of "
         "90 due), 80 seen 10 periods late\n";
  std::ofstream(run / "logs" / "plant.V2.log")
      << "V2V channel V9->V2: 100 samples arrived, 99 lost (99 % of 100 due)\n"; // not a VOBC's
  return run;
}

TEST(Campaign, ARowFoldsTable1AndCountsTheLosses) {
  const fs::path run = fake_run("row");
  const CampaignRow r = campaign_row({0.2, 0.1, run});
  EXPECT_EQ(r.status, "completed");
  EXPECT_DOUBLE_EQ(*r.min_gap_m, 4.9);
  EXPECT_DOUBLE_EQ(*r.min_margin_m, 1.9);
  EXPECT_DOUBLE_EQ(*r.max_k_plus_mps, 0.7);
  EXPECT_DOUBLE_EQ(*r.min_k_minus_mps, -0.9);
  EXPECT_DOUBLE_EQ(*r.max_jerk_mps3, 0.8);
  EXPECT_DOUBLE_EQ(*r.max_spacing_error_m, 3.5);
  EXPECT_EQ(r.failed, 1);
  EXPECT_EQ(r.v2v_lost, 30);
  EXPECT_EQ(r.v2v_due, 180);
  const std::string md = campaign_markdown({r});
  EXPECT_NE(md.find("| 20.0 | 100 | completed | 16.7 | 4.900 | 1.900 | 0.700 | -0.900 | 0.800 | "
                    "3.500 | 1 |"),
            std::string::npos)
      << md;
  const std::string csv = campaign_csv({r});
  EXPECT_NE(csv.find("table_1_fails\n0.2000,0.100,completed,30,180,4.900,1.900,0.700,-0.900,"
                     "0.800,3.500,1\n"),
            std::string::npos)
      << csv;
  fs::remove_all(run);
}

TEST(Campaign, ThePictureHasACurvePerLossProbability) {
  const fs::path run = fake_run("plot");
  const CampaignRow a = campaign_row({0.0, 0.0, run});
  const CampaignRow b = campaign_row({0.0, 0.05, run});
  const CampaignRow c = campaign_row({0.2, 0.0, run});
  const std::string data = campaign_plot_data({a, b, c});
  EXPECT_EQ(data, "# loss 0.0 %: delay_ms min_margin_m max_spacing_error_m min_gap_m\n"
                  "0 1.900 3.500 4.900\n50 1.900 3.500 4.900\n\n\n"
                  "# loss 20.0 %: delay_ms min_margin_m max_spacing_error_m min_gap_m\n"
                  "0 1.900 3.500 4.900\n");
  const std::string gp = campaign_plot_script("v2v", {a, b, c});
  EXPECT_NE(gp.find("'v2v.dat' index 1 using 1:2 with linespoints title 'loss 20.0 %'"),
            std::string::npos)
      << gp;
  fs::remove_all(run);
}

TEST(Campaign, ARunWithoutItsReportIsBadInput) {
  EXPECT_THROW(campaign_row({0.0, 0.0, fs::temp_directory_path() / "ifom_test_campaign_none"}),
               InputError);
}

} // namespace
} // namespace ifom::report
