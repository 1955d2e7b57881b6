// ifom_fastdds_state_publisher: publishes VehicleState samples on ifom/vehicle/state
// exactly as the plant does (type ifom::msg::VehicleState from fastddsgen -typeobject,
// QoS profile step_data_writer), for the interoperability check with a foreign reader.
//
//   ifom_fastdds_state_publisher --domain N [--samples N] [--qos FILE]
//
// Waits up to 10 s for a matched reader, writes --samples samples alternating between
// vehicles V1 and V2 (step k goes to vehicle V1 when k is even, V2 when odd; the
// values are a function of k: position_m = 10 k + 0.5, speed_mps = 0.25 k), then
// waits (--ack-timeout, 10 s) for every sample to be acknowledged. Exit 0 on success.

#include "ifom/common/cli.hpp"

#include <ifom/msg/ifom.h>
#include <ifom/msg/ifomPubSubTypes.h>
#include <ifom/msg/ifomTypeObject.h>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastrtps/types/TypeObjectFactory.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#ifndef IFOM_QOS_PROFILES
#error "IFOM_QOS_PROFILES must name the QoS profile XML file"
#endif

namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

// What the writer announces in its discovery data (SEDP).
enum class TypeInfo {
  kFull,   // TypeInformation (XTypes 1.3, PID 0x75) and TypeObject: as our nodes do
  kObject, // TypeObject only (PID 0x72), no TypeInformation
  kNone    // type name only
};

struct Options {
  TypeInfo typeinfo = TypeInfo::kObject;
  uint32_t domain = 0;
  uint32_t samples = 10;
  uint32_t ack_timeout_s = 10;
  std::string topic = "ifom/vehicle/state";
  std::string qos_file = IFOM_QOS_PROFILES;
};

// Reads the command line into `opt`; an exit status instead when the program should end
// (0 after --help or --version; 1 for a bad command line, printed).
std::optional<int> parse_options(int argc, char **argv, Options &opt) {
  ifom::cli::CommandLine command_line(
      "ifom_fastdds_state_publisher",
      "Publishes VehicleState samples (V1/V2, step 0..N-1) with step_data_writer: position_m = "
      "10 * step + 0.5, speed_mps = 0.25 * step.\n"
      "Prints 'TYPEINFO local type_object=yes|no type_information=yes|no' on stdout. Exit "
      "status 0 on success, 1 otherwise.");
  CLI::App &app = command_line.app();
  int domain = 0;
  command_line.add_domain(domain);
  command_line.add_integer("--samples", opt.samples, "samples written (default 10)")
      ->type_name("N");
  command_line
      .add_integer("--ack-timeout", opt.ack_timeout_s,
                   "seconds to wait for acknowledgments (default 10)")
      ->type_name("S");
  app.add_option("--topic", opt.topic, "topic name (default ifom/vehicle/state)")
      ->type_name("NAME");
  app.add_option("--qos", opt.qos_file,
                 std::string("QoS profile XML (default ") + IFOM_QOS_PROFILES + ")")
      ->type_name("FILE");
  app.add_option("--typeinfo", opt.typeinfo,
                 "what discovery announces: full (TypeInformation + TypeObject), object "
                 "(TypeObject only, as the simulator's nodes; default), none (type name only)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, TypeInfo>{
          {"full", TypeInfo::kFull}, {"object", TypeInfo::kObject}, {"none", TypeInfo::kNone}}))
      ->type_name("MODE");
  if (const auto status = command_line.parse(argc, argv, 1)) {
    return status;
  }
  opt.domain = static_cast<uint32_t>(domain);
  return std::nullopt;
}

ifom::msg::VehicleState make_sample(uint32_t k) {
  ifom::msg::VehicleState s;
  s.vehicle_id(k % 2 == 0 ? "V1" : "V2");
  s.step(k);
  s.sim_time_s(0.01 * k);
  s.track_id("T-UP");
  s.position_m(10.0 * k + 0.5);
  s.speed_mps(0.25 * k);
  s.mass_kg(36000.0);
  s.length_m(15.0);
  s.battery_soc(0.9);
  return s;
}

int run(const Options &opt) {
  // The TypeObjects enter Fast DDS's TypeObjectFactory only when registerifomTypes()
  // runs; the generated code calls it from the constructors of the data types, which
  // may be too late: a writer created before any sample was constructed announces no
  // type information. Register explicitly, before creating any entity.
  registerifomTypes();
  const auto *types = eprosima::fastrtps::types::TypeObjectFactory::get_instance();
  const char *type_name = "ifom::msg::VehicleState";
  std::printf("TYPEINFO local type_object=%s type_information=%s\n",
              types->get_type_object(type_name, true) != nullptr ? "yes" : "no",
              types->get_type_information(type_name) != nullptr ? "yes" : "no");
  std::fflush(stdout);
  auto *factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(opt.qos_file) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot load QoS profiles from " + opt.qos_file);
  }
  fdds::DomainParticipant *participant =
      factory->create_participant_with_profile(opt.domain, "ifom_participant");
  if (participant == nullptr) {
    throw std::runtime_error("cannot create the participant (profile ifom_participant)");
  }
  int rc = 1;
  fdds::TypeSupport type(new ifom::msg::VehicleStatePubSubType());
  type->auto_fill_type_information(opt.typeinfo == TypeInfo::kFull);
  type->auto_fill_type_object(opt.typeinfo != TypeInfo::kNone);
  type.register_type(participant);
  fdds::Topic *topic =
      participant->create_topic(opt.topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher *publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::DataWriter *writer =
      (topic != nullptr && publisher != nullptr)
          ? publisher->create_datawriter_with_profile(topic, "step_data_writer")
          : nullptr;
  if (writer == nullptr) {
    std::fprintf(stderr, "ifom_fastdds_state_publisher: cannot create the writer\n");
  } else {
    std::fprintf(stderr, "ifom_fastdds_state_publisher: domain %u, topic %s, type %s\n", opt.domain,
                 opt.topic.c_str(), type.get_type_name().c_str());
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    fdds::PublicationMatchedStatus status;
    while (writer->get_publication_matched_status(status) == ReturnCode_t::RETCODE_OK &&
           status.current_count == 0 && Clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (status.current_count == 0) {
      std::fprintf(stderr, "ifom_fastdds_state_publisher: no reader matched within 10 s\n");
    } else {
      std::fprintf(stderr, "ifom_fastdds_state_publisher: %d reader(s) matched\n",
                   status.current_count);
      bool written = true;
      for (uint32_t k = 0; k < opt.samples && written; ++k) {
        ifom::msg::VehicleState sample = make_sample(k);
        written = writer->write(&sample);
      }
      const bool acked =
          written && writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
                         static_cast<int32_t>(opt.ack_timeout_s), 0)) == ReturnCode_t::RETCODE_OK;
      std::fprintf(stderr, "ifom_fastdds_state_publisher: wrote %u samples, %s\n", opt.samples,
                   !written ? "write FAILED" : (acked ? "all acknowledged" : "NOT acknowledged"));
      rc = acked ? 0 : 1;
    }
  }
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return rc;
}

} // namespace

int main(int argc, char **argv) {
  int rc = 1;
  try {
    Options opt;
    if (const auto status = parse_options(argc, argv, opt)) {
      return *status;
    }
    rc = run(opt);
  } catch (const std::exception &e) {
    std::fprintf(stderr, "ifom_fastdds_state_publisher: %s (see --help)\n", e.what());
  }
  fdds::Log::Flush();
  return rc;
}
