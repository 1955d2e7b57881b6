#include "record_bus.hpp"

#include "ifom/common/log.hpp"
#include "ifom/dds/cdr.hpp"
#include "ifom/dds/recorder_gate.hpp"
#include "ifom/dds/run_reporter.hpp"

#include <ifom/msg/ifomPubSubTypes.h>

#include <fastdds/rtps/common/Guid.h>

#include <algorithm>
#include <optional>
#include <sstream>

namespace ifom::record {
namespace fdds = eprosima::fastdds::dds;
namespace msg = ifom::msg;

namespace {

// The key of each type, as text (the column `key`; the partition of a vehicle's topic).
std::string key_of(const msg::VehicleState &s) {
  return s.vehicle_id().to_string();
}
std::string key_of(const msg::SensorData &s) {
  return s.vehicle_id().to_string();
}
std::string key_of(const msg::MultibodyState &s) {
  return s.vehicle_id().to_string();
}
std::string key_of(const msg::TractionBrakeCommand &s) {
  return s.vehicle_id().to_string();
}
std::string key_of(const msg::V2VMessage &s) {
  return s.sender_id().to_string();
}
std::string key_of(const msg::OperationCommand &s) {
  return s.vehicle_id().to_string();
}
std::string key_of(const msg::MovementAuthority &s) {
  return s.vehicle_id().to_string();
}
std::string key_of(const msg::RadarNeighbours &s) {
  return s.vehicle_id().to_string();
}
std::string key_of(const msg::RouteRequest &s) {
  return s.route_id().to_string();
}
std::string key_of(const msg::RouteStatus &s) {
  return s.route_id().to_string();
}
std::string key_of(const msg::SwitchState &s) {
  return s.switch_id().to_string();
}
std::string key_of(const msg::SectionState &s) {
  return s.section_id().to_string();
}
std::string key_of(const msg::SimStatus &s) {
  return s.participant().to_string();
}
std::string key_of(const msg::Event &s) {
  return s.source().to_string();
}
std::string direction_name(msg::Direction direction) {
  return direction == msg::DIRECTION_UP ? "UP" : "DOWN";
}
std::string key_of(const msg::PassengerFlowForecast &s) {
  return direction_name(s.direction());
}
std::string key_of(const msg::CapacityStatus &s) {
  return direction_name(s.direction());
}

// The step each sample belongs to (the column `step`).
template <class T> std::optional<std::int64_t> step_of(const T &s) {
  return s.step();
}
std::optional<std::int64_t> step_of(const msg::OperationCommand &s) {
  return s.issued_step();
}
std::optional<std::int64_t> step_of(const msg::RouteRequest &s) {
  return s.request_step();
}
std::optional<std::int64_t> step_of(const msg::PassengerFlowForecast &) {
  return std::nullopt;
}

dds::QosKind qos_kind(TopicQos qos) {
  switch (qos) {
  case TopicQos::step_data:
    return dds::QosKind::step_data;
  case TopicQos::durable_state:
    return dds::QosKind::durable_state;
  case TopicQos::event:
    return dds::QosKind::event;
  }
  return dds::QosKind::step_data;
}

// Calls `f.template operator()<PubSub>()` with the PubSubType of `type`.
template <class F> void with_type(const std::string &type, F &&f) {
  if (type == "ifom::msg::VehicleState") {
    f.template operator()<msg::VehicleStatePubSubType>();
  } else if (type == "ifom::msg::SensorData") {
    f.template operator()<msg::SensorDataPubSubType>();
  } else if (type == "ifom::msg::TractionBrakeCommand") {
    f.template operator()<msg::TractionBrakeCommandPubSubType>();
  } else if (type == "ifom::msg::V2VMessage") {
    f.template operator()<msg::V2VMessagePubSubType>();
  } else if (type == "ifom::msg::MultibodyState") {
    f.template operator()<msg::MultibodyStatePubSubType>();
  } else if (type == "ifom::msg::OperationCommand") {
    f.template operator()<msg::OperationCommandPubSubType>();
  } else if (type == "ifom::msg::PassengerFlowForecast") {
    f.template operator()<msg::PassengerFlowForecastPubSubType>();
  } else if (type == "ifom::msg::CapacityStatus") {
    f.template operator()<msg::CapacityStatusPubSubType>();
  } else if (type == "ifom::msg::RouteRequest") {
    f.template operator()<msg::RouteRequestPubSubType>();
  } else if (type == "ifom::msg::RouteStatus") {
    f.template operator()<msg::RouteStatusPubSubType>();
  } else if (type == "ifom::msg::SwitchState") {
    f.template operator()<msg::SwitchStatePubSubType>();
  } else if (type == "ifom::msg::SectionState") {
    f.template operator()<msg::SectionStatePubSubType>();
  } else if (type == "ifom::msg::MovementAuthority") {
    f.template operator()<msg::MovementAuthorityPubSubType>();
  } else if (type == "ifom::msg::RadarNeighbours") {
    f.template operator()<msg::RadarNeighboursPubSubType>();
  } else if (type == "ifom::msg::SimStatus") {
    f.template operator()<msg::SimStatusPubSubType>();
  } else if (type == "ifom::msg::Event") {
    f.template operator()<msg::EventPubSubType>();
  } else {
    throw dds::DdsError("no compiled type " + type);
  }
}

std::string guid_text(const eprosima::fastrtps::rtps::GUID_t &guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

// A tap's record as a recorded sample: key and step from the sample itself.
Sample tapped_sample(const tap::Record &record, const std::filesystem::path &file) {
  const TopicInfo *info = find_topic(record.topic);
  if (info == nullptr) {
    throw RecordingError(file.string() + " holds an unknown topic " + record.topic);
  }
  Sample sample;
  sample.topic = record.topic;
  sample.source_timestamp_ns = record.source_timestamp_ns;
  eprosima::fastrtps::rtps::GUID_t guid;
  std::copy(record.writer_guid.begin(), record.writer_guid.begin() + 12, guid.guidPrefix.value);
  std::copy(record.writer_guid.begin() + 12, record.writer_guid.end(), guid.entityId.value);
  sample.writer_guid = guid_text(guid);
  sample.cdr = record.cdr;
  with_type(info->type, [&]<class PubSub>() {
    PubSub type;
    typename PubSub::type data;
    if (!dds::from_cdr(type, record.cdr, data)) {
      throw RecordingError(file.string() + ": a sample of " + record.topic +
                           " does not deserialize");
    }
    sample.key = key_of(data);
    sample.step = step_of(data);
  });
  return sample;
}

} // namespace

constexpr std::chrono::milliseconds kFinalStatusTimeout{1000};

struct Recorder::TopicReader : fdds::DataReaderListener {
  ~TopicReader() override = default;
};

namespace {

template <class PubSub> class TypedReader final : public Recorder::TopicReader {
public:
  TypedReader(std::function<void(const Sample &, std::uint64_t, bool)> store, const TopicInfo &info)
      : store_(std::move(store)), topic_(info.name), durable_(info.qos == TopicQos::durable_state) {
  }

  void on_data_available(fdds::DataReader *reader) override {
    std::lock_guard lock(mutex_);
    typename PubSub::type data;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&data, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) {
        continue;
      }
      auto cdr = dds::to_cdr(type_, data);
      if (!cdr) {
        continue; // it was deserialized from the wire, so it serializes again
      }
      sample_.topic = topic_;
      sample_.key = key_of(data);
      sample_.step = step_of(data);
      sample_.source_timestamp_ns = info.source_timestamp.to_ns();
      sample_.writer_guid = guid_text(info.sample_identity.writer_guid());
      sample_.cdr = std::move(*cdr);
      store_(sample_, info.sample_identity.sequence_number().to64long(), durable_);
    }
  }

private:
  PubSub type_;
  std::function<void(const Sample &, std::uint64_t, bool)> store_;
  std::string topic_;
  bool durable_;     // durable_state: only the last value per instance is promised
  std::mutex mutex_; // a listener may be called from more than one receive thread
  Sample sample_;
};

} // namespace

