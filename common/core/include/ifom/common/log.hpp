// A tiny process-wide logger. Lines go to stderr as
//   [   12.340 s] [vobc.V1] INFO  text
// with the simulated time the process last set. Thread-safe: a line is written whole.
// The threshold comes from the environment variable IFOM_LOG_LEVEL (debug, info,
// warn, error; default info) and can be changed with set_level().
#pragma once

#include <sstream>
#include <string>
#include <string_view>

namespace ifom::log {

enum class Level { debug = 0, info = 1, warn = 2, error = 3 };

void set_participant(std::string name); // e.g. "vobc.V1"
void set_sim_time(double sim_time_s);   // simulated time shown on every line [s]
void set_level(Level level);
Level level();
bool enabled(Level level);

// Parses "debug", "info", "warn"/"warning", "error" (any case); false if unknown.
bool parse_level(std::string_view text, Level &out);

// The formatted line without the newline (exposed for tests).
std::string format_line(Level level, double sim_time_s, std::string_view participant,
                        std::string_view text);

void write(Level level, std::string_view text);

// Streams the arguments into one line: log::info("step ", k, " done").
template <typename... Args> void message(Level lvl, const Args &...args) {
  if (!enabled(lvl)) {
    return;
  }
  std::ostringstream out;
  (out << ... << args);
  write(lvl, out.str());
}

template <typename... Args> void debug(const Args &...args) {
  message(Level::debug, args...);
}
template <typename... Args> void info(const Args &...args) {
  message(Level::info, args...);
}
template <typename... Args> void warn(const Args &...args) {
  message(Level::warn, args...);
}
template <typename... Args> void error(const Args &...args) {
  message(Level::error, args...);
}

} // namespace ifom::log
