// Forecast schedules an operator replays: good files parse, every kind of bad line is
// refused with its line number and nothing is returned.
#include "ifom/ats/forecast_schedule.hpp"

#include <gtest/gtest.h>

namespace ifom::ats {
namespace {

std::string refusal(const std::string &text) {
  try {
    (void)parse_forecast_schedule(text, "day.csv", 1, "test");
  } catch (const ScheduleError &e) {
    return e.what();
  }
  return "accepted";
}

TEST(ForecastSchedule, ParsesHeaderCommentsAndDefaults) {
  const auto s = parse_forecast_schedule("# a day\n"
                                         "time_s,direction,kp,valid_for_s\n"
                                         "\n"
                                         "60, up, 0.3 # morning\n"
                                         "60,down,0.1,300\n"
                                         "600,up,1.25,600\n",
                                         "day.csv", 100, "planner");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].direction, "up");
  EXPECT_DOUBLE_EQ(s[0].kp, 0.3);
  EXPECT_DOUBLE_EQ(s[0].issued_time_s, 60.0);
  EXPECT_DOUBLE_EQ(s[0].valid_from_s, 60.0);
  EXPECT_DOUBLE_EQ(s[0].valid_until_s, 960.0);
  EXPECT_EQ(s[0].sequence, 100u);
  EXPECT_EQ(s[1].direction, "down");
  EXPECT_DOUBLE_EQ(s[1].valid_until_s, 360.0);
  EXPECT_EQ(s[2].sequence, 102u);
  EXPECT_EQ(s[2].issuer, "planner");
}

TEST(ForecastSchedule, RefusesBadLinesNamingTheLine) {
  EXPECT_EQ(refusal("60,up,abc\n"), "day.csv:1: kp: 'abc' is not a number");
  EXPECT_EQ(refusal("60,up,0.2\nx,up,0.2\n"), "day.csv:2: time_s: 'x' is not a number");
  EXPECT_NE(refusal("60,up,nan\n").find("day.csv:1: kp is not a finite number"), std::string::npos);
  EXPECT_NE(refusal("60,up,inf\n").find("finite"), std::string::npos);
  EXPECT_NE(refusal("60,up,-0.5\n").find("kp must be >= 0"), std::string::npos);
  EXPECT_NE(refusal("60,sideways,0.5\n").find("unknown direction 'sideways'"), std::string::npos);
  EXPECT_EQ(refusal("-1,up,0.5\n"),
            "day.csv:1: time_s: must be in [0, 86400] s (the longest run), got -1");
  EXPECT_EQ(refusal("1e300,up,0.5\n"),
            "day.csv:1: time_s: must be in [0, 86400] s (the longest run), got 1e300");
  EXPECT_NE(refusal("60,up,1e308\n").find("day.csv:1: kp 1e+308 is above the bound 100"),
            std::string::npos);
  EXPECT_EQ(refusal("60,up,0.5,1e9\n"),
            "day.csv:1: valid_for_s: must be in (0, 86400] s (the longest run), got 1e9");
  EXPECT_NE(refusal("60,up,0.5\n30,up,0.5\n").find("day.csv:2: time_s 30 is before"),
            std::string::npos);
  EXPECT_NE(refusal("60,up,0.5,0\n").find("valid_for_s"), std::string::npos);
  EXPECT_NE(refusal("60,up\n").find("expected time_s,direction,kp"), std::string::npos);
  EXPECT_NE(refusal("60,up,0.5\ntime_s,direction,kp\n").find("header after"), std::string::npos);
  EXPECT_EQ(refusal("# nothing\n"), "day.csv: no forecast in the schedule");
  // The last sequence number fits; one more line would wrap it to 0.
  EXPECT_EQ(parse_forecast_schedule("60,up,0.5\n", "day.csv", 4294967295u, "test")[0].sequence,
            4294967295u);
  try {
    (void)parse_forecast_schedule("60,up,0.5\n70,up,0.5\n", "day.csv", 4294967295u, "test");
    ADD_FAILURE() << "a wrapped sequence number accepted";
  } catch (const ScheduleError &e) {
    EXPECT_STREQ(
        e.what(),
        "day.csv:2: the sequence numbers from 4294967295 run past 4294967295 at this line");
  }
}

} // namespace
} // namespace ifom::ats
