// The DDS part of ifom_stats: one participant (statistics off for itself) that reads
// Fast DDS's statistics topics (history-to-history latency, publication and
// subscription throughput, resent DATA, HEARTBEAT and ACKNACK counts) and learns from
// discovery which topic each writer and reader GUID belongs to (a participant
// listener's on_publisher_discovery / on_subscriber_discovery).
#pragma once

#include "ifom/dds/participant.hpp"
#include "ifom/stats/stats_table.hpp"

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace ifom::stats {

class StatsBus : public eprosima::fastdds::dds::DomainParticipantListener {
public:
  StatsBus(int domain_id, const std::filesystem::path &qos_file);
  ~StatsBus() override;
  StatsBus(const StatsBus &) = delete;
  StatsBus &operator=(const StatsBus &) = delete;

  std::string render();
  std::string csv();
  std::uint64_t latency_samples();
  // True once participants had been matched and all of them have left the domain.
  bool run_left();

  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant *participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo &&info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant *participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo &&info) override;
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant *participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo &&info) override;

  struct Readers; // the statistics readers (stats_bus.cpp)

private:
  std::mutex mutex_;
  StatsTable table_;
  int participants_seen_{0};
  int participants_now_{0};
  dds::Participant participant_;
  std::unique_ptr<Readers> readers_;
};

} // namespace ifom::stats
