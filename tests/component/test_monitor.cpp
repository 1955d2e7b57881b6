// Component tier: the monitor's DDS part (tools/monitor/node) on its own domain. The test
// plays the run: it writes the ATS's orders and capacity before the monitor joins (read
// reliable and transient local: the monitor must get the ones in force), then, as the
// monitor's best-effort volatile readers see only what comes after they matched, the
// plants' states at cycle steps, the participants' statuses and events until they are
// seen; the monitor's table must say what was written.
#include "ifom/common/scenario_loader.hpp"
#include "ifom/dds/domain_lock.hpp"
#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "ifom/monitor/fleet_view.hpp"
#include "node/monitor_bus.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <memory>
#include <thread>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ifom::dds::QosKind;
using ifom::dds::Writer;

const fs::path kSource = IFOM_SOURCE_DIR;
const fs::path kScenario = kSource / "tests" / "component" / "data" / "short_three_vehicles.yaml";
const fs::path kQos = kSource / "config" / "qos_profiles.xml";
constexpr auto kWait = 20s;
constexpr std::uint32_t kGrid = 20; // the OC's cycle: 0.2 s of 10 ms steps

// Polls `ready` (wall time, the middleware's delivery) until it holds or kWait passes;
// `publish` runs before every look (volatile readers see only what is written after
// they matched).
bool eventually(
    const std::function<bool()> &ready, const std::function<void()> &publish = [] {}) {
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (std::chrono::steady_clock::now() < deadline) {
    publish();
    if (ready()) {
      return true;
    }
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

ifom::msg::OperationCommand command(const std::string &id, std::uint32_t revision,
                                    ifom::msg::OperationMode mode, std::uint8_t place) {
  ifom::msg::OperationCommand c;
  c.vehicle_id(id);
  c.revision(revision);
  c.mode(mode);
  if (mode == ifom::msg::OPERATION_MODE_IFOM) {
    c.formation_id("F1");
    c.position_in_formation(place);
    c.formation_size(2);
  }
  c.destination_station("D");
  return c;
}

ifom::msg::SimStatus status(const std::string &name, ifom::msg::ParticipantState state,
                            std::uint32_t step) {
  ifom::msg::SimStatus s;
  s.participant(name);
  s.state(state);
  s.step(step);
  s.final_step(120);
  s.period_s(0.01);
  s.sim_time_s(step * 0.01);
  return s;
}

TEST(ComponentMonitor, TheTableSaysWhatTheRunWroteIncludingWhatWasInForceBeforeItJoined) {
  const auto scenario = ifom::config::load_scenario(kScenario);
  ASSERT_EQ(scenario.vehicles.size(), 3u);
  auto domain = ifom::dds::DomainLock::acquire();
  auto test = std::make_unique<ifom::dds::Participant>("test.run", domain.id(), kQos);
  // As the ATS writes them: each vehicle's in its partition, the marker in every one.
  ifom::dds::VehicleWriters<ifom::msg::OperationCommandPubSubType> orders(
      *test, ifom::dds::kTopicOperationCommand, QosKind::durable_state,
      ifom::dds::vehicle_ids(scenario));
  Writer<ifom::msg::CapacityStatusPubSubType> capacity(*test, ifom::dds::kTopicCapacity,
                                                       QosKind::durable_state);
  Writer<ifom::msg::EventPubSubType> events(*test, ifom::dds::kTopicEvents, QosKind::event);
  Writer<ifom::msg::SimStatusPubSubType> statuses(*test, ifom::dds::kTopicSimStatus,
                                                  QosKind::durable_state);
  std::vector<std::unique_ptr<Writer<ifom::msg::VehicleStatePubSubType>>> states;
  for (const auto &vehicle : scenario.vehicles) {
    states.push_back(std::make_unique<Writer<ifom::msg::VehicleStatePubSubType>>(
        *test, ifom::dds::kTopicCycleState, QosKind::step_data, vehicle.id));
  }

  // In force before the monitor joins: F1 = V1, V2; V3 alone (its second order); the
  // ATS's marker; Kp and Kc up; no forecast down.
  auto v1 = command("V1", 1, ifom::msg::OPERATION_MODE_IFOM, 0);
  auto v2 = command("V2", 1, ifom::msg::OPERATION_MODE_IFOM, 1);
  auto v3_first = command("V3", 1, ifom::msg::OPERATION_MODE_IFOM, 2);
  auto v3 = command("V3", 2, ifom::msg::OPERATION_MODE_SVOM, 0);
  auto marker = command(ifom::dds::kOrdersCompleteId, 0, ifom::msg::OPERATION_MODE_INACTIVE, 0);
  for (auto *c : {&v1, &v2, &v3_first, &v3}) {
    orders.write(*c);
  }
  orders.write_to_every_vehicle(marker);
  ifom::msg::CapacityStatus up;
  up.direction(ifom::msg::DIRECTION_UP);
  up.sim_time_s(0.0);
  up.kp(1.25);
  up.kc(0.5);
  up.kq(0.2);
  up.vehicles_in_service(3);
  up.formations(1);
  ifom::msg::CapacityStatus down = up;
  down.direction(ifom::msg::DIRECTION_DOWN);
  down.kp(-1.0); // no forecast in force
  down.kc(0.0);
  capacity.write(up);
  capacity.write(down);

  ifom::monitor::MonitorBus bus(scenario, domain.id(), kQos, 8);
  ifom::msg::Event departed;
  departed.source("ats");
  departed.sequence_number(1);
  departed.sim_time_s(0.0);
  departed.kind(ifom::msg::EVENT_KIND_DEPARTURE);
  departed.vehicle_id("V1");
  departed.text("V1 departed from A");
  ifom::msg::Event protection = departed;
  protection.source("vobc.V2");
  protection.sim_time_s(0.4);
  protection.severity(ifom::msg::EVENT_SEVERITY_WARNING);
  protection.kind(ifom::msg::EVENT_KIND_PROTECTION);
  protection.vehicle_id("V2");
  protection.text("spacing protection");
  const auto participants = ifom::monitor::run_participants(scenario);
  // The states of one cycle step (V1 between A and B, V2 on B's platform, V3 at C), the
  // step counting up, everyone running and the two events (again until seen: the
  // monitor drops an event it has).
  std::uint32_t step = 0;
  const auto publish = [&] {
    for (const auto &name : participants) {
      auto s = status(name, ifom::msg::PARTICIPANT_STATE_RUNNING, 0);
      statuses.write(s);
    }
    events.write(departed);
    events.write(protection);
    const double front_m[] = {612.5, 1790.0, 3500.0};
    const double speed_mps[] = {12.75, 0.0, 0.0};
    for (std::size_t i = 0; i < states.size(); ++i) {
      ifom::msg::VehicleState s;
      s.vehicle_id(scenario.vehicles[i].id);
      s.step(step);
      s.sim_time_s(step * scenario.period_s);
      s.track_id("MAIN");
      s.position_m(front_m[i]);
      s.speed_mps(speed_mps[i]);
      s.mass_kg(scenario.vehicles[i].params.empty_mass_kg + 1000.0 * static_cast<double>(i + 1));
      s.length_m(13.5);
      states[i]->write(s);
    }
    step += kGrid;
  };
  ASSERT_TRUE(eventually(
      [&] { return bus.unseen_vehicles().empty() && bus.latest_events().size() == 2; }, publish))
      << "the monitor did not see every vehicle's state and both events:\n"
      << bus.render();
  ASSERT_TRUE(eventually([&] {
    const auto rows = bus.rows();
    return rows[2].mode == "SVOM" && rows[1].mode == "IFOM" &&
           bus.render().find("direction    Kp") != std::string::npos;
  })) << "the orders and capacity in force did not reach the monitor:\n"
      << bus.render();

  const auto rows = bus.rows();
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].vehicle_id, "V1");
  EXPECT_EQ(rows[0].mode, "IFOM");
  EXPECT_EQ(rows[0].formation, "F1 1/2");
  EXPECT_EQ(rows[0].destination, "D");
  EXPECT_EQ(rows[0].track, "MAIN");
  EXPECT_DOUBLE_EQ(*rows[0].position_m, 612.5);
  EXPECT_EQ(rows[0].station, "-");
  EXPECT_DOUBLE_EQ(*rows[0].speed_mps, 12.75);
  EXPECT_DOUBLE_EQ(*rows[0].load_kg, 1000.0);
  EXPECT_EQ(rows[1].formation, "F1 2/2");
  EXPECT_EQ(rows[1].station, "B");
  EXPECT_DOUBLE_EQ(*rows[1].load_kg, 2000.0);
  EXPECT_EQ(rows[2].mode, "SVOM"); // revision 2
  EXPECT_EQ(rows[2].formation, "-");
  EXPECT_EQ(rows[2].station, "C");
  EXPECT_DOUBLE_EQ(*rows[2].load_kg, 3000.0);
  const auto latest = bus.latest_events();
  EXPECT_EQ(latest[0].text, "V1 departed from A");
  EXPECT_EQ(latest[1].kind, "protection");
  EXPECT_EQ(latest[1].severity, ifom::monitor::EventLine::Severity::warning);
  const std::string text = bus.render();
  EXPECT_NE(text.find("up         1.25  0.50  0.20         3           1   0.0"), std::string::npos)
      << text;
  EXPECT_NE(text.find("down          -  0.00  0.20"), std::string::npos) << text;
  EXPECT_EQ(bus.run_state().kind, ifom::monitor::RunState::Kind::running);
  EXPECT_FALSE(bus.run_left());

  // The monitor acknowledges no state, status or event: their writers never wait for it.
  EXPECT_TRUE(states[0]->wait_for_acknowledgments(0ms));
  EXPECT_TRUE(statuses.wait_for_acknowledgments(0ms));
  EXPECT_TRUE(events.wait_for_acknowledgments(0ms));

  for (const auto &name : participants) {
    auto s = status(name, ifom::msg::PARTICIPANT_STATE_FINISHED, 120);
    statuses.write(s);
  }
  EXPECT_TRUE(eventually([&] {
    return bus.run_state().kind == ifom::monitor::RunState::Kind::finished;
  })) << bus.render();
  states.clear();
  test.reset(); // the run's participant leaves the domain
  EXPECT_TRUE(eventually([&] { return bus.run_left(); })) << "the monitor did not see it leave";
}

} // namespace
