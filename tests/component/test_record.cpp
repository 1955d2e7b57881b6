// The recorder and the replay (tools/record/node) over in-process DDS, and the plants'
// hold for a recorder that is behind (ifom/dds/recorder_gate.hpp): a test node
// writes vehicle states in the partitions of two vehicles and statuses in the default
// one; the recorder stores every sample with its key, step, source timestamp and writer
// GUID; the replay publishes the recording on a second domain, where readers of each
// partition get what was written there, value for value. With taps (--tap), the
// recorder reads no lock-step topic from the bus and merges the node's tap file instead.
#include "ifom/dds/domain_lock.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/recorder_gate.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "node/record_bus.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using StateWriter = ifom::dds::Writer<ifom::msg::VehicleStatePubSubType>;
using StateReader = ifom::dds::Reader<ifom::msg::VehicleStatePubSubType>;

const fs::path kQos = fs::path(IFOM_SOURCE_DIR) / "config" / "qos_profiles.xml";
constexpr int kSteps = 50;

// Polls `done` (wall time, at most 20 s): DDS delivery has no simulated clock here.
template <class F> bool eventually(F done) {
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) {
      return false;
    }
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

// A recording file of this process that does not exist yet.
fs::path fresh_recording(const std::string &name) {
  const fs::path file = fs::path(IFOM_BUILD_DIR) / "tests" / "component" /
                        (name + "-" + std::to_string(::getpid()) + ".db3");
  fs::create_directories(file.parent_path());
  fs::remove(file);
  return file;
}

ifom::msg::VehicleState state(const std::string &vehicle, std::uint32_t step) {
  ifom::msg::VehicleState s;
  s.vehicle_id(vehicle);
  s.step(step);
  s.sim_time_s(0.01 * step);
  s.position_m(3.5 * step + (vehicle == "V1" ? 0.0 : 100.0));
  s.speed_mps(0.125 * step);
  return s;
}

// The states one reader took, in order.
struct Taken {
  std::mutex mutex;
  std::vector<ifom::msg::VehicleState> states;
  void add(const ifom::msg::VehicleState &s) {
    std::lock_guard lock(mutex);
    states.push_back(s);
  }
  std::size_t size() {
    std::lock_guard lock(mutex);
    return states.size();
  }
};

// The test node: vehicle states in V1's and V2's partitions (step_data), a status
// (durable_state) in the default one.
struct TestNode {
  TestNode(const std::string &name, int domain_id)
      : node(name, domain_id, kQos),
        v1(node, ifom::dds::kTopicVehicleState, ifom::dds::QosKind::step_data, "V1"),
        v2(node, ifom::dds::kTopicVehicleState, ifom::dds::QosKind::step_data, "V2"),
        status(node, ifom::dds::kTopicSimStatus, ifom::dds::QosKind::durable_state) {}
  // kSteps states of each vehicle, then plant.V1's status of the last step
  void write_steps_then_status() {
    for (std::uint32_t k = 0; k < kSteps; ++k) {
      auto a = state("V1", k);
      auto b = state("V2", k);
      v1.write(a);
      v2.write(b);
    }
    ifom::msg::SimStatus finished;
    finished.participant("plant.V1");
    finished.step(kSteps - 1);
    status.write(finished);
  }
  ifom::dds::Participant node;
  StateWriter v1, v2;
  ifom::dds::Writer<ifom::msg::SimStatusPubSubType> status;
};

