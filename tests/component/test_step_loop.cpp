// Component tier: the lock-step skeleton's waits (ifom/dds/step_loop.hpp) over an
// in-process participant: inputs waited for in order, the first missing one named in
// the fault that the node's status carries, later waits not run.
#include "ifom/dds/domain_lock.hpp"
#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "ifom/dds/step_loop.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <unistd.h>

namespace {

using namespace std::chrono_literals;
using ifom::dds::WaitResult;

const std::filesystem::path kQos =
    std::filesystem::path(IFOM_SOURCE_DIR) / "config" / "qos_profiles.xml";

ifom::dds::NodeOptions options(int domain) {
  ifom::dds::NodeOptions o;
  o.domain_id = domain;
  o.qos_file = kQos;
  o.step_timeout_s = 0.25;
  o.startup_timeout_s = 0.5;
  // The startup window is over (input_timeout_s adds what is left of it after step 0).
  o.started = std::chrono::steady_clock::now() - std::chrono::hours(1);
  return o;
}

TEST(ComponentStepLoop, EveryInputInGivesNoExitAndRunsEveryWaitWithTheStepsTimeout) {
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::dds::Participant node("node", domain.id(), kQos);
  ifom::dds::RunReporter reporter(node, 0.01, 10);
  std::vector<double> timeouts_s;
  ifom::dds::StepWaits waits(options(domain.id()), ifom::dds::NodeRole::vehicle, 3);
  for (int i = 0; i < 3; ++i) {
    waits.then("input " + std::to_string(i), [&](auto timeout) {
      timeouts_s.push_back(timeout.count());
      return WaitResult::ready;
    });
  }
  EXPECT_TRUE(waits.ready());
  EXPECT_EQ(waits.settle(reporter), std::nullopt);
  EXPECT_EQ(timeouts_s, (std::vector<double>{0.25, 0.25, 0.25}));
  node.close();
}

TEST(ComponentStepLoop, TheFirstMissingInputIsTheFaultAndTheWaitsAfterItDoNotRun) {
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::dds::Participant node("node", domain.id(), kQos);
  ifom::dds::RunReporter reporter(node, 0.01, 10);
  ifom::dds::Participant monitor("monitor", domain.id(), kQos);
  ifom::dds::Signal signal;
  ifom::dds::LatestBox<ifom::msg::SimStatus> status(signal);
  ifom::dds::Reader<ifom::msg::SimStatusPubSubType> reader(
      monitor, ifom::dds::kTopicSimStatus, ifom::dds::QosKind::durable_state,
      [&](const ifom::msg::SimStatus &s) { status.put(s.participant().to_string(), s); });

  int later_waits = 0;
  ifom::dds::StepWaits waits(options(domain.id()), ifom::dds::NodeRole::vehicle, 0);
  waits.then("vobc.V1 (command)", [](auto) { return WaitResult::ready; })
      .then_naming([](auto, std::string &missing) {
        missing = "plant.V7";
        return WaitResult::timeout;
      })
      .then("oc (switch states)", [&](auto) {
        ++later_waits;
        return WaitResult::ready;
      });
  EXPECT_FALSE(waits.ready());
  EXPECT_EQ(waits.settle(reporter), ifom::dds::exit_fault);
  EXPECT_EQ(later_waits, 0);
  ASSERT_EQ(signal.wait(
                [&] {
                  const auto *s = status.get_locked("node");
                  return s != nullptr && s->state() == ifom::msg::PARTICIPANT_STATE_FAULT;
                },
                20s),
            WaitResult::ready);
  // Step 0 waits with the start-up timeout.
  EXPECT_EQ(status.get("node")->detail().to_string(),
            "no input for step 0 from plant.V7 within 0.5 s");
  monitor.close();
  node.close();
}

TEST(ComponentStepLoop, AStopRequestEndsTheRunAsInterruptedNotAsAFault) {
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::dds::Participant node("node", domain.id(), kQos);
  ifom::dds::RunReporter reporter(node, 0.01, 10);
  ifom::dds::StepWaits waits(options(domain.id()), ifom::dds::NodeRole::observer, 5);
  waits.then("ats", [](auto) { return WaitResult::stopped; });
  EXPECT_EQ(waits.settle(reporter), ifom::dds::exit_interrupted);
  node.close();
}

} // namespace

