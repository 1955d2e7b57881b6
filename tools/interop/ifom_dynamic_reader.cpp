// ifom_dynamic_reader: a Fast DDS reader of ifom/vehicle/state without compiled types,
// as a dynamic monitoring tool works: it learns VehicleState from the writers'
// discovery data alone (the TypeObject our writers announce, docs/interoperability.md),
// builds the type with Fast DDS's dynamic types (DomainParticipantListener::
// on_type_discovery) and decodes the samples with DynamicData.
//
//   ifom_dynamic_reader --domain N [--count N] [--timeout S] [--typeinfo]
//
// Prints one line per sample "<vehicle_id> <step> <position_m> <speed_mps>" (the output
// of ifom_cyclone_monitor, so that tests/component/interop checks both the same way) and,
// with --typeinfo, "TYPEINFO topic=<topic> type=<type> members=<n>" for the discovered
// type. Reads every partition ("" and "*": the nodes write a vehicle's topics in the
// partition of its id). Links no ifom type: no TypeObject is registered in this process.
// Exits 0 when --count samples arrived before --timeout, 1 otherwise.
#include "ifom/common/cli.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicType.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace types = eprosima::fastrtps::types;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

constexpr const char *kTopic = "ifom/vehicle/state";

class DynamicReader : public fdds::DomainParticipantListener {
public:
  explicit DynamicReader(bool print_type) : print_type_(print_type) {}

  void on_type_discovery(fdds::DomainParticipant *participant,
                         const eprosima::fastrtps::rtps::SampleIdentity &,
                         const eprosima::fastrtps::string_255 &topic_name,
                         const types::TypeIdentifier *, const types::TypeObject *,
                         types::DynamicType_ptr dyn_type) override {
    std::lock_guard lock(mutex_);
    if (reader_ != nullptr || topic_name.to_string() != kTopic || !dyn_type) {
      return;
    }
    type_ = dyn_type;
    fdds::TypeSupport support(new types::DynamicPubSubType(dyn_type));
    // Announce no type of its own: with TypeObjects on both sides Fast DDS 2.9 matches by
    // comparing them, and the one rebuilt from the DynamicType is not the writer's
    // (no match); without, it matches by type name.
    support->auto_fill_type_object(false);
    support->auto_fill_type_information(false);
    support.register_type(participant);
    fdds::Topic *topic =
        participant->create_topic(kTopic, support.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
    subscriber_qos.partition().push_back("");  // the default partition
    subscriber_qos.partition().push_back("*"); // every named one
    fdds::Subscriber *subscriber = participant->create_subscriber(subscriber_qos);
    fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
    qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    if (topic == nullptr || subscriber == nullptr) {
      return;
    }
    if (print_type_) {
      std::printf("TYPEINFO topic=%s type=%s members=%u\n", kTopic, support.get_type_name().c_str(),
                  dyn_type->get_members_count());
      std::fflush(stdout);
    }
    reader_ = subscriber->create_datareader(topic, qos, &samples_);
  }

  int received() const { return samples_.received.load(); }

private:
  struct Samples : fdds::DataReaderListener {
    explicit Samples(types::DynamicType_ptr *discovered) : type(discovered) {}
    types::DynamicType_ptr *type;
    std::atomic<int> received{0};
    void on_data_available(fdds::DataReader *reader) override {
      types::DynamicData_ptr data(types::DynamicDataFactory::get_instance()->create_data(*type));
      fdds::SampleInfo info;
      while (reader->take_next_sample(data.get(), &info) == ReturnCode::RETCODE_OK) {
        if (!info.valid_data) {
          continue;
        }
        // By member name: nothing here knows the IDL.
        const std::string vehicle =
            data->get_string_value(data->get_member_id_by_name("vehicle_id"));
        const unsigned step = data->get_uint32_value(data->get_member_id_by_name("step"));
        const double position_m =
            data->get_float64_value(data->get_member_id_by_name("position_m"));
        const double speed_mps = data->get_float64_value(data->get_member_id_by_name("speed_mps"));
        std::printf("%s %u %.3f %.3f\n", vehicle.c_str(), step, position_m, speed_mps);
        std::fflush(stdout);
        ++received;
      }
    }
  };

  bool print_type_;
  std::mutex mutex_;
  types::DynamicType_ptr type_;
  Samples samples_{&type_};
  fdds::DataReader *reader_{nullptr};
};

} // namespace

int main(int argc, char **argv) {
  int domain = 0;
  int count = 10;
  double timeout_s = 10.0;
  bool print_type = false;
  ifom::cli::CommandLine command_line(
      "ifom_dynamic_reader",
      "Reads ifom/vehicle/state with Fast DDS dynamic types built from discovery (no "
      "compiled types). Exit 0 when --count samples arrived before --timeout, 1 otherwise.");
  command_line.add_domain(domain);
  command_line.add_integer("--count", count, "samples to wait for (default 10)")->type_name("N");
  command_line
      .add_number("--timeout", timeout_s, "seconds to wait (default 10)", ifom::cli::Sign::positive)
      ->type_name("S");
  command_line.app().add_flag("--typeinfo", print_type, "print the discovered type");
  if (const auto status = command_line.parse(argc, argv, 1)) {
    return *status;
  }
  DynamicReader listener(print_type);
  auto *factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.name("ifom_dynamic_reader");
  // No status callbacks on the participant: the reader's listener gets its data.
  fdds::DomainParticipant *participant = factory->create_participant(
      static_cast<fdds::DomainId_t>(domain), qos, &listener, fdds::StatusMask::none());
  if (participant == nullptr) {
    std::fprintf(stderr, "ifom_dynamic_reader: cannot create a participant on domain %d\n", domain);
    return 1;
  }
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout_s));
  while (listener.received() < count && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  participant->set_listener(nullptr);
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  std::fprintf(stderr, "ifom_dynamic_reader: received %d of %d samples\n", listener.received(),
               count);
  return listener.received() >= count ? 0 : 1;
}
