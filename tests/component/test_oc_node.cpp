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
#include <map>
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
  std::vector<std::uint32_t> route_markers;
  std::vector<std::uint32_t> switch_markers;
  // The OC writes each vehicle's authorities and a marker per cycle in the vehicle's
  // partition: the markers by partition.
  std::map<std::string, std::vector<std::uint32_t>> authority_markers;
};

// Collects what the OC publishes on `topic` into `into`, and the steps of its cycle
// markers (the instance "*": every sample of the cycle written) into `markers`; from the
// writers in `partitions` (a vehicle's for what the OC writes per vehicle).
template <class PubSub, class Sample, class Key>
ifom::dds::Reader<PubSub> collect(ifom::dds::Participant &participant, const char *topic,
                                  ifom::dds::Signal &signal, std::vector<Sample> &into,
                                  std::vector<std::uint32_t> &markers, Key key,
                                  const std::vector<std::string> &partitions = {}) {
  return ifom::dds::Reader<PubSub>(
      participant, topic, QosKind::step_data,
      [&signal, &into, &markers, key](const Sample &sample) {
        {
          std::lock_guard lock(signal.mutex());
          if (key(sample) == ifom::dds::kCycleCompleteId) {
            markers.push_back(sample.step());
          } else {
            into.push_back(sample);
          }
        }
        signal.notify();
      },
      partitions);
}

ifom::dds::NodeOptions oc_options(const fs::path &scenario, int domain) {
  ifom::dds::NodeOptions options;
  options.scenario_file = scenario;
  options.domain_id = domain;
  options.qos_file = kQos;
  options.step_timeout_s = 5.0;
  options.startup_timeout_s = 20.0;
  return options;
}

ifom::dds::Reader<ifom::msg::SwitchStatePubSubType>
collect_switches(ifom::dds::Participant &participant, ifom::dds::Signal &signal, Bus &bus) {
  return collect<ifom::msg::SwitchStatePubSubType>(
      participant, ifom::dds::kTopicSwitchState, signal, bus.switches, bus.switch_markers,
      [](const ifom::msg::SwitchState &s) { return s.switch_id().to_string(); });
}

using RouteRow = std::tuple<std::uint32_t, ifom::msg::RouteState, std::string, std::string>;
using SwitchRow = std::tuple<std::uint32_t, ifom::msg::SwitchPosition, bool, std::string, bool>;
using AuthorityRow = std::tuple<std::uint32_t, std::string, double>;

