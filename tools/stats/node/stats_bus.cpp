#include "stats_bus.hpp"

#include <ifom/stats/fastdds_statisticsPubSubTypes.h>

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>
#include <fastdds/statistics/topic_names.hpp>

#include <chrono>
#include <cstring>
#include <sstream>

namespace ifom::stats {
namespace fdds = eprosima::fastdds::dds;
namespace gen = ifom::fastdds_statistics;
namespace statistics = eprosima::fastdds::statistics;
using eprosima::fastrtps::rtps::GUID_t;

namespace {

// The generated types under the names Fast DDS's statistics writers register.
struct LatencyType : gen::WriterReaderDataPubSubType {
  LatencyType() { setName("eprosima::fastdds::statistics::WriterReaderData"); }
};
struct EntityDataType : gen::EntityDataPubSubType {
  EntityDataType() { setName("eprosima::fastdds::statistics::EntityData"); }
};
struct EntityCountType : gen::EntityCountPubSubType {
  EntityCountType() { setName("eprosima::fastdds::statistics::EntityCount"); }
};

std::string text(const GUID_t &guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

std::string text(const gen::GUID_s &guid) {
  GUID_t converted;
  std::memcpy(converted.guidPrefix.value, guid.guidPrefix().value().data(), 12);
  std::memcpy(converted.entityId.value, guid.entityId().value().data(), 4);
  return text(converted);
}

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

} // namespace

struct StatsBus::Readers {
  Readers(dds::Participant &participant, std::mutex &mutex, StatsTable &table)
      : latency(participant, statistics::HISTORY_LATENCY_TOPIC, dds::QosKind::monitor_event,
                [&](const gen::WriterReaderData &s) {
                  std::lock_guard lock(mutex);
                  table.on_latency(text(s.writer_guid()), text(s.reader_guid()), s.data());
                }),
        publication(participant, statistics::PUBLICATION_THROUGHPUT_TOPIC,
                    dds::QosKind::monitor_latest,
                    [&](const gen::EntityData &s) {
                      std::lock_guard lock(mutex);
                      table.on_throughput(true, text(s.guid()), s.data());
                    }),
        subscription(participant, statistics::SUBSCRIPTION_THROUGHPUT_TOPIC,
                     dds::QosKind::monitor_latest,
                     [&](const gen::EntityData &s) {
                       std::lock_guard lock(mutex);
                       table.on_throughput(false, text(s.guid()), s.data());
                     }),
        datas(participant, statistics::DATA_COUNT_TOPIC, dds::QosKind::monitor_latest,
              [&](const gen::EntityCount &s) {
                std::lock_guard lock(mutex);
                table.on_counter(Counter::datas, text(s.guid()), s.count(), wall_s());
              }),
        resent(participant, statistics::RESENT_DATAS_TOPIC, dds::QosKind::monitor_latest,
               [&](const gen::EntityCount &s) {
                 std::lock_guard lock(mutex);
                 table.on_counter(Counter::resent_datas, text(s.guid()), s.count(), wall_s());
               }),
        heartbeats(participant, statistics::HEARTBEAT_COUNT_TOPIC, dds::QosKind::monitor_latest,
                   [&](const gen::EntityCount &s) {
                     std::lock_guard lock(mutex);
                     table.on_counter(Counter::heartbeats, text(s.guid()), s.count(), wall_s());
                   }),
        acknacks(participant, statistics::ACKNACK_COUNT_TOPIC, dds::QosKind::monitor_latest,
                 [&](const gen::EntityCount &s) {
                   std::lock_guard lock(mutex);
                   table.on_counter(Counter::acknacks, text(s.guid()), s.count(), wall_s());
                 }) {}
  dds::Reader<LatencyType> latency;
  dds::Reader<EntityDataType> publication;
  dds::Reader<EntityDataType> subscription;
  dds::Reader<EntityCountType> datas;
  dds::Reader<EntityCountType> resent;
  dds::Reader<EntityCountType> heartbeats;
  dds::Reader<EntityCountType> acknacks;
};

StatsBus::StatsBus(int domain_id, const std::filesystem::path &qos_file)
    : participant_("stats", domain_id, qos_file, this),
      readers_(std::make_unique<Readers>(participant_, mutex_, table_)) {}

StatsBus::~StatsBus() {
  participant_.close(); // before the readers and the table their callbacks use go away
}

void StatsBus::on_publisher_discovery(fdds::DomainParticipant *,
                                      eprosima::fastrtps::rtps::WriterDiscoveryInfo &&info) {
  if (info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) {
    std::lock_guard lock(mutex_);
    table_.on_endpoint(text(info.info.guid()), info.info.topicName().to_string());
  }
}

void StatsBus::on_subscriber_discovery(fdds::DomainParticipant *,
                                       eprosima::fastrtps::rtps::ReaderDiscoveryInfo &&info) {
  if (info.status == eprosima::fastrtps::rtps::ReaderDiscoveryInfo::DISCOVERED_READER) {
    std::lock_guard lock(mutex_);
    table_.on_endpoint(text(info.info.guid()), info.info.topicName().to_string());
  }
}

void StatsBus::on_participant_discovery(fdds::DomainParticipant *,
                                        eprosima::fastrtps::rtps::ParticipantDiscoveryInfo &&info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  std::lock_guard lock(mutex_);
  if (info.status == Status::DISCOVERED_PARTICIPANT) {
    ++participants_seen_;
    ++participants_now_;
  } else if (info.status == Status::REMOVED_PARTICIPANT ||
             info.status == Status::DROPPED_PARTICIPANT) {
    --participants_now_;
  }
}

std::string StatsBus::render() {
  std::lock_guard lock(mutex_);
  return table_.render();
}

std::string StatsBus::csv() {
  std::lock_guard lock(mutex_);
  return table_.csv();
}

std::uint64_t StatsBus::latency_samples() {
  std::lock_guard lock(mutex_);
  return table_.latency_samples();
}

bool StatsBus::run_left() {
  std::lock_guard lock(mutex_);
  return participants_seen_ > 0 && participants_now_ <= 0;
}

} // namespace ifom::stats
