// The logger's line format and level handling.
#include "ifom/common/log.hpp"

#include <gtest/gtest.h>

namespace {

using ifom::log::Level;

TEST(Log, LineHasSimTimeParticipantAndPaddedLevel) {
  EXPECT_EQ(ifom::log::format_line(Level::info, 12.34, "vobc.V1", "text"),
            "[   12.340 s] [vobc.V1] INFO  text");
  EXPECT_EQ(ifom::log::format_line(Level::error, 0.0, "ats", "x"), "[    0.000 s] [ats] ERROR x");
}

TEST(Log, ParsesLevelNamesInAnyCase) {
  Level l = Level::info;
  EXPECT_TRUE(ifom::log::parse_level("DEBUG", l));
  EXPECT_EQ(l, Level::debug);
  EXPECT_TRUE(ifom::log::parse_level("warning", l));
  EXPECT_EQ(l, Level::warn);
  EXPECT_FALSE(ifom::log::parse_level("loud", l));
  EXPECT_EQ(l, Level::warn);
}

TEST(Log, LevelThresholdFiltersLowerLevels) {
  const Level before = ifom::log::level();
  ifom::log::set_level(Level::warn);
  EXPECT_FALSE(ifom::log::enabled(Level::info));
  EXPECT_TRUE(ifom::log::enabled(Level::warn));
  EXPECT_TRUE(ifom::log::enabled(Level::error));
  ifom::log::set_level(before);
}

} // namespace
