// Component tier, DDS Security (docs/design.md, "Security"): participants in one process
// with the identities of launch_scripts/make_security.sh (made into a folder of the test's
// own): a participant without a certificate sees no data and changes nothing; each
// protected topic is writable by its owner's kind alone (an operator cannot write an
// operation command, a monitor cannot write a forecast).
#include "ifom/dds/domain_lock.hpp"
#include "ifom/dds/fleet_states.hpp"
#include "ifom/dds/lockstep.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"
#include "ifom/dds/security.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ifom::dds::QosKind;
using ifom::dds::SecurityIdentity;
using ifom::dds::WaitResult;

const fs::path kSource = IFOM_SOURCE_DIR;
const fs::path kQos = kSource / "config" / "qos_profiles.xml";
// How long a sample that must not arrive is waited for (wall time; the secure sample of
// the same test arrives well within it).
constexpr auto kMustNotArrive = 2s;
constexpr auto kMustArrive = 20s;

class ComponentSecurity : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    material_ = fs::temp_directory_path() / ("ifom-security-test-" + std::to_string(::getpid()));
    const std::string command = "bash '" +
                                (kSource / "launch_scripts" / "make_security.sh").string() + "' '" +
                                material_.string() + "' --days 1 >/dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  static void TearDownTestSuite() { fs::remove_all(material_); }
  static SecurityIdentity as(const std::string &kind) { return {material_, kind}; }

  static fs::path material_;
};
fs::path ComponentSecurity::material_;

ifom::msg::VehicleState vehicle_state(const std::string &id, std::uint32_t step) {
  ifom::msg::VehicleState state;
  state.vehicle_id(id);
  state.step(step);
  return state;
}

TEST_F(ComponentSecurity, AParticipantWithoutACertificateSeesNoDataAndChangesNothing) {
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::dds::Participant plant("plant.V1", domain.id(), kQos, as("plant"));
  ifom::dds::Participant monitor("monitor", domain.id(), kQos, as("monitor"));
  ifom::dds::Participant vobc("vobc.V1", domain.id(), kQos, as("vobc"));
  ifom::dds::Participant intruder("intruder", domain.id(), kQos, std::nullopt);

  ifom::dds::Signal signal;
  int secure_states = 0, intruder_states = 0, commands = 0;
  const auto count = [&](int &counter) {
    return [&](const auto &) {
      {
        std::lock_guard lock(signal.mutex());
        ++counter;
      }
      signal.notify();
    };
  };
  const std::vector<std::string> every{ifom::dds::kEveryVehiclePartition};
  ifom::dds::Reader<ifom::msg::VehicleStatePubSubType> secure_reader(
      monitor, ifom::dds::kTopicVehicleState, QosKind::step_data, count(secure_states), every);
  ifom::dds::Reader<ifom::msg::VehicleStatePubSubType> intruder_reader(
      intruder, ifom::dds::kTopicVehicleState, QosKind::step_data, count(intruder_states), every);
  ifom::dds::Reader<ifom::msg::OperationCommandPubSubType> command_reader(
      vobc, ifom::dds::kTopicOperationCommand, QosKind::durable_state, count(commands), {"V1"});

  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> state_writer(
      plant, ifom::dds::kTopicVehicleState, QosKind::step_data, "V1");
  ifom::dds::Writer<ifom::msg::OperationCommandPubSubType> intruder_writer(
      intruder, ifom::dds::kTopicOperationCommand, QosKind::durable_state, "V1");
  auto state = vehicle_state("V1", 0);
  state_writer.write(state);
  ifom::msg::OperationCommand command;
  command.vehicle_id("V1");
  command.revision(1);
  intruder_writer.write(command);

  ASSERT_EQ(signal.wait([&] { return secure_states == 1; }, kMustArrive), WaitResult::ready)
      << "the secure monitor got no state: the material or the plugins do not work";
  EXPECT_EQ(signal.wait([&] { return intruder_states > 0 || commands > 0; }, kMustNotArrive),
            WaitResult::timeout);
  std::lock_guard lock(signal.mutex());
  EXPECT_EQ(intruder_states, 0);
  EXPECT_EQ(commands, 0);
  EXPECT_EQ(intruder_reader.matched_writers(), 0);
  EXPECT_EQ(command_reader.matched_writers(), 0);
  EXPECT_EQ(state_writer.matched_readers(), 1); // the monitor only
}

TEST_F(ComponentSecurity, ASecureRadarsSetSelectsAmongItsTargets) {
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::dds::Participant v1("plant.V1", domain.id(), kQos, as("plant"));
  ifom::dds::Participant v3("plant.V3", domain.id(), kQos, as("plant"));
  ifom::dds::Participant radar("plant.V2.radar", domain.id(), kQos, as("plant"));
  ifom::dds::Signal signal;
  ifom::dds::FleetStates others(radar, signal, {"V1", "V3"});
  others.follow({"V1"});
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> w1(v1, ifom::dds::kTopicVehicleState,
                                                          QosKind::step_data, "V1");
  ifom::dds::Writer<ifom::msg::VehicleStatePubSubType> w3(v3, ifom::dds::kTopicVehicleState,
                                                          QosKind::step_data, "V3");
  for (std::uint32_t step = 0; step < 2; ++step) {
    auto s1 = vehicle_state("V1", step);
    auto s3 = vehicle_state("V3", step);
    w1.write(s1);
    w3.write(s3);
  }
  std::vector<ifom::msg::VehicleState> states;
  std::string missing;
  ASSERT_EQ(others.wait(0, kMustArrive, states, missing), WaitResult::ready) << missing;
  ASSERT_EQ(states.size(), 1U);
  EXPECT_EQ(states.front().vehicle_id().to_string(), "V1");
  others.follow({"V1", "V3"});
  auto s1 = vehicle_state("V1", 2);
  auto s3 = vehicle_state("V3", 2);
  w1.write(s1);
  w3.write(s3);
  ASSERT_EQ(others.wait(2, kMustArrive, states, missing), WaitResult::ready) << missing;
  EXPECT_EQ(states.size(), 2U);
}

