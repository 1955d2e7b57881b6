// Component tier: one node at a time over in-process DDS on its own domain; the test
// plays the node's partners (a VOBC for the plant; an ATS and a plant for the VOBC).
#include "ifom/common/csv.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/common/vehicle_records.hpp"
#include "ifom/dds/domain_lock.hpp"
#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/process_faults.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "ifom/plant/plant.hpp"
#include "ifom/vobc/vobc.hpp"
#include "node/plant_node.hpp"
#include "node/recorder.hpp"
#include "node/vobc_node.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <future>
#include <thread>
#include <tuple>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ifom::dds::QosKind;

const fs::path kSource = IFOM_SOURCE_DIR;
const fs::path kScenario = kSource / "tests" / "component" / "data" / "short_one_vehicle.yaml";
const fs::path kQos = kSource / "config" / "qos_profiles.xml";
constexpr auto kWait = 20s;

ifom::dds::NodeOptions node_options(int domain, const std::string &vehicle) {
  ifom::dds::NodeOptions options;
  options.scenario_file = kScenario;
  options.vehicle_id = vehicle;
  options.domain_id = domain;
  options.qos_file = kQos;
  options.step_timeout_s = 5.0;
  options.startup_timeout_s = 20.0;
  return options;
}

// The test's own side of the bus: inboxes filled by readers.
template <class PubSub> struct Inbox {
  using Sample = typename PubSub::type;
  // Reads vehicle V1's samples: its lock-step topics are in the partition "V1".
  Inbox(ifom::dds::Participant &participant, const char *topic, QosKind kind,
        ifom::dds::Signal &signal)
      : box(signal),
        reader(
            participant, topic, kind, [this](const Sample &s) { box.put("", s.step(), s); },
            std::vector<std::string>{"V1"}) {}
  ifom::dds::StepInbox<Sample> box;
  ifom::dds::Reader<PubSub> reader;
};

// The test's OC: at every step of the OC's cycle it writes the cycle's marker (nothing
// changed in the cycle) on `writer`, before the node can need it (one cycle later);
// `partition`: V1's for a topic the OC writes per vehicle (movement authorities).
template <class PubSub> struct OcMarkers {
  OcMarkers(ifom::dds::Participant &participant, const char *topic, std::uint32_t cycle,
            const std::string &partition = {})
      : writer(participant, topic, QosKind::step_data, partition), cycle_steps(cycle) {}
  void at(std::uint32_t step) {
    if (step % cycle_steps == 0) {
      typename PubSub::type marker;
      marker.step(step);
      marker.effective_step(step + cycle_steps);
      set_key(marker);
      writer.write(marker);
    }
  }
  static void set_key(ifom::msg::SwitchState &marker) {
    marker.switch_id(ifom::dds::kCycleCompleteId);
  }
  static void set_key(ifom::msg::MovementAuthority &marker) {
    marker.vehicle_id(ifom::dds::kCycleCompleteId);
  }
  ifom::dds::Writer<PubSub> writer;
  std::uint32_t cycle_steps;
};

