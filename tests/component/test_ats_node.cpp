// Component tier: the ATS node alone over in-process DDS on its own domain. The test
// plays the plants (it writes every vehicle's state at the OC's cycle steps: simulated
// time), the OC (its route-status markers) and an operator (a forecast), and reads what
// the ATS publishes: operation commands with their markers, capacity, route-request
// markers and events.
#include "ifom/common/scenario_loader.hpp"
#include "ifom/dds/domain_lock.hpp"
#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "node/ats_node.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <future>
#include <map>
#include <thread>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ifom::dds::QosKind;

const fs::path kSource = IFOM_SOURCE_DIR;
const fs::path kScenario = kSource / "tests" / "component" / "data" / "ats_regrouping.yaml";
const fs::path kQos = kSource / "config" / "qos_profiles.xml";
constexpr auto kWait = 20s;
constexpr double kLength_m = 20.0; // the test's vehicles [m]

// What the ATS published, in arrival order.
struct Bus {
  std::map<std::string, ifom::msg::OperationCommand> orders; // the last per vehicle
  std::vector<std::uint32_t> order_markers;                  // issued_step
  std::vector<std::uint32_t> request_markers;                // request_step
  std::vector<ifom::msg::RouteRequest> requests;
  std::map<ifom::msg::Direction, ifom::msg::CapacityStatus> capacity; // the last per direction
  std::vector<ifom::msg::Event> events;
};

ifom::dds::NodeOptions ats_options(int domain) {
  ifom::dds::NodeOptions options;
  options.scenario_file = kScenario;
  options.domain_id = domain;
  options.qos_file = kQos;
  options.step_timeout_s = 5.0;
  options.startup_timeout_s = 20.0;
  return options;
}

// `partitions`: the vehicles' for what the ATS writes per vehicle (orders).
template <class PubSub, class Sample, class Into>
ifom::dds::Reader<PubSub> collect(ifom::dds::Participant &participant, const char *topic,
                                  QosKind kind, ifom::dds::Signal &signal, Into into,
                                  const std::vector<std::string> &partitions = {}) {
  return ifom::dds::Reader<PubSub>(
      participant, topic, kind,
      [&signal, into](const Sample &sample) {
        {
          std::lock_guard lock(signal.mutex());
          into(sample);
        }
        signal.notify();
      },
      partitions);
}

bool has_event(const Bus &bus, ifom::msg::EventKind kind, const std::string &text) {
  return std::any_of(bus.events.begin(), bus.events.end(), [&](const ifom::msg::Event &e) {
    return e.kind() == kind && e.text().to_string().find(text) != std::string::npos;
  });
}