Recorder::Recorder(Writer &store, int domain_id, const std::filesystem::path &qos_file,
                   const std::vector<std::string> &topics, const std::string &name,
                   const std::filesystem::path &tap_dir)
    : store_(store), topics_(topics), tap_dir_(tap_dir), participant_(name, domain_id, qos_file),
      status_writer_(participant_, dds::kTopicSimStatus, dds::QosKind::durable_state) {
  publish_status(ifom::msg::PARTICIPANT_STATE_RUNNING, 0);
  for (const TopicInfo &info : catalog()) {
    if (!records(info.name)) {
      continue;
    }
    if (!tap_dir.empty() && info.qos == TopicQos::step_data) {
      continue; // from the taps
    }
    with_type(info.type, [&]<class PubSub>() {
      auto reader = std::make_unique<TypedReader<PubSub>>(
          [this](const Sample &sample, std::uint64_t sequence, bool durable) {
            this->store(sample, sequence, durable);
          },
          info);
      auto *topic = participant_.topic(info.name, fdds::TypeSupport(new PubSub()));
      // "*": every partition, so every vehicle's writers (Fast DDS matches partition
      // names as fnmatch patterns).
      participant_.create_reader(topic, qos_kind(info.qos), reader.get(),
                                 info.partitioned
                                     ? std::vector<std::string>{dds::kEveryVehiclePartition}
                                     : std::vector<std::string>{});
      readers_.push_back(std::move(reader));
    });
  }
}