TEST(ComponentPlantNode, AnswersEveryCommandWithTheNextStateAsThePureCoreWould) {
  const auto scenario = ifom::config::load_scenario(kScenario);
  const auto &vehicle = scenario.vehicles.front();
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::plant::PlantNode node(node_options(domain.id(), "V1"), scenario, "plant.V1");
  auto result = std::async(std::launch::async, [&] { return node.run(); });

  ifom::dds::Participant test("test.vobc", domain.id(), kQos);
  ifom::dds::Signal signal;
  Inbox<ifom::msg::VehicleStatePubSubType> states(test, ifom::dds::kTopicVehicleState,
                                                  QosKind::step_data, signal);
  Inbox<ifom::msg::SensorDataPubSubType> sensors(test, ifom::dds::kTopicSensors, QosKind::step_data,
                                                 signal);
  ifom::dds::Writer<ifom::msg::TractionBrakeCommandPubSubType> commands(
      test, ifom::dds::kTopicCommand, QosKind::step_data, "V1");
  OcMarkers<ifom::msg::SwitchStatePubSubType> oc(test, ifom::dds::kTopicSwitchState,
                                                 scenario.interlocking_cycle_steps());

  ifom::plant::LongitudinalPlant reference(vehicle.params, vehicle.load_kg, scenario.line,
                                           scenario.environment, vehicle.initial_position_m);
  const double traction_N = 20000.0;
  const std::uint32_t final_step = scenario.final_step();
  for (std::uint32_t step = 0; step < final_step; ++step) {
    ASSERT_EQ(signal.wait([&] { return states.box.has_locked("", step); }, kWait),
              ifom::dds::WaitResult::ready)
        << "no state for step " << step;
    {
      std::lock_guard lock(signal.mutex());
      ASSERT_FALSE(states.box.has_locked("", step + 1))
          << "the plant ran ahead of its command at step " << step;
    }
    const auto state = *states.box.take("", step);
    ASSERT_EQ(signal.wait([&] { return sensors.box.has_locked("", step); }, kWait),
              ifom::dds::WaitResult::ready);
    // the VOBC's one input: the sensors with the same state inside
    EXPECT_EQ(sensors.box.take("", step)->state(), state) << "step " << step;
    EXPECT_EQ(state.position_m(), reference.state().position_m) << "step " << step;
    EXPECT_EQ(state.speed_mps(), reference.state().speed_mps) << "step " << step;
    oc.at(step);
    ifom::msg::TractionBrakeCommand command;
    command.vehicle_id("V1");
    command.step(step);
    command.traction_force_N(traction_N);
    commands.write(command);
    reference.step({traction_N, 0.0, false}, scenario.period_s);
  }
  ASSERT_EQ(result.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(result.get(), ifom::dds::exit_ok);
  EXPECT_GT(reference.state().speed_mps, 0.5) << "the vehicle should have moved";
  test.close();
}

TEST(ComponentPlantNode, HoldsTheStepWhereACycleOfTheOcTakesEffectUntilTheOcsMarker) {
  const auto scenario = ifom::config::load_scenario(kScenario);
  const std::uint32_t cycle = scenario.interlocking_cycle_steps();
  ASSERT_FALSE(scenario.line.routes.empty()); // the plant follows the switches
  auto domain = ifom::dds::DomainLock::acquire();
  auto options = node_options(domain.id(), "V1");
  options.step_timeout_s = 1.0;
  options.startup_timeout_s = 5.0; // the fault below comes within step + startup timeout
  ifom::plant::PlantNode node(options, scenario, "plant.V1");
  auto result = std::async(std::launch::async, [&] { return node.run(); });

  ifom::dds::Participant test("test.vobc_and_oc", domain.id(), kQos);
  ifom::dds::Signal signal;
  Inbox<ifom::msg::VehicleStatePubSubType> states(test, ifom::dds::kTopicVehicleState,
                                                  QosKind::step_data, signal);
  ifom::dds::Writer<ifom::msg::TractionBrakeCommandPubSubType> commands(
      test, ifom::dds::kTopicCommand, QosKind::step_data, "V1");
  OcMarkers<ifom::msg::SwitchStatePubSubType> oc(test, ifom::dds::kTopicSwitchState, cycle);
  // Commands up to step `cycle`, where the OC's cycle 0 takes effect; no marker yet.
  for (std::uint32_t step = 0; step <= cycle; ++step) {
    ifom::msg::TractionBrakeCommand command;
    command.vehicle_id("V1");
    command.step(step);
    commands.write(command);
  }
  const auto has_state = [&](std::uint32_t step) {
    return [&states, step] { return states.box.has_locked("", step); };
  };
  ASSERT_EQ(signal.wait(has_state(cycle), kWait), ifom::dds::WaitResult::ready);
  EXPECT_EQ(signal.wait(has_state(cycle + 1), 300ms), ifom::dds::WaitResult::timeout)
      << "the plant stepped past " << cycle << " without the OC's marker of cycle 0";
  oc.at(0);
  EXPECT_EQ(signal.wait(has_state(cycle + 1), kWait), ifom::dds::WaitResult::ready);
  // No command for the next step: the plant reports its VOBC.
  ASSERT_EQ(result.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(result.get(), ifom::dds::exit_fault);
  test.close();
}

TEST(ComponentPlantNode, ReportsTheSilentVobcAsAFault) {
  const auto scenario = ifom::config::load_scenario(kScenario);
  auto domain = ifom::dds::DomainLock::acquire();
  auto options = node_options(domain.id(), "V1");
  options.startup_timeout_s = 1.0;
  ifom::plant::PlantNode node(options, scenario, "plant.V1");
  EXPECT_EQ(node.run(), ifom::dds::exit_fault);
}

// The launcher's notice that the VOBC died (docs/design.md, "Faults"): with commands up
// to step k - 1, the plant applies the last one for steps k..k+d-1 and its own
// emergency brake from k+d on (d = command_deadline_s / period_s), runs to the end and
// records when (V1.fail_safe.csv).
TEST(ComponentPlantNode, AppliesTheLastCommandThenItsOwnEmergencyBrakeWhenItsVobcDied) {
  const auto scenario = ifom::config::load_scenario(kScenario);
  const auto &vehicle = scenario.vehicles.front();
  auto domain = ifom::dds::DomainLock::acquire();
  auto options = node_options(domain.id(), "V1");
  options.output_dir =
      fs::temp_directory_path() / ("ifom_component_fail_safe_" + std::to_string(domain.id()));
  fs::remove_all(options.output_dir);
  fs::create_directories(options.output_dir);
  ifom::plant::PlantNode node(options, scenario, "plant.V1");
  auto result = std::async(std::launch::async, [&] { return node.run(); });

  ifom::dds::Participant test("test.vobc_and_launcher", domain.id(), kQos);
  ifom::dds::Signal signal;
  Inbox<ifom::msg::VehicleStatePubSubType> states(test, ifom::dds::kTopicVehicleState,
                                                  QosKind::step_data, signal);
  ifom::dds::Writer<ifom::msg::TractionBrakeCommandPubSubType> commands(
      test, ifom::dds::kTopicCommand, QosKind::step_data, "V1");
  ifom::dds::Writer<ifom::msg::ProcessFaultPubSubType> notices(test, ifom::dds::kTopicProcessFault,
                                                               QosKind::durable_state);
  OcMarkers<ifom::msg::SwitchStatePubSubType> oc(test, ifom::dds::kTopicSwitchState,
                                                 scenario.interlocking_cycle_steps());
  const std::uint32_t k = 100;
  const auto d = static_cast<std::uint32_t>(
      std::lround(vehicle.params.command_deadline_s / scenario.period_s));
  const std::uint32_t final_step = scenario.final_step();
  ASSERT_LT(k + d, final_step);
  const double traction_N = 20000.0;
  for (std::uint32_t step = 0; step <= final_step; ++step) {
    ASSERT_EQ(signal.wait([&] { return states.box.has_locked("", step); }, kWait),
              ifom::dds::WaitResult::ready)
        << "no state for step " << step;
    states.box.take("", step);
    oc.at(step);
    if (step < k) {
      ifom::msg::TractionBrakeCommand command;
      command.vehicle_id("V1");
      command.step(step);
      command.traction_force_N(traction_N);
      commands.write(command);
    } else if (step == k) {
      ifom::msg::ProcessFault notice;
      notice.process("vobc.V1");
      notice.exit_status(137);
      notice.detail("exit status 137 (killed by signal 9)");
      notices.write(notice);
    }
  }
  ASSERT_EQ(result.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(result.get(), ifom::dds::exit_ok);
  test.close();

  const auto fail_safe =
      ifom::csv::read(options.output_dir / "V1.fail_safe.csv", ifom::records::kFailSafeColumns);
  ASSERT_EQ(fail_safe.size(), 1u);
  EXPECT_EQ(fail_safe.front().fields[2], std::to_string(k));
  EXPECT_EQ(fail_safe.front().fields[4], std::to_string(k + d));
  const auto record =
      ifom::csv::read(options.output_dir / "V1.csv", ifom::records::kVehicleColumns);
  ASSERT_EQ(record.size(), final_step);
  const auto field = [](std::string_view name) {
    const auto &columns = ifom::records::kVehicleColumns;
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) -
                                    columns.begin());
  };
  for (std::uint32_t step = 0; step < final_step; ++step) {
    const auto &row = record[step].fields;
    EXPECT_EQ(row[field("cmd_emergency")], step < k + d ? "0" : "1") << "step " << step;
    if (step < k + d) {
      EXPECT_EQ(std::stod(row[field("cmd_traction_N")]), traction_N) << "step " << step;
    } else {
      EXPECT_EQ(std::stod(row[field("cmd_traction_N")]), 0.0) << "step " << step;
    }
  }
  fs::remove_all(options.output_dir);
}

// The radar reads the vehicles of its set only, and the set changes at run time: the
// test plays V1's VOBC, the plants of V2 and V3 (their states every step) and the OC
// (switch markers; V1's radar set {V2} from cycle 0, {V3} from cycle 2N).
TEST(ComponentPlantNode, ReadsOnlyTheStatesOfItsRadarSetAsTheOcChangesIt) {
  const auto scenario = ifom::config::load_scenario(kSource / "tests" / "component" / "data" /
                                                    "short_three_vehicles.yaml");
  const std::uint32_t cycle = scenario.interlocking_cycle_steps();
  const std::uint32_t final_step = scenario.final_step();
  ASSERT_EQ(final_step, 6 * cycle);
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::plant::PlantNode node(node_options(domain.id(), "V1"), scenario, "plant.V1");
  auto result = std::async(std::launch::async, [&] { return node.run(); });

  ifom::dds::Participant vobc("test.vobc", domain.id(), kQos);
  ifom::dds::Signal signal;
  Inbox<ifom::msg::VehicleStatePubSubType> states(vobc, ifom::dds::kTopicVehicleState,
                                                  QosKind::step_data, signal);
  Inbox<ifom::msg::SensorDataPubSubType> sensors(vobc, ifom::dds::kTopicSensors, QosKind::step_data,
                                                 signal);
  ifom::dds::Writer<ifom::msg::TractionBrakeCommandPubSubType> commands(
      vobc, ifom::dds::kTopicCommand, QosKind::step_data, "V1");
  ifom::dds::Participant others("test.plants_and_oc", domain.id(), kQos);
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> v2(others, ifom::dds::kTopicVehicleState,
                                                          QosKind::step_data, "V2");
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> v3(others, ifom::dds::kTopicVehicleState,
                                                          QosKind::step_data, "V3");
  OcMarkers<ifom::msg::SwitchStatePubSubType> switches(others, ifom::dds::kTopicSwitchState, cycle);
  ifom::dds::Writer<ifom::msg::RadarNeighboursPubSubType> neighbours(
      others, ifom::dds::kTopicRadarNeighbours, QosKind::step_data, "V1"); // the OC's V1 writer
  const auto oc_cycle = [&](std::uint32_t step) {
    if (step % cycle != 0) {
      return;
    }
    switches.at(step);
    if (step == 0 || step == 2 * cycle) {
      ifom::msg::RadarNeighbours set;
      set.vehicle_id("V1");
      set.step(step);
      set.effective_step(step + cycle);
      set.neighbour_ids().push_back(step == 0 ? "V2" : "V3");
      neighbours.write(set);
    }
    ifom::msg::RadarNeighbours marker;
    marker.vehicle_id(ifom::dds::kCycleCompleteId);
    marker.step(step);
    marker.effective_step(step + cycle);
    neighbours.write(marker);
  };
  // V2's rear 50 m and V3's rear 120 m ahead of V1's front, both within its 200 m.
  const double front_m = scenario.vehicle("V1").initial_position_m;
  const double length_m = scenario.vehicle("V1").params.length_m;
  const auto write_others = [&](std::uint32_t step) {
    for (auto [writer, id, rear_m] :
         {std::tuple{&v2, "V2", front_m + 50.0}, std::tuple{&v3, "V3", front_m + 120.0}}) {
      ifom::msg::VehicleState state;
      state.vehicle_id(id);
      state.step(step);
      state.track_id("MAIN");
      state.position_m(rear_m + length_m);
      state.length_m(length_m);
      writer->write(state);
    }
  };
  write_others(0);
  for (std::uint32_t step = 0; step < final_step; ++step) {
    ASSERT_EQ(signal.wait([&] { return states.box.has_locked("", step); }, kWait),
              ifom::dds::WaitResult::ready)
        << "no state for step " << step;
    const auto state = *states.box.take("", step);
    ASSERT_EQ(signal.wait([&] { return sensors.box.has_locked("", step); }, kWait),
              ifom::dds::WaitResult::ready)
        << "no sensors for step " << step;
    const auto measured = *sensors.box.take("", step);
    if (step < cycle) {
      EXPECT_FALSE(measured.radar_target()) << "step " << step << ": the start set is empty";
    } else {
      const double rear_m = front_m + (step < 3 * cycle ? 50.0 : 120.0);
      ASSERT_TRUE(measured.radar_target()) << "step " << step;
      EXPECT_NEAR(measured.radar_gap_m(), rear_m - state.position_m(), 3.0) << "step " << step;
    }
    if (step == 2 * cycle) {
      EXPECT_EQ(node.radar_states_received("V3"), 0u) << "V3 is followed before it is announced";
    }
    oc_cycle(step);
    write_others(step + 1);
    ifom::msg::TractionBrakeCommand command;
    command.vehicle_id("V1");
    command.step(step);
    commands.write(command);
  }
  ASSERT_EQ(result.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(result.get(), ifom::dds::exit_ok);
  // V2 from its announcement (a replay of its history from step 0) until it leaves the
  // set at 3N, give or take the steps written ahead of the plant; V3 from 2N to the end.
  EXPECT_GE(node.radar_states_received("V2"), 3 * cycle);
  EXPECT_LE(node.radar_states_received("V2"), 3 * cycle + 3);
  EXPECT_GE(node.radar_states_received("V3"), final_step - 3 * cycle);
  others.close();
  vobc.close();
}

// With a service plan the recording ends with the mass (the ATS changes the loads).
TEST(ComponentPlantRecorder, WithAServicePlanTheMassIsTheLastColumn) {
  const fs::path file = fs::temp_directory_path() / "ifom_recorder_mass.csv";
  {
    ifom::plant::Recorder recorder(file, true);
    ifom::msg::VehicleState state;
    state.mass_kg(16560.0);
    ASSERT_TRUE(recorder.write(state, {}, {}, 0));
    ASSERT_TRUE(recorder.close());
  }
  std::ifstream in(file);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "mass_kg");
  EXPECT_EQ(row.substr(row.rfind(',') + 1), "16560");
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
  fs::remove(file);
}

TEST(ComponentPlantRecorder, AFullDiskStopsTheRecordingSayingWhatItHolds) {
  const fs::path full = "/dev/full"; // every write fails with ENOSPC
  if (!fs::exists(full)) {
    GTEST_SKIP() << "no /dev/full on this machine";
  }
  ifom::plant::Recorder recorder(full, false);
  ifom::msg::VehicleState state;
  bool written = true;
  std::uint32_t step = 0;
  for (; step < 100000 && written; ++step) { // far more than a stream's buffer
    state.step(step);
    written = recorder.write(state, {}, {}, 0);
  }
  EXPECT_FALSE(written) << "the full disk went unnoticed";
  EXPECT_NE(recorder.failure().find("cannot write /dev/full at step " + std::to_string(step - 1) +
                                    " (no space left on the device?): the recording stops"),
            std::string::npos)
      << recorder.failure();
  EXPECT_FALSE(recorder.close());
}

TEST(ComponentVobcNode, DrivesFromTheStateItIsGivenAsThePureCoreWould) {
  const auto scenario = ifom::config::load_scenario(kScenario);
  const auto &vehicle = scenario.vehicles.front();
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::vobc::VobcNode node(node_options(domain.id(), "V1"), scenario, "vobc.V1");
  auto result = std::async(std::launch::async, [&] { return node.run(); });

  ifom::dds::Participant test("test.plant_and_ats", domain.id(), kQos);
  ifom::dds::Signal signal;
  Inbox<ifom::msg::TractionBrakeCommandPubSubType> commands(test, ifom::dds::kTopicCommand,
                                                            QosKind::step_data, signal);
  ifom::dds::Writer<ifom::msg::SensorDataPubSubType> sensors(test, ifom::dds::kTopicSensors,
                                                             QosKind::step_data, "V1");
  // The ATS's and the OC's writers for V1: in its partition.
  ifom::dds::Writer<ifom::msg::OperationCommandPubSubType> orders(
      test, ifom::dds::kTopicOperationCommand, QosKind::durable_state, "V1");
  OcMarkers<ifom::msg::MovementAuthorityPubSubType> oc(test, ifom::dds::kTopicMovementAuthority,
                                                       scenario.interlocking_cycle_steps(), "V1");
  ifom::msg::OperationCommand order;
  order.vehicle_id("V1");
  order.revision(1);
  order.mode(ifom::msg::OPERATION_MODE_SVOM);
  order.profile(ifom::msg::DRIVING_PROFILE_ATO);
  order.formation_size(1);
  order.destination_station("B");
  orders.write(order);

  ifom::plant::LongitudinalPlant plant(vehicle.params, vehicle.load_kg, scenario.line,
                                       scenario.environment, vehicle.initial_position_m);
  ifom::vobc::Vobc reference(scenario.controller, vehicle.params, vehicle.load_kg, scenario.line,
                             vehicle.speed_curve, scenario.environment);
  ifom::vobc::OperationCommand reference_order;
  reference_order.revision = 1;
  reference_order.mode = ifom::vobc::OperationMode::svom;
  reference_order.profile = ifom::config::DrivingProfile::ato;
  reference_order.destination_station = "B";
  double max_traction_N = 0.0;
  for (std::uint32_t step = 0; step < scenario.final_step(); ++step) {
    const auto &s = plant.state();
    oc.at(step);
    ifom::msg::VehicleState state;
    state.vehicle_id("V1");
    state.step(step);
    state.position_m(s.position_m);
    state.speed_mps(s.speed_mps);
    state.acceleration_mps2(s.acceleration_mps2);
    ifom::msg::SensorData sensed; // the VOBC's one input from its plant: the state inside
    sensed.vehicle_id("V1");
    sensed.step(step);
    sensed.state(state);
    sensors.write(sensed);
    ASSERT_EQ(signal.wait([&] { return commands.box.has_locked("", step); }, kWait),
              ifom::dds::WaitResult::ready)
        << "no command for step " << step;
    const auto command = *commands.box.take("", step);
    ifom::vobc::VobcInputs inputs;
    inputs.sim_time_s = static_cast<double>(step) * scenario.period_s;
    inputs.own = {s.position_m, s.speed_mps, s.acceleration_mps2};
    inputs.command = reference_order;
    const auto expected = reference.update(inputs, scenario.period_s);
    EXPECT_EQ(command.traction_force_N(), expected.traction_force_N) << "step " << step;
    EXPECT_EQ(command.brake_force_N(), expected.brake_force_N) << "step " << step;
    EXPECT_EQ(command.emergency_brake(), expected.emergency_brake) << "step " << step;
    max_traction_N = std::max(max_traction_N, command.traction_force_N());
    plant.step({command.traction_force_N(), command.brake_force_N(), command.emergency_brake()},
               scenario.period_s);
  }
  ASSERT_EQ(result.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(result.get(), ifom::dds::exit_ok);
  EXPECT_GT(max_traction_N, 0.0) << "the VOBC should have asked for traction to depart";
  test.close();
}

TEST(ComponentVobcNode, ReportsTheMissingOperationCommandAsAFault) {
  const auto scenario = ifom::config::load_scenario(kScenario);
  auto domain = ifom::dds::DomainLock::acquire();
  auto options = node_options(domain.id(), "V1");
  options.startup_timeout_s = 1.0;
  ifom::vobc::VobcNode node(options, scenario, "vobc.V1");
  EXPECT_EQ(node.run(), ifom::dds::exit_fault);
}

} // namespace

namespace {

// A state of V1 at `step`, written in V1's partition.
void write_state(ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> &writer, std::uint32_t step) {
  ifom::msg::VehicleState state;
  state.vehicle_id("V1");
  state.step(step);
  state.position_m(static_cast<double>(step));
  writer.write(state);
}

TEST(ComponentFleetStates, AnObserverSkipsAStepItsWriterDroppedAVehicleDoesNot) {
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::dds::Participant plant("test.plant", domain.id(), kQos);
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> states(plant, ifom::dds::kTopicVehicleState,
                                                              QosKind::step_data, "V1");
  ifom::dds::Participant watcher("test.observer", domain.id(), kQos);
  ifom::dds::Signal signal;
  ifom::dds::FleetStates observer(watcher, signal, {"V1"}, true);
  ifom::dds::Participant radar("test.radar", domain.id(), kQos);
  ifom::dds::Signal radar_signal;
  ifom::dds::FleetStates vehicle(radar, radar_signal, {"V1"});
  // Discovery (wall time) before the first sample, as in a run.
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (states.matched_readers() < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(states.matched_readers(), 2);
  // Step 1 never comes (as when the writer's history dropped it); step 2 does.
  write_state(states, 0);
  write_state(states, 2);
  std::vector<ifom::msg::VehicleState> got;
  std::string missing;
  ASSERT_EQ(observer.wait(0, kWait, got, missing), ifom::dds::WaitResult::ready);
  ASSERT_EQ(got.size(), 1u);
  // The observer: step 1 is gone for good (step 2 is there), so it is skipped at once.
  const auto asked = std::chrono::steady_clock::now();
  EXPECT_EQ(observer.wait(1, kWait, got, missing), ifom::dds::WaitResult::ready);
  EXPECT_TRUE(got.empty());
  EXPECT_LT(std::chrono::steady_clock::now() - asked, kWait / 2) << "it waited";
  ASSERT_EQ(observer.wait(2, kWait, got, missing), ifom::dds::WaitResult::ready);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got.front().position_m(), 2.0);
  // A vehicle in the lock-step waits, and reports the silent plant at the deadline.
  ASSERT_EQ(vehicle.wait(0, kWait, got, missing), ifom::dds::WaitResult::ready);
  EXPECT_EQ(vehicle.wait(1, 300ms, got, missing), ifom::dds::WaitResult::timeout);
  EXPECT_EQ(missing, "plant.V1");
  // The fault says whether the writer is matched at all and what came from it.
  EXPECT_EQ(vehicle.delivery_text(),
            " (the reader is matched with 1 writer(s); states received: V1 2)");
  watcher.close();
  radar.close();
  plant.close();
}

} // namespace
