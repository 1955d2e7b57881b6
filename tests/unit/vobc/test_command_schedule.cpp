// The VOBC node's command scheduling in the core (command_schedule.hpp): a new revision
// waits as pending until its effective step, a newer one replaces a pending one, and the
// V2V partitions follow the commands in force and pending.
#include "ifom/vobc/command_schedule.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ifom::vobc {
namespace {

ScheduledCommand order(std::uint32_t revision, std::uint32_t effective_step, OperationMode mode,
                       int position, const std::string &ahead, const std::string &rear) {
  ScheduledCommand s;
  s.effective_step = effective_step;
  s.command.revision = revision;
  s.command.mode = mode;
  s.command.position_in_formation = static_cast<std::uint8_t>(position);
  s.command.vehicle_ahead_id = ahead;
  s.command.formation_rear_id = rear;
  return s;
}

TEST(CommandSchedule, NothingBeforeTheFirstCommand) {
  CommandSchedule schedule;
  EXPECT_FALSE(schedule.advance(std::nullopt, 0));
  EXPECT_FALSE(schedule.in_force());
  EXPECT_TRUE(schedule.v2v_partitions().empty());
}

TEST(CommandSchedule, ACommandWaitsPendingUntilItsEffectiveStep) {
  CommandSchedule schedule;
  const auto first = order(1, 0, OperationMode::ifom, 1, "V1", "");
  EXPECT_TRUE(schedule.advance(first, 0)); // effective at once
  ASSERT_TRUE(schedule.in_force());
  EXPECT_EQ(schedule.in_force()->revision, 1U);
  EXPECT_FALSE(schedule.advance(first, 1)); // the same revision again: no change

  const auto split = order(2, 500, OperationMode::svom, 0, "V1", "");
  EXPECT_TRUE(schedule.advance(split, 300)); // received early: pending
  EXPECT_EQ(schedule.in_force()->revision, 1U);
  ASSERT_TRUE(schedule.pending());
  EXPECT_EQ(schedule.pending()->command.revision, 2U);
  EXPECT_FALSE(schedule.advance(split, 499));
  EXPECT_EQ(schedule.in_force()->revision, 1U);
  EXPECT_TRUE(schedule.advance(split, 500));
  EXPECT_EQ(schedule.in_force()->revision, 2U);
  EXPECT_FALSE(schedule.pending());
}

TEST(CommandSchedule, ANewerRevisionReplacesThePendingOne) {
  CommandSchedule schedule;
  (void)schedule.advance(order(1, 0, OperationMode::svom, 0, "", ""), 0);
  (void)schedule.advance(order(2, 100, OperationMode::ifom, 1, "V1", ""), 10);
  EXPECT_TRUE(schedule.advance(order(3, 200, OperationMode::ifom, 1, "V4", ""), 20));
  EXPECT_EQ(schedule.pending()->command.revision, 3U);
  EXPECT_FALSE(schedule.advance(order(3, 200, OperationMode::ifom, 1, "V4", ""), 100));
  EXPECT_EQ(schedule.in_force()->revision, 1U); // revision 2 never takes effect
  EXPECT_TRUE(schedule.advance(order(3, 200, OperationMode::ifom, 1, "V4", ""), 200));
  EXPECT_EQ(schedule.in_force()->vehicle_ahead_id, "V4");
}

TEST(CommandSchedule, TheV2VPartitionsAreThoseOfTheCommandsInForceAndPending) {
  // A follower's vehicle ahead; a leader's ahead (spacing) and its rear; inactive none.
  EXPECT_EQ(v2v_senders(order(1, 0, OperationMode::ifom, 2, "V2", "V9").command).rear, "");
  const V2VSenders leader = v2v_senders(order(1, 0, OperationMode::ifom, 0, "V0", "V3").command);
  EXPECT_EQ(leader.ahead, "V0");
  EXPECT_EQ(leader.rear, "V3");
  EXPECT_EQ(v2v_senders(order(1, 0, OperationMode::inactive, 0, "V0", "V3").command).ahead, "");

  CommandSchedule schedule;
  (void)schedule.advance(order(1, 0, OperationMode::ifom, 0, "", "V3"), 0);
  (void)schedule.advance(order(2, 50, OperationMode::ifom, 0, "", "V5"), 10);
  EXPECT_EQ(schedule.v2v_partitions(), (std::vector<std::string>{"V3", "V5"}));
  (void)schedule.advance(order(2, 50, OperationMode::ifom, 0, "", "V5"), 50);
  EXPECT_EQ(schedule.v2v_partitions(), (std::vector<std::string>{"V5"}));
  (void)schedule.advance(order(3, 60, OperationMode::ifom, 1, "V5", ""), 55);
  EXPECT_EQ(schedule.v2v_partitions(), (std::vector<std::string>{"V5"})); // once
}

} // namespace
} // namespace ifom::vobc