Recorder::~Recorder() {
  close();
}

void Recorder::close() {
  if (closed_) {
    return;
  }
  closed_ = true;
  std::int64_t step = 0;
  {
    std::lock_guard lock(mutex_);
    step = std::max<std::int64_t>(0, published_step_);
  }
  publish_status(error().empty() ? ifom::msg::PARTICIPANT_STATE_FINISHED
                                 : ifom::msg::PARTICIPANT_STATE_FAULT,
                 step);
  status_writer_.wait_for_acknowledgments(kFinalStatusTimeout); // plants still holding
  participant_.close();                                         // before the listeners go away
  if (!tap_dir_.empty() && error().empty()) {
    merge_taps();
  }
}

bool Recorder::records(const std::string &name) const {
  return topics_.empty() || std::find(topics_.begin(), topics_.end(), name) != topics_.end();
}

void Recorder::merge_taps() {
  std::vector<std::filesystem::path> files;
  for (const auto &entry : std::filesystem::directory_iterator(tap_dir_)) {
    if (entry.path().extension() == ".tap") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  std::lock_guard lock(mutex_);
  try {
    for (const auto &file : files) {
      tap::for_each(file, [&](const tap::Record &record) {
        if (records(record.topic)) {
          store_.add(tapped_sample(record, file));
          ++tapped_;
        }
      });
      ++tap_files_;
    }
    store_.sort_by_source_time();
  } catch (const std::exception &failure) { // TapError, RecordingError
    error_ = std::string("merging the taps of ") + tap_dir_.string() + ": " + failure.what() +
             " (the tap files are kept)";
    return;
  }
  for (const auto &file : files) {
    std::filesystem::remove(file);
  }
  std::error_code ignored;
  std::filesystem::remove(tap_dir_, ignored); // only when empty
}

std::uint64_t Recorder::tapped() const {
  std::lock_guard lock(mutex_);
  return tapped_;
}

std::uint64_t Recorder::tap_files() const {
  std::lock_guard lock(mutex_);
  return tap_files_;
}

void Recorder::store(const Sample &sample, std::uint64_t sequence, bool durable) {
  std::optional<std::int64_t> progress;
  {
    std::lock_guard lock(mutex_);
    (durable ? superseded_ : losses_).arrived(sample.writer_guid, sequence);
    if (!error_.empty() ||
        (sample.topic == dds::kTopicSimStatus && sample.key == dds::kRecorderParticipant)) {
      return; // a recorder's own progress is no part of the run
    }
    try {
      store_.add(sample);
    } catch (const RecordingError &failure) {
      error_ = failure.what();
      return;
    }
    if (sample.step && sample.topic == dds::kTopicVehicleState) {
      last_state_step_[sample.key] = *sample.step;
      const std::int64_t complete =
          std::min_element(last_state_step_.begin(), last_state_step_.end(),
                           [](const auto &a, const auto &b) { return a.second < b.second; })
              ->second;
      if (complete >= published_step_ + dds::kRecorderStatusSteps) {
        published_step_ = complete;
        progress = complete;
      }
    }
  }
  if (progress) {
    publish_status(ifom::msg::PARTICIPANT_STATE_RUNNING, *progress);
  }
}

void Recorder::publish_status(ifom::msg::ParticipantState state, std::int64_t step) {
  ifom::msg::SimStatus status;
  status.participant(dds::kRecorderParticipant);
  status.state(state);
  status.step(static_cast<std::uint32_t>(step));
  std::lock_guard lock(status_mutex_);
  try {
    status_writer_.write(status);
  } catch (const dds::DdsError &failure) {
    ifom::log::warn("recorder status not written: ", failure.what());
  }
}

std::uint64_t Recorder::lost() const {
  std::lock_guard lock(mutex_);
  return losses_.lost();
}

std::uint64_t Recorder::superseded() const {
  std::lock_guard lock(mutex_);
  return superseded_.lost();
}

std::uint64_t Recorder::samples() const {
  std::lock_guard lock(mutex_);
  return store_.samples();
}

std::string Recorder::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

struct Replayer::TopicWriter {
  virtual ~TopicWriter() = default;
  virtual void write(const Sample &sample) = 0;
  virtual int matched_readers() const = 0;
  virtual bool wait_for_acknowledgments(std::chrono::milliseconds timeout) = 0;
};

namespace {

template <class PubSub> class TypedWriter final : public Replayer::TopicWriter {
public:
  TypedWriter(dds::Participant &participant, const TopicInfo &info, const std::string &partition)
      : writer_(participant, info.name, qos_kind(info.qos), partition), topic_(info.name) {}

  void write(const Sample &sample) override {
    if (!dds::from_cdr(type_, sample.cdr, data_)) {
      throw dds::DdsError("a recorded sample of " + topic_ + " does not deserialize");
    }
    writer_.write(data_);
  }
  int matched_readers() const override { return writer_.matched_readers(); }
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) override {
    return writer_.wait_for_acknowledgments(timeout);
  }

private:
  PubSub type_;
  dds::Writer<PubSub> writer_;
  std::string topic_;
  typename PubSub::type data_;
};

} // namespace

