#include "ifom/record/recording.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace ifom::record {
namespace {

// The schema (format 1): rosbag2's two tables, with the columns of a lock-step run.
constexpr const char *kSchema = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, type TEXT NOT NULL,
                    qos TEXT NOT NULL, partitioned INTEGER NOT NULL);
CREATE TABLE samples(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL REFERENCES topics(id),
                     key TEXT NOT NULL, step INTEGER, source_timestamp_ns INTEGER NOT NULL,
                     writer_guid TEXT NOT NULL, data BLOB NOT NULL);
)sql";

// The samples again, renumbered in the order of their source timestamps (ties: as added).
constexpr const char *kSortSamples = R"sql(
CREATE TABLE sorted(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL REFERENCES topics(id),
                    key TEXT NOT NULL, step INTEGER, source_timestamp_ns INTEGER NOT NULL,
                    writer_guid TEXT NOT NULL, data BLOB NOT NULL);
INSERT INTO sorted(topic_id, key, step, source_timestamp_ns, writer_guid, data)
  SELECT topic_id, key, step, source_timestamp_ns, writer_guid, data FROM samples
  ORDER BY source_timestamp_ns, id;
DROP TABLE samples;
ALTER TABLE sorted RENAME TO samples;
)sql";
constexpr const char *kFormat = "1";

[[noreturn]] void fail(sqlite3 *db, const std::string &what) {
  throw RecordingError(what + ": " + (db != nullptr ? sqlite3_errmsg(db) : "out of memory"));
}

class Statement {
public:
  Statement(sqlite3 *db, const std::string &sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
      fail(db, "cannot prepare '" + sql + "'");
    }
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement &) = delete;
  Statement &operator=(const Statement &) = delete;
  sqlite3_stmt *get() const { return statement_; }
  bool step() const {
    const int result = sqlite3_step(statement_);
    if (result != SQLITE_ROW && result != SQLITE_DONE) {
      fail(db_, "cannot read the recording");
    }
    return result == SQLITE_ROW;
  }
  std::string text(int column) const {
    const auto *text = sqlite3_column_text(statement_, column);
    return text != nullptr ? reinterpret_cast<const char *>(text) : "";
  }
  std::optional<std::int64_t> optional_int(int column) const {
    if (sqlite3_column_type(statement_, column) == SQLITE_NULL) {
      return std::nullopt;
    }
    return sqlite3_column_int64(statement_, column);
  }

private:
  sqlite3 *db_;
  sqlite3_stmt *statement_{nullptr};
};

std::string quote_list(const std::vector<std::string> &names) {
  std::string list;
  for (const auto &name : names) {
    if (!list.empty()) {
      list += ",";
    }
    std::string quoted = "'";
    for (char c : name) {
      quoted += c;
      if (c == '\'') {
        quoted += c;
      }
    }
    list += quoted + "'";
  }
  return list;
}

} // namespace

const char *qos_name(TopicQos qos) {
  switch (qos) {
  case TopicQos::step_data:
    return "step_data";
  case TopicQos::durable_state:
    return "durable_state";
  case TopicQos::event:
    return "event";
  }
  return "step_data";
}

std::optional<TopicQos> qos_from_name(const std::string &name) {
  for (TopicQos qos : {TopicQos::step_data, TopicQos::durable_state, TopicQos::event}) {
    if (name == qos_name(qos)) {
      return qos;
    }
  }
  return std::nullopt;
}