TEST(ComponentOcNode, SetsLocksRefusesAndReleasesRoutesAndMovesTheAuthorities) {
  const auto scenario = ifom::config::load_scenario(kScenario);
  ASSERT_DOUBLE_EQ(scenario.period_s, 0.1);
  ASSERT_DOUBLE_EQ(scenario.line.switches[0].throw_time_s, 1.0); // 10 steps
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::oc::OcNode node(oc_options(kScenario, domain.id()), scenario, "oc");
  auto result = std::async(std::launch::async, [&] { return node.run(); });

  ifom::dds::Participant test("test.plants_and_ats", domain.id(), kQos);
  ifom::dds::Signal signal;
  Bus bus;
  // Readers before writers: the node's first samples are durable, the readers get them.
  auto routes = collect<ifom::msg::RouteStatusPubSubType>(
      test, ifom::dds::kTopicRouteStatus, signal, bus.routes, bus.route_markers,
      [](const ifom::msg::RouteStatus &s) { return s.route_id().to_string(); });
  auto switches = collect_switches(test, signal, bus);
  const auto authority_key = [](const ifom::msg::MovementAuthority &s) {
    return s.vehicle_id().to_string();
  };
  auto v1_authorities = collect<ifom::msg::MovementAuthorityPubSubType>(
      test, ifom::dds::kTopicMovementAuthority, signal, bus.authorities,
      bus.authority_markers["V1"], authority_key, {"V1"});
  auto v2_authorities = collect<ifom::msg::MovementAuthorityPubSubType>(
      test, ifom::dds::kTopicMovementAuthority, signal, bus.authorities,
      bus.authority_markers["V2"], authority_key, {"V2"});
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> v1_states(test, ifom::dds::kTopicCycleState,
                                                                 QosKind::step_data, "V1");
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> v2_states(test, ifom::dds::kTopicCycleState,
                                                                 QosKind::step_data, "V2");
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
  const std::uint32_t last_cycle = scenario.final_step() - scenario.final_step() % 2;
  ASSERT_TRUE(wait_for([&] {
    for (const auto *markers : {&bus.route_markers, &bus.switch_markers,
                                &bus.authority_markers["V1"], &bus.authority_markers["V2"]}) {
      if (markers->empty() || markers->back() != last_cycle) {
        return false;
      }
    }
    return true;
  })) << "no marker of the last cycle";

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
  // The OC runs every 2 steps (interlocking_cycle_s 0.2 s of 0.1 s steps): a request of
  // step 5 is handled in the cycle of step 6, V1's rear clear at step 35 is seen at 36.
  const std::vector<RouteRow> expected_routes{
      {6, ifom::msg::ROUTE_STATE_REQUESTED, "S1-TB", "V1 "},
      {16, ifom::msg::ROUTE_STATE_SET_AND_LOCKED, "S1-TB", "V1 "},
      {26, ifom::msg::ROUTE_STATE_REFUSED, "S1-MAIN",
       "V2 switch S1 is locked for route S1-TB (V1)"},
      {36, ifom::msg::ROUTE_STATE_RELEASED, "S1-TB",
       "V1 vehicle V1 passed (rear beyond 0 m on TB)"},
      {46, ifom::msg::ROUTE_STATE_REQUESTED, "S1-MAIN", "V2 "},
      {56, ifom::msg::ROUTE_STATE_SET_AND_LOCKED, "S1-MAIN", "V2 "},
  };
  EXPECT_EQ(route_rows, expected_routes);

  // S1: moving for its 1 s throw (5 cycles), then locked; occupied by V1's rear while
  // V1's front is in TB (31..34, the cycles of 32 and 34); free and unlocked once V1 has
  // passed.
  std::vector<SwitchRow> switch_rows;
  for (const auto &s : seen.switches) {
    switch_rows.emplace_back(s.step(), s.position(), s.locked(), s.locked_for_route().to_string(),
                             s.occupied());
  }
  const std::vector<SwitchRow> expected_switches{
      {0, ifom::msg::SWITCH_POSITION_NORMAL, false, "", false},
      {6, ifom::msg::SWITCH_POSITION_MOVING, false, "S1-TB", false},
      {16, ifom::msg::SWITCH_POSITION_REVERSE, true, "S1-TB", false},
      {32, ifom::msg::SWITCH_POSITION_REVERSE, true, "S1-TB", true},
      {36, ifom::msg::SWITCH_POSITION_REVERSE, false, "", false},
      {46, ifom::msg::SWITCH_POSITION_MOVING, false, "S1-MAIN", false},
      {56, ifom::msg::SWITCH_POSITION_NORMAL, true, "S1-MAIN", false},
  };
  EXPECT_EQ(switch_rows, expected_switches);

  // Authorities on change only: 2 samples per vehicle in 51 cycles.
  std::vector<AuthorityRow> v1_rows;
  std::vector<AuthorityRow> v2_rows;
  for (const auto &s : seen.authorities) {
    (s.vehicle_id() == "V1" ? v1_rows : v2_rows)
        .emplace_back(s.step(), s.track_id().to_string(), s.limit_m());
  }
  EXPECT_EQ(v1_rows, (std::vector<AuthorityRow>{{0, "MAIN", 695.0}, {16, "TB", 195.0}}));
  EXPECT_EQ(v2_rows, (std::vector<AuthorityRow>{{0, "MAIN", 695.0}, {56, "MAIN", 995.0}}));

  // Every output holds from the next cycle on; every cycle (steps 0, 2, ..., 100) ends
  // with its marker on each topic.
  const auto next_cycle = [](const auto &samples) {
    return std::all_of(samples.begin(), samples.end(),
                       [](const auto &x) { return x.effective_step() == x.step() + 2; });
  };
  EXPECT_TRUE(next_cycle(seen.routes));
  EXPECT_TRUE(next_cycle(seen.switches));
  EXPECT_TRUE(next_cycle(seen.authorities));
  std::vector<std::uint32_t> cycles;
  for (std::uint32_t step = 0; step <= scenario.final_step(); step += 2) {
    cycles.push_back(step);
  }
  EXPECT_EQ(seen.route_markers, cycles);
  EXPECT_EQ(seen.switch_markers, cycles);
  EXPECT_EQ(seen.authority_markers.at("V1"), cycles);
  EXPECT_EQ(seen.authority_markers.at("V2"), cycles);
}