Replayer::Replayer(int domain_id, const std::filesystem::path &qos_file, const std::string &name)
    : participant_(name, domain_id, qos_file) {}

Replayer::~Replayer() {
  participant_.close();
}

Replayer::TopicWriter &Replayer::writer(const std::string &topic, const std::string &partition) {
  const TopicInfo *info = find_topic(topic);
  if (info == nullptr) {
    throw dds::DdsError("the recording holds an unknown topic " + topic);
  }
  auto &slot = writers_[{topic, partition}];
  if (!slot) {
    with_type(info->type, [&]<class PubSub>() {
      slot = std::make_unique<TypedWriter<PubSub>>(participant_, *info, partition);
    });
  }
  return *slot;
}

void Replayer::prepare(const Reader &recording, const std::vector<std::string> &topics) {
  for (const auto &[topic, key] : recording.instances(topics)) {
    const TopicInfo *info = find_topic(topic);
    const bool partitioned = info != nullptr && info->partitioned;
    if (!partitioned || key != dds::kCycleCompleteId) { // markers: in the vehicles' partitions
      writer(topic, partitioned ? key : std::string{});
    }
  }
}

bool Replayer::matched(int readers) const {
  for (const auto &[name, writer] : writers_) {
    if (writer->matched_readers() < readers) {
      return false;
    }
  }
  return true;
}

void Replayer::write(const Sample &sample) {
  const TopicInfo *info = find_topic(sample.topic);
  std::string partition;
  if (info != nullptr && info->partitioned) {
    if (sample.key != dds::kCycleCompleteId) {
      partition = sample.key;
      writer_partitions_[sample.writer_guid] = partition;
    } else {
      // A marker: in the partition of the writer that wrote it; one never seen with a
      // vehicle's sample goes to every partition ("*" matches every vehicle's reader).
      const auto found = writer_partitions_.find(sample.writer_guid);
      partition = found != writer_partitions_.end() ? found->second : dds::kEveryVehiclePartition;
    }
  }
  writer(sample.topic, partition).write(sample);
  ++written_;
}

bool Replayer::wait_for_acknowledgments(std::chrono::milliseconds timeout) {
  bool all = true;
  for (auto &[name, writer] : writers_) {
    all = writer->wait_for_acknowledgments(timeout) && all;
  }
  return all;
}

} // namespace ifom::record
