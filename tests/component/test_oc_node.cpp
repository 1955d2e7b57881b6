// Component tier: the OC node alone over in-process DDS on its own domain. The test
// plays the plants (it writes every vehicle's state of each step: simulated time) and
// the ATS (route requests), and reads what the OC publishes.
#include "ifom/common/scenario_loader.hpp"
#include "ifom/dds/domain_lock.hpp"
#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "node/oc_node.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <future>
#include <thread>
#include <tuple>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ifom::dds::QosKind;

const fs::path kSource = IFOM_SOURCE_DIR;
const fs::path kScenario = kSource / "tests" / "component" / "data" / "oc_two_vehicles.yaml";
const fs::path kQos = kSource / "config" / "qos_profiles.xml";
constexpr auto kWait = 20s;
constexpr double kLength_m = 20.0; // the test's vehicles [m]

// What the OC published, in arrival order.
struct Bus {
  std::vector<ifom::msg::RouteStatus> routes;
  std::vector<ifom::msg::SwitchState> switches;
  std::vector<ifom::msg::MovementAuthority> authorities;
};

template <class PubSub, class Sample>
ifom::dds::Reader<PubSub> collect(ifom::dds::Participant &participant, const char *topic,
                                  ifom::dds::Signal &signal, std::vector<Sample> &into) {
  return ifom::dds::Reader<PubSub>(participant, topic, QosKind::durable_state,
                                   [&signal, &into](const Sample &sample) {
                                     {
                                       std::lock_guard lock(signal.mutex());
                                       into.push_back(sample);
                                     }
                                     signal.notify();
                                   });
}

using RouteRow = std::tuple<std::uint32_t, ifom::msg::RouteState, std::string, std::string>;
using SwitchRow = std::tuple<std::uint32_t, ifom::msg::SwitchPosition, bool, std::string, bool>;
using AuthorityRow = std::tuple<std::uint32_t, std::string, double>;