namespace {

// The pacer's lag bookkeeping on given time points (no sleeping): at 2 x real time a
// 10 ms step is due every 5 ms after the start.
TEST(Pacer, RecordsTheLargestLagBehindTheWallClockAndTheLateSteps) {
  ifom::dds::Pacer pacer(2.0, 0.01);
  EXPECT_TRUE(pacer.paced());
  const auto t0 = ifom::dds::Pacer::Clock::time_point{} + std::chrono::seconds(100);
  pacer.start(t0);
  EXPECT_EQ(pacer.due(4), t0 + 20ms);
  pacer.record(1, t0 + 1ms);  // early: not late
  pacer.record(2, t0 + 13ms); // due at 10 ms: 3 ms late
  pacer.record(3, t0 + 22ms); // due at 15 ms: 7 ms late, the largest
  pacer.record(4, t0 + 20ms); // exactly on time: not late
  EXPECT_EQ(pacer.recorded_steps(), 4u);
  EXPECT_EQ(pacer.late_steps(), 2u);
  EXPECT_NEAR(pacer.largest_lag_s(), 0.007, 1e-9);
  EXPECT_EQ(pacer.largest_lag_step(), 3u);
  EXPECT_FALSE(ifom::dds::Pacer(0.0, 0.01).paced());
}

// Started at step 20 (the plants start after the wayside's first cycle): step 20 is due
// at the start, step 24 20 ms later; before the start and for earlier steps nothing is
// held or recorded.
TEST(Pacer, CountsFromTheStepItStartsAt) {
  ifom::dds::Pacer pacer(2.0, 0.01);
  const auto before = ifom::dds::Pacer::Clock::now();
  pacer.hold_until_step(5); // not started: returns at once, records nothing
  EXPECT_FALSE(pacer.started());
  const auto t0 = before + std::chrono::hours(1); // far ahead: no hold can have waited
  pacer.start(t0, 20);
  EXPECT_TRUE(pacer.started());
  EXPECT_EQ(pacer.first_step(), 20u);
  EXPECT_EQ(pacer.due(20), t0);
  EXPECT_EQ(pacer.due(24), t0 + 20ms);
  pacer.hold_until_step(19); // before first_step: not held
  EXPECT_LT(ifom::dds::Pacer::Clock::now(), before + std::chrono::minutes(1));
  EXPECT_EQ(pacer.recorded_steps(), 0u);
  pacer.record(24, t0 + 23ms); // 3 ms late
  EXPECT_NEAR(pacer.largest_lag_s(), 0.003, 1e-9);
}

// A domain's shared-memory ports: Fast DDS 2.9 removes a port when the last of its
// users closes it cleanly, but a run leaves some (a launcher's one-vehicle run left 16
// of its domain's ports in /dev/shm, without lock files, so `fastdds shm clean` keeps
// them); the owner of the domain's lock removes what is left.
TEST(DomainLock, TheOwnerRemovesTheDomainsLeftSharedMemoryPorts) {
  auto domain = ifom::dds::DomainLock::acquire();
  const int first = 7400 + 250 * domain.id();
  const auto ports = [&] {
    int count = 0;
    for (int port = first; port < first + 250; ++port) {
      count += std::filesystem::exists("/dev/shm/fastrtps_port" + std::to_string(port)) ? 1 : 0;
    }
    return count;
  };
  // (acquire removed what earlier runs on the domain left)
  {
    ifom::dds::Participant node("ports", domain.id(), kQos);
    const int open = ports();
    EXPECT_GT(open, 0) << "the participant opened no shared-memory port";
    ifom::dds::remove_shared_memory_ports(domain.id());
    EXPECT_EQ(ports(), open) << "a live participant's port was removed";
  }
  // what a run leaves: a port and its mutex (the domain is this test's alone)
  for (const std::string &file :
       {"/dev/shm/fastrtps_port" + std::to_string(first + 11),
        "/dev/shm/sem.fastrtps_port" + std::to_string(first + 11) + "_mutex"}) {
    std::ofstream(file) << "left";
  }
  // the port next to the domain's range belongs to the next domain: kept
  const std::string next = "/dev/shm/fastrtps_port" + std::to_string(first + 250);
  const bool next_existed = std::filesystem::exists(next);
  EXPECT_GE(ifom::dds::remove_shared_memory_ports(domain.id()), 2);
  EXPECT_EQ(ports(), 0);
  EXPECT_EQ(std::filesystem::exists(next), next_existed);
}

TEST(DomainLock, AcquiringADomainRemovesThePortsAnEarlierOwnerLeft) {
  std::string left;
  int id = 0;
  {
    auto earlier = ifom::dds::DomainLock::acquire();
    id = earlier.id();
    earlier.share(); // a shared owner (a test with its launchers) leaves the ports as they are
    // what a run killed before its clean-up leaves (offset 249: a port no participant of
    // a small run opens)
    left = "/dev/shm/fastrtps_port" + std::to_string(7400 + 250 * id + 249);
    std::ofstream(left) << "left";
  }
  ASSERT_TRUE(std::filesystem::exists(left)) << "the shared owner removed it";
  std::optional<ifom::dds::DomainLock> again;
  try {
    again.emplace(ifom::dds::DomainLock::acquire(id, id));
  } catch (const std::runtime_error &) {
    // another test took the domain since: its acquire, after the file was made, removed it
  }
  EXPECT_FALSE(std::filesystem::exists(left));
}

// The wait beacon (lockstep.hpp; the launcher's stall rule, docs/design.md "Faults"): no
// file before the node is armed (start-up), then the file once a wait has lasted
// kBeaconAfter, gone when the wait ends; a writer's wait for acknowledgements has it
// from its start.
TEST(ComponentStepLoop, TheWaitBeaconShowsALongWaitOnceArmedAndGoesWhenItEnds) {
  const auto beacon =
      std::filesystem::temp_directory_path() / ("ifom-beacon-" + std::to_string(::getpid()));
  std::filesystem::remove(beacon);
  ifom::dds::set_wait_beacon(beacon.string());
  ifom::dds::Signal signal;
  const auto long_wait = [&signal]() { return signal.wait([] { return false; }, 1300ms); };
  EXPECT_EQ(long_wait(), WaitResult::timeout);
  EXPECT_FALSE(std::filesystem::exists(beacon)) << "not armed: no beacon";
  ifom::dds::arm_wait_beacon();
  bool done = false;
  std::thread waiter([&] { signal.wait([&] { return done; }, 10s); });
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!std::filesystem::exists(beacon) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms); // polling the file, with a deadline
  }
  EXPECT_TRUE(std::filesystem::exists(beacon)) << "a wait of more than kBeaconAfter";
  {
    std::lock_guard lock(signal.mutex());
    done = true;
  }
  signal.notify();
  waiter.join();
  EXPECT_FALSE(std::filesystem::exists(beacon)) << "the wait ended";
  {
    const ifom::dds::BeaconWait acknowledgements;
    EXPECT_TRUE(std::filesystem::exists(beacon));
  }
  EXPECT_FALSE(std::filesystem::exists(beacon));
  ifom::dds::set_wait_beacon("");
}

} // namespace