const std::vector<TopicInfo> &catalog() {
  static const std::vector<TopicInfo> topics{
      {"ifom/vehicle/state", "ifom::msg::VehicleState", TopicQos::step_data, true},
      {"ifom/vehicle/cycle_state", "ifom::msg::VehicleState", TopicQos::step_data, true},
      {"ifom/vehicle/sensors", "ifom::msg::SensorData", TopicQos::step_data, true},
      {"ifom/vehicle/command", "ifom::msg::TractionBrakeCommand", TopicQos::step_data, true},
      {"ifom/vehicle/v2v", "ifom::msg::V2VMessage", TopicQos::step_data, true},
      {"ifom/vehicle/multibody", "ifom::msg::MultibodyState", TopicQos::step_data, true},
      {"ifom/ats/operation_command", "ifom::msg::OperationCommand", TopicQos::durable_state, true},
      {"ifom/ats/forecast", "ifom::msg::PassengerFlowForecast", TopicQos::durable_state, false},
      {"ifom/ats/capacity", "ifom::msg::CapacityStatus", TopicQos::durable_state, false},
      {"ifom/ats/route_request", "ifom::msg::RouteRequest", TopicQos::step_data, false},
      {"ifom/oc/route_status", "ifom::msg::RouteStatus", TopicQos::step_data, false},
      {"ifom/oc/switch_state", "ifom::msg::SwitchState", TopicQos::step_data, false},
      {"ifom/oc/section_state", "ifom::msg::SectionState", TopicQos::durable_state, false},
      {"ifom/oc/movement_authority", "ifom::msg::MovementAuthority", TopicQos::step_data, true},
      {"ifom/oc/radar_neighbours", "ifom::msg::RadarNeighbours", TopicQos::step_data, true},
      {"ifom/sim/status", "ifom::msg::SimStatus", TopicQos::durable_state, false},
      {"ifom/events", "ifom::msg::Event", TopicQos::event, false},
  };
  return topics;
}

const TopicInfo *find_topic(const std::string &name) {
  const auto &topics = catalog();
  const auto found = std::find_if(topics.begin(), topics.end(),
                                  [&name](const TopicInfo &topic) { return topic.name == name; });
  return found != topics.end() ? &*found : nullptr;
}

const std::string *first_unknown_topic(const std::vector<std::string> &topics) {
  const auto unknown = std::find_if(topics.begin(), topics.end(),
                                    [](const std::string &t) { return find_topic(t) == nullptr; });
  return unknown == topics.end() ? nullptr : &*unknown;
}

Writer::Writer(const std::filesystem::path &file) {
  if (std::filesystem::exists(file)) {
    throw RecordingError(file.string() + ": exists (a recording is never overwritten)");
  }
  if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordingError("cannot create " + file.string() + ": " + message);
  }
  // WAL and no fsync per transaction: the recorder must not slow the run; a crash of the
  // machine (not of a process) may lose the last transactions.
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=OFF");
  exec(kSchema);
  if (sqlite3_prepare_v2(db_,
                         "INSERT INTO samples(topic_id, key, step, source_timestamp_ns, "
                         "writer_guid, data) VALUES(?, ?, ?, ?, ?, ?)",
                         -1, &insert_, nullptr) != SQLITE_OK) {
    fail(db_, "cannot prepare the insert");
  }
  set_meta("format", kFormat);
  exec("BEGIN");
}

Writer::~Writer() {
  try {
    close();
  } catch (const RecordingError &) {
    // a destructor does not throw; close() reports the error to a caller that calls it
  }
}

void Writer::exec(const char *sql) {
  char *message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message != nullptr ? message : "unknown error";
    sqlite3_free(message);
    throw RecordingError(std::string("recording: '") + sql + "': " + text);
  }
}