// With supervision the ATS writes its requests at its cycle steps, then a marker; the
// OC handles a cycle only once it has the marker of the ATS's last cycle step.
TEST(ComponentOcNode, HandlesACycleOnlyWithTheAtsMarkerOfItsRequests) {
  const fs::path file =
      kSource / "tests" / "component" / "data" / "oc_two_vehicles_supervised.yaml";
  const auto scenario = ifom::config::load_scenario(file);
  ASSERT_EQ(scenario.ats_cycle_steps(), 10u);
  ASSERT_EQ(scenario.interlocking_cycle_steps(), 2u);
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::oc::OcNode node(oc_options(file, domain.id()), scenario, "oc");
  auto result = std::async(std::launch::async, [&] { return node.run(); });

  ifom::dds::Participant test("test.plants_and_ats", domain.id(), kQos);
  ifom::dds::Signal signal;
  Bus bus;
  auto switches = collect_switches(test, signal, bus);
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> v1_states(test, ifom::dds::kTopicCycleState,
                                                                 QosKind::step_data, "V1");
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> v2_states(test, ifom::dds::kTopicCycleState,
                                                                 QosKind::step_data, "V2");
  ifom::dds::Writer<ifom::msg::RouteRequestPubSubType> requests(test, ifom::dds::kTopicRouteRequest,
                                                                QosKind::step_data);
  const auto write_states = [&](std::uint32_t step) {
    for (auto *writer : {&v1_states, &v2_states}) {
      ifom::msg::VehicleState state;
      state.vehicle_id(writer == &v1_states ? "V1" : "V2");
      state.step(step);
      state.track_id("MAIN");
      state.position_m(writer == &v1_states ? 600.0 : 300.0);
      state.length_m(kLength_m);
      writer->write(state);
    }
  };
  const auto cycles_done = [&](std::size_t count) {
    return [&bus, count] { return bus.switch_markers.size() >= count; };
  };
  const auto ats_marker = [&](std::uint32_t step) {
    ifom::msg::RouteRequest marker;
    marker.route_id(ifom::dds::kCycleCompleteId);
    marker.request_step(step);
    requests.write(marker);
  };
  for (std::uint32_t step = 0; step <= 10; ++step) {
    write_states(step);
  }
  EXPECT_EQ(signal.wait(cycles_done(1), 300ms), ifom::dds::WaitResult::timeout)
      << "the OC ran its cycle 0 without the ATS's marker of step 0";
  ats_marker(0);
  // Cycles 0..8 (the ATS's step 0 covers them), not cycle 10 (it needs the marker of 10).
  ASSERT_EQ(signal.wait(cycles_done(5), kWait), ifom::dds::WaitResult::ready);
  EXPECT_EQ(signal.wait(cycles_done(6), 300ms), ifom::dds::WaitResult::timeout)
      << "the OC ran its cycle 10 without the ATS's marker of step 10";
  // A request of step 10, then the marker: handled in the cycle of step 10.
  ifom::msg::RouteRequest request;
  request.route_id("S1-TB");
  request.request_step(10);
  request.vehicle_id("V1");
  request.action(ifom::msg::ROUTE_ACTION_SET);
  requests.write(request);
  for (std::uint32_t step = 10; step <= scenario.final_step(); step += 10) {
    ats_marker(step);
  }
  for (std::uint32_t step = 11; step <= scenario.final_step(); ++step) {
    write_states(step);
  }
  ASSERT_EQ(result.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(result.get(), ifom::dds::exit_ok);
  ASSERT_TRUE(signal.wait(cycles_done(scenario.final_step() / 2 + 1), kWait) ==
              ifom::dds::WaitResult::ready);
  std::vector<ifom::msg::SwitchState> seen;
  {
    std::lock_guard lock(signal.mutex());
    seen = bus.switches;
  }
  test.close();
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(seen[0].step(), 0u);
  EXPECT_EQ(seen[1].step(), 10u) << "S1 starts moving in the cycle of the request's step";
  EXPECT_EQ(seen[1].position(), ifom::msg::SWITCH_POSITION_MOVING);
  EXPECT_EQ(seen[1].effective_step(), 12u);
}

} // namespace

