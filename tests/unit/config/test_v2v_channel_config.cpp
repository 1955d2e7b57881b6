// The scenario's v2v_channel block (load_v2v_channel.cpp, param_spec v2v_channel_spec and
// v2v_link_spec): a good block read with its link overrides, and bad ones refused naming
// the field and the problem.
#include "ifom/common/scenario_loader.hpp"
#include "loader_edit.hpp"
#include "source_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace ifom::config;
using ifom::config::test::Edit;
using ifom::test::kSource;
const std::filesystem::path formation = kSource / "scenarios/three_vehicle_ifom.yaml";

TEST(V2VChannelBlock, IsAbsentByDefault) {
  EXPECT_FALSE(load_scenario(formation).v2v_channel);
}

TEST(V2VChannelBlock, IsReadWithItsLinkOverrides) {
  const auto file = ifom::config::test::edited_copy(
      formation,
      {{"v2v_channel", "{seed: 4, loss_probability: 0.05, delay_s: 0.05, links: [{from: V2, to: "
                       "V3, delay_s: 0.1}, {from: V1, to: V2, loss_probability: 0.2}]}"}},
      "v2v_good");
  const Scenario s = load_scenario(file);
  ASSERT_TRUE(s.v2v_channel);
  const V2VChannelParams &c = *s.v2v_channel;
  EXPECT_EQ(c.seed, 4);
  EXPECT_EQ(c.link.loss_probability, 0.05);
  EXPECT_EQ(c.link.delay_s, 0.05);
  // What a link does not say it takes from the block.
  EXPECT_EQ(c.link_of("V2", "V3").loss_probability, 0.05);
  EXPECT_EQ(c.link_of("V2", "V3").delay_s, 0.1);
  EXPECT_EQ(c.link_of("V1", "V2").loss_probability, 0.2);
  EXPECT_EQ(c.link_of("V1", "V2").delay_s, 0.05);
  EXPECT_EQ(&c.link_of("V3", "V2"), &c.link); // links are directed
  std::filesystem::remove(file);
}

struct BadBlock {
  const char *name;
  const char *block;
  const char *field;
  const char *message;
};

void PrintTo(const BadBlock &c, std::ostream *os) {
  *os << c.name;
}

// clang-format off
const BadBlock bad_blocks[] = {
  {"no_seed", "{loss_probability: 0.1}", "v2v_channel.seed", "missing field"},
  {"loss_above_one", "{seed: 1, loss_probability: 1.5}", "v2v_channel.loss_probability", "must be in [0, 1], got 1.5"},
  {"negative_delay", "{seed: 1, delay_s: -0.01}", "v2v_channel.delay_s", "got -0.01"},
  {"delay_off_grid", "{seed: 1, delay_s: 0.015}", "v2v_channel.delay_s", "must be a whole number of periods"},
  {"unknown_key", "{seed: 1, los_probability: 0.1}", "v2v_channel.los_probability", "unknown field"},
  {"link_unknown_vehicle", "{seed: 1, links: [{from: V9, to: V2}]}", "v2v_channel.links[0].from", "got 'V9'"},
  {"link_to_itself", "{seed: 1, links: [{from: V2, to: V2}]}", "v2v_channel.links[0].to", "two different vehicles"},
  {"link_twice", "{seed: 1, links: [{from: V1, to: V2}, {from: V1, to: V2, delay_s: 0.02}]}", "v2v_channel.links[1].from", "given twice"},
  {"link_delay_off_grid", "{seed: 1, links: [{from: V1, to: V2, delay_s: 0.005}]}", "v2v_channel.links[0].delay_s", "whole number of periods"},
};
// clang-format on

class BadV2VChannel : public testing::TestWithParam<BadBlock> {};

TEST_P(BadV2VChannel, IsRefusedNamingTheFieldAndProblem) {
  const BadBlock &c = GetParam();
  const auto file = ifom::config::test::edited_copy(formation, {{"v2v_channel", c.block}},
                                                    std::string("v2v_") + c.name);
  try {
    (void)load_scenario(file);
    FAIL() << c.name << " was accepted";
  } catch (const ConfigError &e) {
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

std::string bad_name(const testing::TestParamInfo<BadBlock> &info) {
  return ifom::config::test::test_name(info.param.name);
}

INSTANTIATE_TEST_SUITE_P(Scenario, BadV2VChannel, testing::ValuesIn(bad_blocks), bad_name);

} // namespace