// Whether a participant of `kind` may create a writer of each protected topic.
std::map<std::string, bool> writable_by(ifom::dds::Participant &participant) {
  const auto try_writer = [&](auto make) {
    try {
      make();
      return true;
    } catch (const ifom::dds::DdsError &) {
      return false;
    }
  };
  using namespace ifom::msg;
  using ifom::dds::Writer;
  return {
      {ifom::dds::kTopicOperationCommand, try_writer([&] {
         Writer<OperationCommandPubSubType>(participant, ifom::dds::kTopicOperationCommand,
                                            QosKind::durable_state, "V1");
       })},
      {ifom::dds::kTopicCapacity, try_writer([&] {
         Writer<CapacityStatusPubSubType>(participant, ifom::dds::kTopicCapacity,
                                          QosKind::durable_state);
       })},
      {ifom::dds::kTopicSwitchState, try_writer([&] {
         Writer<SwitchStatePubSubType>(participant, ifom::dds::kTopicSwitchState,
                                       QosKind::step_data);
       })},
      {ifom::dds::kTopicMovementAuthority, try_writer([&] {
         Writer<MovementAuthorityPubSubType>(participant, ifom::dds::kTopicMovementAuthority,
                                             QosKind::step_data, "V1");
       })},
      {ifom::dds::kTopicForecast, try_writer([&] {
         Writer<PassengerFlowForecastPubSubType>(participant, ifom::dds::kTopicForecast,
                                                 QosKind::durable_state);
       })},
  };
}

TEST_F(ComponentSecurity, EachProtectedTopicIsWritableByItsOwnersKindAlone) {
  auto domain = ifom::dds::DomainLock::acquire();
  const std::map<std::string, std::string> owner{
      {ifom::dds::kTopicOperationCommand, "ats"}, {ifom::dds::kTopicCapacity, "ats"},
      {ifom::dds::kTopicSwitchState, "oc"},       {ifom::dds::kTopicMovementAuthority, "oc"},
      {ifom::dds::kTopicForecast, "operator"},
  };
  for (const char *kind : {"ats", "oc", "plant", "vobc", "operator", "monitor", "launcher"}) {
    ifom::dds::Participant participant(std::string(kind) + ".test", domain.id(), kQos, as(kind));
    for (const auto &[topic, writable] : writable_by(participant)) {
      EXPECT_EQ(writable, owner.at(topic) == kind) << kind << " writing " << topic;
    }
  }
}

TEST_F(ComponentSecurity, AnOperatorCertificateCannotWriteAnOperationCommandButAForecast) {
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::dds::Participant operator_tool("operator.forecast", domain.id(), kQos, as("operator"));
  ifom::dds::Participant ats("ats", domain.id(), kQos, as("ats"));
  EXPECT_THROW((ifom::dds::Writer<ifom::msg::OperationCommandPubSubType>(
                   operator_tool, ifom::dds::kTopicOperationCommand, QosKind::durable_state, "V1")),
               ifom::dds::DdsError);

  ifom::dds::Signal signal;
  int forecasts = 0;
  ifom::dds::Reader<ifom::msg::PassengerFlowForecastPubSubType> reader(
      ats, ifom::dds::kTopicForecast, QosKind::durable_state, [&](const auto &) {
        {
          std::lock_guard lock(signal.mutex());
          ++forecasts;
        }
        signal.notify();
      });
  ifom::dds::Writer<ifom::msg::PassengerFlowForecastPubSubType> writer(
      operator_tool, ifom::dds::kTopicForecast, QosKind::durable_state);
  ifom::msg::PassengerFlowForecast forecast;
  forecast.kp(1.2);
  writer.write(forecast);
  EXPECT_EQ(signal.wait([&] { return forecasts == 1; }, kMustArrive), WaitResult::ready);
}

TEST_F(ComponentSecurity, AMonitorCertificateCannotWriteAForecast) {
  auto domain = ifom::dds::DomainLock::acquire();
  ifom::dds::Participant monitor("monitor", domain.id(), kQos, as("monitor"));
  EXPECT_THROW((ifom::dds::Writer<ifom::msg::PassengerFlowForecastPubSubType>(
                   monitor, ifom::dds::kTopicForecast, QosKind::durable_state)),
               ifom::dds::DdsError);
  // Its own status it writes (every participant reports itself).
  EXPECT_NO_THROW((ifom::dds::Writer<ifom::msg::SimStatusPubSubType>(
      monitor, ifom::dds::kTopicSimStatus, QosKind::durable_state)));
}

TEST(ComponentSecurityKinds, AParticipantsKindIsTheFirstPartOfItsName) {
  EXPECT_EQ(ifom::dds::security_kind("ats"), "ats");
  EXPECT_EQ(ifom::dds::security_kind("plant.V1.radar"), "plant");
  EXPECT_EQ(ifom::dds::security_kind("vobc.V2.v2v"), "vobc");
  EXPECT_EQ(ifom::dds::security_kind("launcher.fault.vobc.V1"), "launcher");
  EXPECT_EQ(ifom::dds::security_kind("operator.forecast"), "operator");
  EXPECT_EQ(ifom::dds::security_kind("recorder"), "monitor");
  EXPECT_EQ(ifom::dds::security_kind("stats"), "monitor");
  EXPECT_EQ(ifom::dds::security_kind("replay"), "");
  EXPECT_EQ(ifom::dds::security_kind("atsx"), "");
}

} // namespace
