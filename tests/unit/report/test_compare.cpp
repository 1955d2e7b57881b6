// Table 1 of two runs side by side (compare.hpp): rows of both runs, the verdicts and
// B - A as each report gives them, and the errors for a missing report.
#include "ifom/report/compare.hpp"
#include "ifom/report/time_series.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ifom::report {
namespace {

json::Json run(const char *name, const char *table_1) {
  json::Json report;
  report["scenario"] = {{"name", name}};
  report["run_status"] = "completed";
  report["table_1"] = json::Json::parse(table_1);
  return report;
}

TEST(CompareTable1, PutsBothRunsSideBySideWithTheirDifference) {
  const json::Json a = run("three_vehicle_ifom", R"({
    "d_v1_2_margin": {"result": 2.492, "limit": 0.0, "pass": true, "unit": "m"},
    "j_v2": {"result": 0.6, "limit": 0.75, "pass": true, "unit": "m/s^3"},
    "t_k1_2": {"result": null, "limit": null, "pass": null, "unit": "s"}})");
  const json::Json b = run("three_vehicle_ifom_cacc", R"({
    "d_v1_2_margin": {"result": -0.25, "limit": 0.0, "pass": false, "unit": "m"},
    "j_v2": {"result": 0.55, "limit": 0.75, "pass": true, "unit": "m/s^3"},
    "e_2_3_ratio": {"result": 0.5, "limit": null, "pass": null, "unit": "-"}})");
  const std::string md = compare_markdown(a, "`ref`", b, "`cacc`");
  EXPECT_NE(md.find("- A = `ref`: scenario three_vehicle_ifom, run completed"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| `d_v1_2_margin` | m | 0.0 | 2.492 | pass | -0.25 | **fail** | -2.742 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| `j_v2` | m/s^3 | 0.75 | 0.6 | pass | 0.55 | pass | -0.05 |"),
            std::string::npos)
      << md;
  // Not computed in A, absent from B: no difference; B's own row comes last.
  EXPECT_NE(md.find("| `t_k1_2` | s | - | - | - | - | - | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `e_2_3_ratio` | - | - | - | - | 0.5 | - | - |"), std::string::npos) << md;
  EXPECT_LT(md.find("t_k1_2"), md.find("e_2_3_ratio"));
}

TEST(CompareTable1, ARunWithoutItsReportIsBadInputNamingTheFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ifom_compare_test";
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  std::ofstream(dir / "a" / "report.json") << R"({"table_1": {}})";
  std::ofstream(dir / "b" / "report.json") << R"({"scenario": {"name": "x"}})";
  try {
    (void)compare_runs(dir / "a", dir / "missing");
    FAIL() << "a missing report was accepted";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("missing/report.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)compare_runs(dir / "a", dir / "b"), InputError); // no table_1
  EXPECT_NE(compare_runs(dir / "a", dir / "a").find("| index |"), std::string::npos);
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace ifom::report
