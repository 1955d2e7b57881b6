// Overturning and ride comfort indices (ISO 2631-1) on hand-made series.
#include "ifom/report/plots.hpp"
#include "ifom/report/report.hpp"
#include "ifom/report/ride.hpp"
#include "report_test_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ifom::report {
namespace {

// ISO 2631-1:1997 Table 3 (weighting factors x 1000, rounded to three digits): W_k at
// 1 Hz 0.482 and 8 Hz 1.036; W_d at 1 Hz 1.011 and 2 Hz 0.890. The formulas of Annex A
// reproduce them to the table's rounding.
TEST(Iso2631, WeightingsMatchTheStandardsTable) {
  EXPECT_NEAR(iso2631_weight(Weighting::wk, 1.0), 0.482, 0.0015);
  EXPECT_NEAR(iso2631_weight(Weighting::wk, 8.0), 1.036, 0.0015);
  EXPECT_NEAR(iso2631_weight(Weighting::wd, 1.0), 1.011, 0.0015);
  EXPECT_NEAR(iso2631_weight(Weighting::wd, 2.0), 0.890, 0.0015);
  EXPECT_EQ(iso2631_weight(Weighting::wd, 0.0), 0.0);
}

using test::times;

// A sine of amplitude A on a DFT line (whole periods in the record) has the weighted
// r.m.s. A |W(f)| / sqrt(2); a constant (the quasi-static part) none.
TEST(Iso2631, WeightedRmsOfASineAndOfAConstant) {
  const double dt_s = 0.01;
  const std::size_t n = 2000; // 20 s, lines every 0.05 Hz
  const std::vector<double> t = times(n, dt_s);
  for (const double f_hz : {0.5, 1.0, 4.0, 8.0}) {
    std::vector<double> a(n);
    for (std::size_t i = 0; i < n; ++i) {
      a[i] = 0.3 + 0.2 * std::sin(2.0 * std::numbers::pi * f_hz * t[i]);
    }
    for (const Weighting w : {Weighting::wk, Weighting::wd}) {
      EXPECT_NEAR(weighted_rms_mps2(t, a, w), 0.2 * iso2631_weight(w, f_hz) / std::sqrt(2.0), 1e-9)
          << f_hz << " Hz";
    }
  }
  const std::vector<double> constant(n, 0.47);
  EXPECT_NEAR(weighted_rms_mps2(t, constant, Weighting::wd), 0.0, 1e-12);
  std::vector<double> uneven = t;
  uneven[5] += 0.001;
  EXPECT_THROW((void)weighted_rms_mps2(uneven, constant, Weighting::wd), std::invalid_argument);
}

TEST(Iso2631, TotalValueAndComfortReaction) {
  const std::vector<double> t = times(1000, 0.01);
  std::vector<double> x(t.size());
  std::vector<double> y(t.size());
  std::vector<double> z(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    x[i] = 0.1 * std::sin(2.0 * std::numbers::pi * 1.0 * t[i]);
    y[i] = 0.3 * std::sin(2.0 * std::numbers::pi * 2.0 * t[i]);
    z[i] = 0.4 * std::sin(2.0 * std::numbers::pi * 5.0 * t[i]);
  }
  const RideComfort r = ride_comfort(t, x, y, z);
  EXPECT_NEAR(r.longitudinal_mps2, 0.1 * iso2631_weight(Weighting::wd, 1.0) / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(r.lateral_mps2, 0.3 * iso2631_weight(Weighting::wd, 2.0) / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(r.vertical_mps2, 0.4 * iso2631_weight(Weighting::wk, 5.0) / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(r.total_mps2,
              std::sqrt(r.longitudinal_mps2 * r.longitudinal_mps2 +
                        r.lateral_mps2 * r.lateral_mps2 + r.vertical_mps2 * r.vertical_mps2),
              1e-12);
  EXPECT_EQ(comfort_reaction(0.2), "not uncomfortable");
  EXPECT_EQ(comfort_reaction(0.55), "a little uncomfortable / fairly uncomfortable");
  EXPECT_EQ(comfort_reaction(3.0), "extremely uncomfortable");
}

TEST(Overturning, MaximumWithItsTimeAndPlace) {
  const OverturningSummary s =
      summarize_overturning({0.0, 1.0, 2.0, 3.0}, {10.0, 20.0, 30.0, 40.0}, {0.1, 0.4, 0.4, 0.2});
  EXPECT_DOUBLE_EQ(s.max, 0.4);
  EXPECT_DOUBLE_EQ(s.time_s, 1.0); // first reached
  EXPECT_DOUBLE_EQ(s.position_m, 20.0);
  EXPECT_THROW((void)summarize_overturning({}, {}, {}), std::invalid_argument);
}

// With the multibody columns the vehicle's rows carry D (judged against 0.8) and the
// ride values; Fig. 10 is drawn with the limit line.
TEST(Overturning, RowsAndPicture) {
  VehicleMetrics m;
  m.vehicle_id = "V1";
  m.overturning = OverturningSummary{0.85, 12.0, 480.0};
  m.ride = RideComfort{0.1, 0.2, 0.3, 0.37, "a little uncomfortable"};
  const auto rows = index_rows(m);
  const auto d = std::find_if(rows.begin(), rows.end(),
                              [](const IndexRow &r) { return r.key == "max_overturning"; });
  ASSERT_NE(d, rows.end());
  EXPECT_EQ(judge(*d), Verdict::fail); // 0.85 > 0.8
  EXPECT_DOUBLE_EQ(*d->at_time_s, 12.0);
  const auto total = std::find_if(rows.begin(), rows.end(),
                                  [](const IndexRow &r) { return r.key == "ride_total"; });
  ASSERT_NE(total, rows.end());
  EXPECT_DOUBLE_EQ(*total->result, 0.37);

  const auto specs = plot_specs(false, true);
  const auto fig10 = std::find_if(specs.begin(), specs.end(), [](const PlotSpec &s) {
    return s.kind == PlotKind::overturning_time;
  });
  ASSERT_NE(fig10, specs.end());
  const std::string gp = plot_script(*fig10, {"V1", "V2"}, 0.75);
  EXPECT_NE(gp.find("'V1.dat' using 1:6"), std::string::npos) << gp;
  EXPECT_NE(gp.find("0.8000 with lines"), std::string::npos) << gp;
  const auto without = plot_specs(false, false);
  EXPECT_TRUE(std::none_of(without.begin(), without.end(),
                           [](const PlotSpec &s) { return s.kind == PlotKind::overturning_time; }));
}

} // namespace
} // namespace ifom::report