namespace {

using NeighbourRow = std::tuple<std::uint32_t, std::string, std::vector<std::string>>;

// The radar sets: every vehicle's at cycle 0, then only the changed ones, each from the
// states of its cycle and holding from the next cycle; a marker every cycle.
TEST(ComponentOcNode, PublishesTheRadarSetsOfCycle0AndThenTheChangedOnes) {
  const auto scenario = ifom::config::load_scenario(kScenario);
  ASSERT_EQ(scenario.interlocking_cycle_steps(), 2u);
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::oc::OcNode node(oc_options(kScenario, domain.id()), scenario, "oc");
  auto result = std::async(std::launch::async, [&] { return node.run(); });

  ifom::dds::Participant test("test.plants", domain.id(), kQos);
  ifom::dds::Signal signal;
  std::vector<ifom::msg::RadarNeighbours> sets;
  // The OC writes each vehicle's set and a marker per cycle in the vehicle's partition.
  std::vector<std::uint32_t> v1_markers;
  std::vector<std::uint32_t> v2_markers;
  const auto key = [](const ifom::msg::RadarNeighbours &s) { return s.vehicle_id().to_string(); };
  auto v1_reader = collect<ifom::msg::RadarNeighboursPubSubType>(
      test, ifom::dds::kTopicRadarNeighbours, signal, sets, v1_markers, key, {"V1"});
  auto v2_reader = collect<ifom::msg::RadarNeighboursPubSubType>(
      test, ifom::dds::kTopicRadarNeighbours, signal, sets, v2_markers, key, {"V2"});
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> v1_states(test, ifom::dds::kTopicCycleState,
                                                                 QosKind::step_data, "V1");
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> v2_states(test, ifom::dds::kTopicCycleState,
                                                                 QosKind::step_data, "V2");
  // V1 at 600 m (rear 580 m). V2 at 300 m: 280 m behind V1's rear, beyond its 200 m
  // radar; from step 20 at 450 m (130 m); from step 40 V1 is at 900 m (430 m ahead).
  const auto write = [&](auto &writer, const char *id, std::uint32_t step, double front_m) {
    ifom::msg::VehicleState state;
    state.vehicle_id(id);
    state.step(step);
    state.track_id("MAIN");
    state.position_m(front_m);
    state.length_m(kLength_m);
    writer.write(state);
  };
  // The OC may finish before a reader that has not matched its writer yet gets a sample.
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while ((v1_reader.matched_writers() == 0 || v2_reader.matched_writers() == 0) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::yield(); // discovery of the OC's radar writers
  }
  ASSERT_GT(v1_reader.matched_writers(), 0) << "the OC's radar set writer of V1 never matched";
  ASSERT_GT(v2_reader.matched_writers(), 0) << "the OC's radar set writer of V2 never matched";
  // Matched on the readers' side is not matched on the writers' (a lost discovery
  // message is repeated only at the next heartbeat): the OC would finish, its writers
  // never having known the readers (seen once in CI). So the states of step 0 first, and
  // the rest only when cycle 0's markers are in.
  const std::uint32_t final_step = scenario.final_step();
  for (std::uint32_t step = 0; step <= final_step; ++step) {
    write(v1_states, "V1", step, step < 40 ? 600.0 : 900.0);
    write(v2_states, "V2", step, step < 20 ? 300.0 : 450.0);
    if (step == 0) {
      ASSERT_EQ(signal.wait([&] { return !v1_markers.empty() && !v2_markers.empty(); }, kWait),
                ifom::dds::WaitResult::ready)
          << "no radar set of cycle 0 reached the readers";
    }
  }
  ASSERT_EQ(result.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(result.get(), ifom::dds::exit_ok);
  std::lock_guard lock(signal.mutex());
  std::vector<NeighbourRow> rows;
  for (const auto &s : sets) {
    EXPECT_EQ(s.effective_step(), s.step() + 2);
    std::vector<std::string> ids;
    for (const auto &id : s.neighbour_ids()) {
      ids.push_back(id.to_string());
    }
    rows.emplace_back(s.step(), s.vehicle_id().to_string(), ids);
  }
  std::sort(rows.begin(), rows.end()); // two readers: no order between V1's and V2's
  using Ids = std::vector<std::string>;
  EXPECT_EQ(rows,
            (std::vector<NeighbourRow>{
                {0, "V1", Ids{}}, {0, "V2", Ids{}}, {20, "V2", Ids{"V1"}}, {40, "V2", Ids{}}}));
  std::vector<std::uint32_t> cycles;
  for (std::uint32_t step = 0; step <= final_step; step += 2) {
    cycles.push_back(step);
  }
  EXPECT_EQ(v1_markers, cycles);
  EXPECT_EQ(v2_markers, cycles);
  test.close();
}

} // namespace