TEST(RecordReplay, RecordsEveryTopicAndReplaysIntoEachPartition) {
  const fs::path file = fresh_recording("record");
  auto domain = ifom::dds::DomainLock::acquire();
  {
    ifom::record::Writer store(file);
    ifom::record::Recorder recorder(store, domain.id(), kQos);
    TestNode node("test_node", domain.id());
    ASSERT_TRUE(eventually([&] {
      return node.v1.matched_readers() > 0 && node.v2.matched_readers() > 0 &&
             node.status.matched_readers() > 0;
    })) << "the recorder did not match the writers in every partition";
    node.write_steps_then_status();
    ASSERT_TRUE(eventually([&] { return recorder.samples() == 2 * kSteps + 1; }))
        << recorder.samples() << " samples recorded";
    recorder.close();
    node.node.close();
    EXPECT_TRUE(recorder.error().empty()) << recorder.error();
    store.close();
  }

  const ifom::record::Reader recording(file);
  const auto topics = recording.summary();
  ASSERT_EQ(topics.size(), 2U);
  EXPECT_EQ(topics[0].topic.name, "ifom/vehicle/state");
  EXPECT_EQ(topics[0].samples, static_cast<std::uint64_t>(2 * kSteps));
  EXPECT_EQ(topics[0].keys, 2U);
  EXPECT_EQ(topics[0].last_step, kSteps - 1);
  EXPECT_EQ(topics[1].topic.name, "ifom/sim/status");
  std::map<std::string, std::set<std::string>> guids_by_key;
  std::map<std::string, std::int64_t> last_time_by_key;
  recording.for_each({"ifom/vehicle/state"}, [&](const ifom::record::Sample &sample) {
    guids_by_key[sample.key].insert(sample.writer_guid);
    EXPECT_GE(sample.source_timestamp_ns, last_time_by_key[sample.key]);
    last_time_by_key[sample.key] = sample.source_timestamp_ns;
    return true;
  });
  ASSERT_EQ(guids_by_key.size(), 2U);
  EXPECT_EQ(guids_by_key["V1"].size(), 1U); // one writer per vehicle, two distinct GUIDs
  EXPECT_NE(*guids_by_key["V1"].begin(), *guids_by_key["V2"].begin());

  // Replay into a fresh domain: a reader of V2's partition only, one of both.
  auto replay_domain = ifom::dds::DomainLock::acquire();
  ifom::dds::Participant reader_node("test_reader", replay_domain.id(), kQos);
  Taken only_v2;
  Taken both;
  StateReader reader_v2(
      reader_node, ifom::dds::kTopicVehicleState, ifom::dds::QosKind::step_data,
      [&](const ifom::msg::VehicleState &s) { only_v2.add(s); }, std::vector<std::string>{"V2"});
  StateReader reader_both(
      reader_node, ifom::dds::kTopicVehicleState, ifom::dds::QosKind::step_data,
      [&](const ifom::msg::VehicleState &s) { both.add(s); }, std::vector<std::string>{"V1", "V2"});
  {
    ifom::record::Replayer replayer(replay_domain.id(), kQos);
    replayer.prepare(recording, {"ifom/vehicle/state"});
    ASSERT_TRUE(eventually([&] { return replayer.matched(1); }));
    recording.for_each({"ifom/vehicle/state"}, [&](const ifom::record::Sample &sample) {
      replayer.write(sample);
      return true;
    });
    EXPECT_TRUE(replayer.wait_for_acknowledgments(10s));
    EXPECT_EQ(replayer.written(), static_cast<std::uint64_t>(2 * kSteps));
  }
  ASSERT_TRUE(eventually([&] { return both.size() == 2 * kSteps && only_v2.size() == kSteps; }))
      << both.size() << " and " << only_v2.size() << " states replayed";
  reader_node.close();
  std::map<std::string, std::uint32_t> next_step;
  for (const auto &s : both.states) {
    const std::string vehicle = s.vehicle_id().to_string();
    const auto expected = state(vehicle, next_step[vehicle]++);
    EXPECT_EQ(s.step(), expected.step());
    EXPECT_EQ(s.position_m(), expected.position_m());
    EXPECT_EQ(s.speed_mps(), expected.speed_mps());
  }
  for (const auto &s : only_v2.states) {
    EXPECT_EQ(s.vehicle_id().to_string(), "V2");
  }
  fs::remove(file);
}

