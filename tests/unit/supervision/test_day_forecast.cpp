// The day's forecast file (scenarios/forecasts/morning_peak.csv) and the Kp in force: the
// file's 15-minute slots per direction, a live forecast overriding them from its valid
// time until its validity ends.
#include "ifom/ats/forecast_schedule.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ifom::ats {
namespace {

using ifom::test::kSource;

ForecastBook morning() {
  const std::filesystem::path file = kSource / "scenarios/forecasts/morning_peak.csv";
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return day_forecasts(parse_forecast_schedule(text.str(), file.string(), 1, "day"), file.string());
}

Forecast live(const std::string &direction, std::uint32_t sequence, double kp, double from_s,
              double until_s) {
  return {direction, sequence, kp, from_s, from_s, until_s, "operator"};
}

TEST(DayForecast, TheMorningPeaksNear0800AndFalls) {
  const ForecastBook day = morning();
  const ForecastBook none;
  // t = 0 is 06:00: 12 slots of 900 s per direction up to 09:00 (10800 s).
  double peak_kp = 0.0;
  double peak_s = -1.0;
  for (double t = 0.0; t < 10800.0; t += 900.0) {
    const auto up = kp_in_force(day, none, Direction::up, t + 450.0);
    const auto down = kp_in_force(day, none, Direction::down, t + 450.0);
    ASSERT_TRUE(up && down) << t;
    EXPECT_LT(*down, *up) << t; // up is the peak direction
    if (*up > peak_kp) {
      peak_kp = *up;
      peak_s = t;
    }
  }
  EXPECT_EQ(peak_s, 7200.0); // the slot 08:00-08:15
  EXPECT_DOUBLE_EQ(*kp_in_force(day, none, Direction::up, 0.0), 0.30);
  EXPECT_DOUBLE_EQ(*kp_in_force(day, none, Direction::up, 10799.0), 0.60);
  EXPECT_FALSE(kp_in_force(day, none, Direction::up, 10800.0)); // 09:00: the file ends
}

TEST(DayForecast, ALiveForecastOverridesTheFileFromItsValidTime) {
  const ForecastBook day = morning();
  ForecastBook operators;
  ASSERT_EQ(operators.offer(live("up", 1, 2.0, 1000.0, 1900.0), 950.0), "");
  EXPECT_DOUBLE_EQ(*kp_in_force(day, operators, Direction::up, 999.0), 0.35); // the file
  EXPECT_DOUBLE_EQ(*kp_in_force(day, operators, Direction::up, 1000.0), 2.0);
  EXPECT_DOUBLE_EQ(*kp_in_force(day, operators, Direction::up, 1899.0), 2.0);
  EXPECT_DOUBLE_EQ(*kp_in_force(day, operators, Direction::up, 1900.0), 0.45);   // over
  EXPECT_DOUBLE_EQ(*kp_in_force(day, operators, Direction::down, 1500.0), 0.18); // the file
  // Beyond the file's end a live forecast still holds.
  ASSERT_EQ(operators.offer(live("down", 2, 0.7, 10800.0, 11700.0), 1950.0), "");
  EXPECT_DOUBLE_EQ(*kp_in_force(day, operators, Direction::down, 11000.0), 0.7);
}

TEST(DayForecast, AFileTheBookRefusesIsNamed) {
  const auto schedule = parse_forecast_schedule("0,up,5\n", "big.csv", 1, "day");
  ForecastLimits tight;
  tight.max_kp = 1.0;
  try {
    (void)day_forecasts(schedule, "big.csv", tight);
    FAIL() << "accepted";
  } catch (const ScheduleError &e) {
    EXPECT_EQ(std::string(e.what()).rfind("big.csv: forecast 1: ", 0), 0U) << e.what();
  }
}

} // namespace
} // namespace ifom::ats