TEST(ComponentOcNode, SetsLocksRefusesAndReleasesRoutesAndMovesTheAuthorities) {
  const auto scenario = ifom::config::load_scenario(kScenario);
  ASSERT_DOUBLE_EQ(scenario.period_s, 0.1);
  ASSERT_DOUBLE_EQ(scenario.line.switches[0].throw_time_s, 1.0); // 10 steps
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::dds::NodeOptions options;
  options.scenario_file = kScenario;
  options.domain_id = domain.id();
  options.qos_file = kQos;
  options.step_timeout_s = 5.0;
  options.startup_timeout_s = 20.0;
  ifom::oc::OcNode node(options, scenario, "oc");
  auto result = std::async(std::launch::async, [&] { return node.run(); });

  ifom::dds::Participant test("test.plants_and_ats", domain.id(), kQos);
  ifom::dds::Signal signal;
  Bus bus;
  // Readers before writers: the node's first samples are durable, the readers get them.
  auto routes = collect<ifom::msg::RouteStatusPubSubType>(test, ifom::dds::kTopicRouteStatus,
                                                          signal, bus.routes);
  auto switches = collect<ifom::msg::SwitchStatePubSubType>(test, ifom::dds::kTopicSwitchState,
                                                            signal, bus.switches);
  auto authorities = collect<ifom::msg::MovementAuthorityPubSubType>(
      test, ifom::dds::kTopicMovementAuthority, signal, bus.authorities);
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> v1_states(
      test, ifom::dds::kTopicVehicleState, QosKind::step_data, "V1");
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> v2_states(
      test, ifom::dds::kTopicVehicleState, QosKind::step_data, "V2");
  ifom::dds::Writer<ifom::msg::RouteRequestPubSubType> requests(test, ifom::dds::kTopicRouteRequest,
                                                                QosKind::durable_state);

  // V1 stands at 600 m before S1 (700..730 m), V2 at 300 m; from step 31 V1 is in TB.
  const auto publish_step = [&](std::uint32_t step) {
    const auto write = [&](auto &writer, const char *id, const char *track, double front_m) {
      ifom::msg::VehicleState state;
      state.vehicle_id(id);
      state.step(step);
      state.sim_time_s(step * scenario.period_s);
      state.track_id(track);
      state.position_m(front_m);
      state.length_m(kLength_m);
      writer.write(state);
    };
    if (step <= 30) {
      write(v1_states, "V1", "MAIN", 600.0);
    } else {
      write(v1_states, "V1", "TB", step < 35 ? 10.0 : 25.0); // rear clear of MAIN at 35
    }
    write(v2_states, "V2", "MAIN", 300.0);
  };
  const auto wait_for = [&](const std::function<bool()> &ready) {
    return signal.wait(ready, kWait) == ifom::dds::WaitResult::ready;
  };
  // The request reaches the OC before the states of its step: the OC holds it until then.
  const auto request = [&](const char *route, const char *vehicle, std::uint32_t step) {
    const auto deadline = std::chrono::steady_clock::now() + kWait;
    while (requests.matched_readers() == 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::yield(); // discovery of the OC's reader
    }
    ASSERT_GT(requests.matched_readers(), 0) << "the OC's route request reader never matched";
    ifom::msg::RouteRequest sample;
    sample.route_id(route);
    sample.request_step(step);
    sample.vehicle_id(vehicle);
    sample.action(ifom::msg::ROUTE_ACTION_SET);
    requests.write(sample);
    ASSERT_TRUE(requests.wait_for_acknowledgments(kWait));
  };
  const auto has_route = [&](const char *route, ifom::msg::RouteState state) {
    return std::any_of(bus.routes.begin(), bus.routes.end(),
                       [&](const auto &s) { return s.route_id() == route && s.state() == state; });
  };

  publish_step(0);
  ASSERT_TRUE(wait_for([&] { return bus.authorities.size() >= 2 && !bus.switches.empty(); }))
      << "no movement authority or switch state for step 0";
  request("S1-TB", "V1", 5);
  for (std::uint32_t step = 1; step <= 20; ++step) {
    publish_step(step);
  }
  ASSERT_TRUE(wait_for([&] { return has_route("S1-TB", ifom::msg::ROUTE_STATE_SET_AND_LOCKED); }));
  request("S1-MAIN", "V2", 25); // S1 is locked for S1-TB: refused
  for (std::uint32_t step = 21; step <= 40; ++step) {
    publish_step(step);
  }
  ASSERT_TRUE(wait_for([&] {
    return has_route("S1-MAIN", ifom::msg::ROUTE_STATE_REFUSED) &&
           has_route("S1-TB", ifom::msg::ROUTE_STATE_RELEASED);
  }));
  request("S1-MAIN", "V2", 45); // S1 free again: thrown back to normal for V2
  for (std::uint32_t step = 41; step <= scenario.final_step(); ++step) {
    publish_step(step);
  }
  ASSERT_EQ(result.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(result.get(), ifom::dds::exit_ok);
  ASSERT_TRUE(
      wait_for([&] { return has_route("S1-MAIN", ifom::msg::ROUTE_STATE_SET_AND_LOCKED); }));

  Bus seen;
  {
    std::lock_guard lock(signal.mutex());
    seen = bus;
  }
  test.close(); // no callback after this: the readers may go
  std::vector<RouteRow> route_rows;
  for (const auto &s : seen.routes) {
    route_rows.emplace_back(s.step(), s.state(), s.route_id().to_string(),
                            s.vehicle_id().to_string() + " " + s.reason().to_string());
  }
  const std::vector<RouteRow> expected_routes{
      {5, ifom::msg::ROUTE_STATE_REQUESTED, "S1-TB", "V1 "},
      {15, ifom::msg::ROUTE_STATE_SET_AND_LOCKED, "S1-TB", "V1 "},
      {25, ifom::msg::ROUTE_STATE_REFUSED, "S1-MAIN",
       "V2 switch S1 is locked for route S1-TB (V1)"},
      {35, ifom::msg::ROUTE_STATE_RELEASED, "S1-TB",
       "V1 vehicle V1 passed (rear beyond 0 m on TB)"},
      {45, ifom::msg::ROUTE_STATE_REQUESTED, "S1-MAIN", "V2 "},
      {55, ifom::msg::ROUTE_STATE_SET_AND_LOCKED, "S1-MAIN", "V2 "},
  };
  EXPECT_EQ(route_rows, expected_routes);

  // S1: moving for its 1 s throw (10 steps), then locked; occupied by V1's rear while
  // V1's front is in TB (31..34); free and unlocked once V1 has passed.
  std::vector<SwitchRow> switch_rows;
  for (const auto &s : seen.switches) {
    switch_rows.emplace_back(s.step(), s.position(), s.locked(), s.locked_for_route().to_string(),
                             s.occupied());
  }
  const std::vector<SwitchRow> expected_switches{
      {0, ifom::msg::SWITCH_POSITION_NORMAL, false, "", false},
      {5, ifom::msg::SWITCH_POSITION_MOVING, false, "S1-TB", false},
      {15, ifom::msg::SWITCH_POSITION_REVERSE, true, "S1-TB", false},
      {31, ifom::msg::SWITCH_POSITION_REVERSE, true, "S1-TB", true},
      {35, ifom::msg::SWITCH_POSITION_REVERSE, false, "", false},
      {45, ifom::msg::SWITCH_POSITION_MOVING, false, "S1-MAIN", false},
      {55, ifom::msg::SWITCH_POSITION_NORMAL, true, "S1-MAIN", false},
  };
  EXPECT_EQ(switch_rows, expected_switches);

  // Authorities on change only: 2 samples per vehicle in 101 steps.
  std::vector<AuthorityRow> v1_rows;
  std::vector<AuthorityRow> v2_rows;
  for (const auto &s : seen.authorities) {
    (s.vehicle_id() == "V1" ? v1_rows : v2_rows)
        .emplace_back(s.step(), s.track_id().to_string(), s.limit_m());
  }
  EXPECT_EQ(v1_rows, (std::vector<AuthorityRow>{{0, "MAIN", 695.0}, {15, "TB", 195.0}}));
  EXPECT_EQ(v2_rows, (std::vector<AuthorityRow>{{0, "MAIN", 695.0}, {55, "MAIN", 995.0}}));
}

} // namespace