// The tap path (the launcher's --record): the node's participant appends its lock-step
// samples to its tap file; the recorder reads only the other topics over the bus and, when
// closed, merges the tap in the order of the source timestamps, then removes it.
TEST(RecordReplay, MergesTheNodesTapsInOrderOfTheirSourceTime) {
  const fs::path file = fresh_recording("record_tap");
  const fs::path tap_dir = file.string() + ".taps";
  fs::remove_all(tap_dir);
  fs::create_directories(tap_dir);
  auto domain = ifom::dds::DomainLock::acquire();
  {
    ifom::record::Writer store(file);
    ifom::record::Recorder recorder(store, domain.id(), kQos, {}, "recorder", tap_dir);
    ifom::dds::set_tap_directory(tap_dir);
    TestNode node("test_tap_node", domain.id());
    ifom::dds::set_tap_directory({});
    ASSERT_TRUE(eventually([&] { return node.status.matched_readers() > 0; }));
    ifom::msg::SimStatus running; // another instance than the last status: keep-last 1 each
    running.participant("ats");
    node.status.write(running);
    node.write_steps_then_status();
    ASSERT_TRUE(eventually([&] { return recorder.samples() == 2; }))
        << recorder.samples() << " statuses recorded";
    // no reader of the recorder's on the lock-step topic: the tap costs the writer no delivery
    EXPECT_EQ(node.v1.matched_readers(), 0);
    node.node.close(); // the node's end: its tap is complete
    recorder.close();
    EXPECT_TRUE(recorder.error().empty()) << recorder.error();
    EXPECT_EQ(recorder.tapped(), static_cast<std::uint64_t>(2 * kSteps));
    EXPECT_EQ(recorder.tap_files(), 1U);
    store.close();
  }
  EXPECT_FALSE(fs::exists(tap_dir)) << "the merged taps are removed";

  const ifom::record::Reader recording(file);
  std::int64_t last_time = 0;
  std::vector<std::string> order;
  std::map<std::string, std::uint32_t> next_step;
  std::map<std::string, std::set<std::string>> guids_by_key;
  recording.for_each({}, [&](const ifom::record::Sample &sample) {
    EXPECT_GE(sample.source_timestamp_ns, last_time) << "not in the order of source time";
    last_time = sample.source_timestamp_ns;
    order.push_back(sample.topic);
    if (sample.topic == "ifom/vehicle/state") {
      // the tapped CDR is the sample as written: it deserializes to the state of its step
      ifom::msg::VehicleStatePubSubType type;
      ifom::msg::VehicleState s;
      eprosima::fastrtps::rtps::SerializedPayload_t payload(
          static_cast<std::uint32_t>(sample.cdr.size()));
      std::copy(sample.cdr.begin(), sample.cdr.end(), payload.data);
      payload.length = static_cast<std::uint32_t>(sample.cdr.size());
      EXPECT_TRUE(type.deserialize(&payload, &s));
      const auto expected = state(sample.key, next_step[sample.key]++);
      EXPECT_EQ(s.step(), expected.step());
      EXPECT_EQ(sample.step, static_cast<std::int64_t>(expected.step()));
      EXPECT_EQ(s.position_m(), expected.position_m());
      guids_by_key[sample.key].insert(sample.writer_guid);
    }
    return true;
  });
  ASSERT_EQ(order.size(), static_cast<std::size_t>(2 * kSteps + 2));
  EXPECT_EQ(order.front(), "ifom/sim/status"); // written before the states
  EXPECT_EQ(order.back(), "ifom/sim/status");  // and after them
  EXPECT_EQ(next_step["V1"], static_cast<std::uint32_t>(kSteps));
  EXPECT_EQ(next_step["V2"], static_cast<std::uint32_t>(kSteps));
  ASSERT_EQ(guids_by_key.size(), 2U);
  EXPECT_EQ(guids_by_key["V1"].size(), 1U);
  EXPECT_NE(*guids_by_key["V1"].begin(), *guids_by_key["V2"].begin());
  fs::remove(file);
}

TEST(RecordReplay, RecorderPublishesItsProgressAndAPlantHoldsForIt) {
  const fs::path file = fresh_recording("record-gate");
  auto domain = ifom::dds::DomainLock::acquire();
  constexpr std::uint32_t kLag = 10;
  constexpr std::uint32_t kWritten = 60; // steps 0..59 of two vehicles
  ifom::record::Writer store(file);
  ifom::record::Recorder recorder(store, domain.id(), kQos);
  ifom::dds::Participant node("test_node", domain.id(), kQos);
  ifom::dds::Participant plant("test_plant", domain.id(), kQos);
  ifom::dds::RecorderGate gate(plant, kLag);
  ifom::dds::RecorderGate other(plant, kLag); // another plant, which holds only at the end
  StateWriter v1(node, ifom::dds::kTopicVehicleState, ifom::dds::QosKind::step_data, "V1");
  StateWriter v2(node, ifom::dds::kTopicVehicleState, ifom::dds::QosKind::step_data, "V2");
  ASSERT_TRUE(eventually([&] { return v1.matched_readers() > 0 && v2.matched_readers() > 0; }));
  gate.hold(kLag, 0s); // a step within the lag never waits
  EXPECT_FALSE(gate.given_up());
  for (std::uint32_t k = 0; k < kWritten; ++k) {
    auto a = state("V1", k);
    auto b = state("V2", k);
    v1.write(a);
    v2.write(b);
  }
  // The recorder has both vehicles to step 59, so it published step 49 (every 50 steps):
  // step 59 may go (59 - 10 = 49), step 60 would need step 50.
  gate.hold(59, 20s);
  EXPECT_FALSE(gate.given_up()) << "the recorder's progress of step 49 did not come";
  gate.hold(60, 200ms);
  EXPECT_TRUE(gate.given_up()) << "a recorder behind the lag held nothing";
  const auto start = std::chrono::steady_clock::now();
  gate.hold(100'000, 20s); // given up: no more holds
  EXPECT_LT(std::chrono::steady_clock::now() - start, 1s);

  recorder.close(); // FINISHED: nothing to wait for
  other.hold(100'000, 20s);
  EXPECT_FALSE(other.given_up()) << "the recorder's FINISHED did not come";
  // its own statuses are not part of the recording; nothing was lost
  EXPECT_EQ(recorder.samples(), 2U * kWritten);
  EXPECT_EQ(recorder.lost(), 0U);
  node.close();
  plant.close();
  store.close();
  fs::remove(file);
}

} // namespace