void Writer::set_meta(const std::string &key, const std::string &value) {
  Statement statement(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
  sqlite3_bind_text(statement.get(), 1, key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(statement.get(), 2, value.c_str(), -1, SQLITE_TRANSIENT);
  statement.step();
}

std::int64_t Writer::topic_id(const std::string &topic) {
  if (const auto found = topic_ids_.find(topic); found != topic_ids_.end()) {
    return found->second;
  }
  const TopicInfo *info = find_topic(topic);
  if (info == nullptr) {
    throw RecordingError("recording: unknown topic " + topic);
  }
  Statement statement(db_, "INSERT INTO topics(name, type, qos, partitioned) VALUES(?, ?, ?, ?)");
  sqlite3_bind_text(statement.get(), 1, info->name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(statement.get(), 2, info->type.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(statement.get(), 3, qos_name(info->qos), -1, SQLITE_STATIC);
  sqlite3_bind_int(statement.get(), 4, info->partitioned ? 1 : 0);
  statement.step();
  const std::int64_t id = sqlite3_last_insert_rowid(db_);
  topic_ids_.emplace(topic, id);
  return id;
}

void Writer::add(const Sample &sample) {
  if (db_ == nullptr) {
    throw RecordingError("recording: closed");
  }
  sqlite3_bind_int64(insert_, 1, topic_id(sample.topic));
  sqlite3_bind_text(insert_, 2, sample.key.c_str(), -1, SQLITE_TRANSIENT);
  if (sample.step) {
    sqlite3_bind_int64(insert_, 3, *sample.step);
  } else {
    sqlite3_bind_null(insert_, 3);
  }
  sqlite3_bind_int64(insert_, 4, sample.source_timestamp_ns);
  sqlite3_bind_text(insert_, 5, sample.writer_guid.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_blob(insert_, 6, sample.cdr.data(), static_cast<int>(sample.cdr.size()),
                    SQLITE_TRANSIENT);
  if (sqlite3_step(insert_) != SQLITE_DONE) {
    fail(db_, "cannot insert a sample of " + sample.topic);
  }
  sqlite3_reset(insert_);
  ++samples_;
  if (++pending_ >= kBatch) {
    exec("COMMIT");
    exec("BEGIN");
    pending_ = 0;
  }
}

void Writer::sort_by_source_time() {
  if (db_ == nullptr) {
    throw RecordingError("recording: closed");
  }
  exec("COMMIT");
  exec("BEGIN");
  exec(kSortSamples);
  exec("COMMIT");
  exec("BEGIN");
  pending_ = 0;
}

void Writer::close() {
  if (db_ == nullptr) {
    return;
  }
  sqlite3_finalize(insert_);
  insert_ = nullptr;
  exec("COMMIT");
  sqlite3_close(db_);
  db_ = nullptr;
}

Reader::Reader(const std::filesystem::path &file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw RecordingError(file.string() + ": no such recording");
  }
  if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordingError("cannot open " + file.string() + ": " + message);
  }
  const auto found = meta();
  if (const auto format = found.find("format");
      format == found.end() || format->second != kFormat) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordingError(file.string() + ": not a recording of format " + kFormat);
  }
}

Reader::~Reader() {
  sqlite3_close(db_);
}

std::map<std::string, std::string> Reader::meta() const {
  std::map<std::string, std::string> values;
  Statement statement(db_, "SELECT key, value FROM meta");
  while (statement.step()) {
    values[statement.text(0)] = statement.text(1);
  }
  return values;
}

std::vector<TopicSummary> Reader::summary() const {
  std::vector<TopicSummary> topics;
  Statement statement(db_, "SELECT t.name, t.type, t.qos, t.partitioned, COUNT(s.id), "
                           "COUNT(DISTINCT s.key), MIN(s.step), MAX(s.step), "
                           "MIN(s.source_timestamp_ns), MAX(s.source_timestamp_ns) "
                           "FROM topics t JOIN samples s ON s.topic_id = t.id "
                           "GROUP BY t.id ORDER BY t.id");
  while (statement.step()) {
    TopicSummary topic;
    topic.topic.name = statement.text(0);
    topic.topic.type = statement.text(1);
    const auto qos = qos_from_name(statement.text(2));
    if (!qos) {
      throw RecordingError("recording: topic " + topic.topic.name + " has an unknown QoS '" +
                           statement.text(2) + "'");
    }
    topic.topic.qos = *qos;
    topic.topic.partitioned = sqlite3_column_int(statement.get(), 3) != 0;
    topic.samples = static_cast<std::uint64_t>(sqlite3_column_int64(statement.get(), 4));
    topic.keys = static_cast<std::uint64_t>(sqlite3_column_int64(statement.get(), 5));
    topic.first_step = statement.optional_int(6);
    topic.last_step = statement.optional_int(7);
    topic.first_time_ns = sqlite3_column_int64(statement.get(), 8);
    topic.last_time_ns = sqlite3_column_int64(statement.get(), 9);
    topics.push_back(topic);
  }
  return topics;
}

std::vector<std::pair<std::string, std::string>>
Reader::instances(const std::vector<std::string> &topics) const {
  std::string sql =
      "SELECT DISTINCT t.name, s.key FROM samples s JOIN topics t ON s.topic_id = t.id";
  if (!topics.empty()) {
    sql += " WHERE t.name IN (" + quote_list(topics) + ")";
  }
  Statement statement(db_, sql);
  std::vector<std::pair<std::string, std::string>> found;
  while (statement.step()) {
    found.emplace_back(statement.text(0), statement.text(1));
  }
  return found;
}

void Reader::for_each(const std::vector<std::string> &topics,
                      const std::function<bool(const Sample &)> &on_sample) const {
  std::string sql = "SELECT t.name, s.key, s.step, s.source_timestamp_ns, s.writer_guid, s.data "
                    "FROM samples s JOIN topics t ON s.topic_id = t.id";
  if (!topics.empty()) {
    sql += " WHERE t.name IN (" + quote_list(topics) + ")";
  }
  sql += " ORDER BY s.id";
  Statement statement(db_, sql);
  Sample sample;
  while (statement.step()) {
    sample.topic = statement.text(0);
    sample.key = statement.text(1);
    sample.step = statement.optional_int(2);
    sample.source_timestamp_ns = sqlite3_column_int64(statement.get(), 3);
    sample.writer_guid = statement.text(4);
    const auto *bytes = static_cast<const std::uint8_t *>(sqlite3_column_blob(statement.get(), 5));
    sample.cdr.assign(bytes, bytes + sqlite3_column_bytes(statement.get(), 5));
    if (!on_sample(sample)) {
      return;
    }
  }
}

std::string info_text(const std::filesystem::path &file, const Reader &reader) {
  std::ostringstream out;
  out << "recording " << file.string() << "\n";
  for (const auto &[key, value] : reader.meta()) {
    out << "  " << key << ": " << value << "\n";
  }
  const auto topics = reader.summary();
  std::uint64_t total = 0;
  std::int64_t first_ns = 0;
  std::int64_t last_ns = 0;
  for (const auto &topic : topics) {
    first_ns = total == 0 ? topic.first_time_ns : std::min(first_ns, topic.first_time_ns);
    last_ns = total == 0 ? topic.last_time_ns : std::max(last_ns, topic.last_time_ns);
    total += topic.samples;
  }
  out << std::fixed << std::setprecision(3);
  out << "  samples: " << total << " on " << topics.size() << " topics, time span "
      << static_cast<double>(last_ns - first_ns) * 1e-9 << " s (source timestamps)\n\n";
  out << std::left << std::setw(28) << "topic" << std::setw(34) << "type" << std::setw(14) << "qos"
      << std::right << std::setw(9) << "samples" << std::setw(6) << "keys" << std::setw(16)
      << "steps" << std::setw(12) << "span [s]"
      << "\n";
  for (const auto &topic : topics) {
    std::string steps = "-";
    if (topic.first_step && topic.last_step) {
      steps = std::to_string(*topic.first_step) + "-" + std::to_string(*topic.last_step);
    }
    out << std::left << std::setw(28) << topic.topic.name << std::setw(34) << topic.topic.type
        << std::setw(14) << qos_name(topic.topic.qos) << std::right << std::setw(9) << topic.samples
        << std::setw(6) << topic.keys << std::setw(16) << steps << std::setw(12)
        << static_cast<double>(topic.last_time_ns - topic.first_time_ns) * 1e-9 << "\n";
  }
  return out.str();
}

std::uint64_t LossCounter::arrived(const std::string &writer, std::uint64_t sequence) {
  const auto [last, first] = last_.try_emplace(writer, sequence);
  if (first || sequence <= last->second) {
    return 0; // the first of the writer, or a repeat
  }
  const std::uint64_t skipped = sequence - last->second - 1;
  last->second = sequence;
  lost_ += skipped;
  return skipped;
}

std::int64_t replay_offset_ns(std::int64_t first_source_ns, std::int64_t source_ns, double rate) {
  if (!(rate > 0.0) || source_ns <= first_source_ns) {
    return 0;
  }
  return static_cast<std::int64_t>(
      std::llround(static_cast<double>(source_ns - first_source_ns) / rate));
}

} // namespace ifom::record