// F1 = V1, V2 stand at B, P1 is parked; a forecast above the fleet's capacity comes
// after the judgment of step 0 and before that of 10 s: the ATS adds P1 to F1 as its rear, its
// orders effective 2 s later, and writes every cycle's markers.
TEST(ComponentAtsNode, AForecastAboveTheCapacityAddsTheParkedVehicleAtTheNextJudgment) {
  const auto scenario = ifom::config::load_scenario(kScenario);
  ASSERT_DOUBLE_EQ(scenario.period_s, 0.1);
  const std::uint32_t grid = scenario.interlocking_cycle_steps(); // 2 steps
  const std::uint32_t cycle = scenario.ats_cycle_steps();         // 10 steps
  ASSERT_EQ(grid, 2u);
  ASSERT_EQ(cycle, 10u);
  const std::uint32_t judgment_step = 100; // evaluation_interval_s 10 s
  const std::uint32_t lead_steps = 20;     // command_lead_s 2 s
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::ats::AtsNode node(ats_options(domain.id()), scenario, "ats");
  auto result = std::async(std::launch::async, [&] { return node.run(); });

  ifom::dds::Participant test("test.plants_oc_operator", domain.id(), kQos);
  ifom::dds::Signal signal;
  Bus bus;
  // Readers before writers: the node's first samples are durable, the readers get them.
  auto orders = collect<ifom::msg::OperationCommandPubSubType, ifom::msg::OperationCommand>(
      test, ifom::dds::kTopicOperationCommand, QosKind::durable_state, signal,
      [&bus](const ifom::msg::OperationCommand &s) {
        if (s.vehicle_id() == ifom::dds::kOrdersCompleteId) {
          bus.order_markers.push_back(s.issued_step()); // once per vehicle's writer
        } else {
          bus.orders[s.vehicle_id().to_string()] = s;
        }
      },
      ifom::dds::vehicle_ids(scenario));
  auto requests = collect<ifom::msg::RouteRequestPubSubType, ifom::msg::RouteRequest>(
      test, ifom::dds::kTopicRouteRequest, QosKind::step_data, signal,
      [&bus](const ifom::msg::RouteRequest &s) {
        if (s.route_id() == ifom::dds::kCycleCompleteId) {
          bus.request_markers.push_back(s.request_step());
        } else {
          bus.requests.push_back(s);
        }
      });
  auto capacity = collect<ifom::msg::CapacityStatusPubSubType, ifom::msg::CapacityStatus>(
      test, ifom::dds::kTopicCapacity, QosKind::durable_state, signal,
      [&bus](const ifom::msg::CapacityStatus &s) { bus.capacity[s.direction()] = s; });
  auto events = collect<ifom::msg::EventPubSubType, ifom::msg::Event>(
      test, ifom::dds::kTopicEvents, QosKind::event, signal,
      [&bus](const ifom::msg::Event &s) { bus.events.push_back(s); });
  std::vector<std::unique_ptr<ifom::dds::Writer<ifom::msg::VehicleStatePubSubType>>> states;
  for (const auto &vehicle : scenario.vehicles) {
    states.push_back(std::make_unique<ifom::dds::Writer<ifom::msg::VehicleStatePubSubType>>(
        test, ifom::dds::kTopicCycleState, QosKind::step_data, vehicle.id));
  }
  ifom::dds::Writer<ifom::msg::RouteStatusPubSubType> oc(test, ifom::dds::kTopicRouteStatus,
                                                         QosKind::step_data);
  ifom::dds::Writer<ifom::msg::PassengerFlowForecastPubSubType> operator_tool(
      test, ifom::dds::kTopicForecast, QosKind::durable_state);

  // Every grid step: the three standing vehicles, then the OC's marker of its cycle.
  const std::map<std::string, double> front_m{{"V1", 500.0}, {"V2", 481.5}, {"P1", 300.0}};
  const auto publish_step = [&](std::uint32_t step) {
    for (std::size_t i = 0; i < scenario.vehicles.size(); ++i) {
      ifom::msg::VehicleState state;
      state.vehicle_id(scenario.vehicles[i].id);
      state.step(step);
      state.sim_time_s(step * scenario.period_s);
      state.track_id("MAIN");
      state.position_m(front_m.at(scenario.vehicles[i].id));
      state.length_m(kLength_m);
      states[i]->write(state);
    }
    ifom::msg::RouteStatus marker;
    marker.route_id(ifom::dds::kCycleCompleteId);
    marker.step(step);
    marker.effective_step(step + grid);
    oc.write(marker);
  };
  const auto wait_for = [&](const std::function<bool()> &ready) {
    return signal.wait(ready, kWait) == ifom::dds::WaitResult::ready;
  };
  std::uint32_t step = 0;
  for (; step < cycle; step += grid) {
    publish_step(step);
  }
  ASSERT_TRUE(wait_for([&] { return !bus.order_markers.empty(); })) << "no orders' marker of 0";
  // The forecast after the judgment of step 0 (none in force then): taken at a cycle step
  // before the judgment of 10 s.
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (operator_tool.matched_readers() == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::yield(); // discovery of the ATS's forecast reader
  }
  ASSERT_GT(operator_tool.matched_readers(), 0) << "the ATS's forecast reader never matched";
  ifom::msg::PassengerFlowForecast forecast;
  forecast.direction(ifom::msg::DIRECTION_UP);
  forecast.sequence_number(1);
  forecast.kp(0.7); // Kc 0.418 with F1 alone, 0.627 with P1: within Kq 0.15
  forecast.issued_time_s(0.0);
  forecast.valid_from_s(0.0);
  forecast.valid_until_s(900.0);
  forecast.issuer("test");
  operator_tool.write(forecast);
  ASSERT_TRUE(operator_tool.wait_for_acknowledgments(kWait));

  for (; step < judgment_step; step += grid) {
    publish_step(step);
  }
  ASSERT_TRUE(wait_for([&] { return has_event(bus, ifom::msg::EVENT_KIND_LOG, "accepted"); }))
      << "the forecast was not taken before the judgment";
  for (; step <= scenario.final_step(); step += grid) {
    publish_step(step);
  }
  ASSERT_EQ(result.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(result.get(), ifom::dds::exit_ok);
  const std::uint32_t last_cycle = scenario.final_step() - scenario.final_step() % cycle;
  ASSERT_TRUE(wait_for([&] {
    return !bus.order_markers.empty() && bus.order_markers.back() == last_cycle &&
           !bus.request_markers.empty() && bus.request_markers.back() == last_cycle &&
           bus.orders.count("P1") == 1 && bus.orders.at("P1").revision() == 2;
  })) << "no markers of the last cycle or no new order for P1";

  Bus seen;
  {
    std::lock_guard lock(signal.mutex());
    seen = bus;
  }
  test.close(); // no callback after this: the readers may go
  const auto &p1 = seen.orders.at("P1");
  EXPECT_EQ(p1.mode(), ifom::msg::OPERATION_MODE_IFOM);
  EXPECT_EQ(p1.formation_id(), "F1");
  EXPECT_EQ(p1.position_in_formation(), 2);
  EXPECT_EQ(p1.vehicle_ahead_id(), "V2");
  EXPECT_EQ(p1.issued_step(), judgment_step);
  EXPECT_EQ(p1.effective_step(), judgment_step + lead_steps);
  const auto &v1 = seen.orders.at("V1");
  EXPECT_EQ(v1.formation_size(), 3);
  EXPECT_EQ(v1.formation_rear_id(), "P1");
  EXPECT_TRUE(seen.requests.empty()); // no vehicle runs towards S1
  EXPECT_TRUE(has_event(seen, ifom::msg::EVENT_KIND_MODE_DECISION, "up"));
  const auto &up = seen.capacity.at(ifom::msg::DIRECTION_UP);
  EXPECT_EQ(up.step(), judgment_step);
  EXPECT_DOUBLE_EQ(up.kp(), 0.7);
  EXPECT_EQ(up.vehicles_in_service(), 2); // judged before P1 joined
  // One orders' marker per cycle step, in order (the writer keeps its history).
  std::vector<std::uint32_t> cycles;
  for (std::uint32_t c = 0; c <= scenario.final_step(); c += cycle) {
    cycles.push_back(c);
  }
  EXPECT_EQ(seen.request_markers, cycles);
}

} // namespace
