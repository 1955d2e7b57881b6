#include "ifom/common/log.hpp"

#include <atomic>
#include <cctype>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <mutex>

namespace ifom::log {

namespace {

Level level_from_environment() {
  Level out = Level::info;
  if (const char *text = std::getenv("IFOM_LOG_LEVEL")) {
    if (!parse_level(text, out)) {
      out = Level::info;
    }
  }
  return out;
}

struct State {
  std::mutex mutex; // guards participant and the output stream
  std::string participant{"ifom"};
  std::atomic<double> sim_time_s{0.0};
  std::atomic<int> threshold{static_cast<int>(level_from_environment())};
};

State &state() {
  static State s;
  return s;
}

const char *level_word(Level level) {
  switch (level) {
  case Level::debug:
    return "DEBUG";
  case Level::info:
    return "INFO ";
  case Level::warn:
    return "WARN ";
  case Level::error:
    return "ERROR";
  }
  return "?????";
}

} // namespace

bool parse_level(std::string_view text, Level &out) {
  std::string lower;
  for (const char c : text) {
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (lower == "debug") {
    out = Level::debug;
  } else if (lower == "info") {
    out = Level::info;
  } else if (lower == "warn" || lower == "warning") {
    out = Level::warn;
  } else if (lower == "error") {
    out = Level::error;
  } else {
    return false;
  }
  return true;
}

void set_participant(std::string name) {
  State &s = state();
  const std::lock_guard lock(s.mutex);
  s.participant = std::move(name);
}

void set_sim_time(double sim_time_s) {
  state().sim_time_s.store(sim_time_s);
}

void set_level(Level lvl) {
  state().threshold.store(static_cast<int>(lvl));
}

Level level() {
  return static_cast<Level>(state().threshold.load());
}

bool enabled(Level lvl) {
  return static_cast<int>(lvl) >= state().threshold.load();
}

std::string format_line(Level lvl, double sim_time_s, std::string_view participant,
                        std::string_view text) {
  constexpr int time_width = 9;
  constexpr int time_decimals = 3;
  std::ostringstream out;
  out << '[' << std::fixed << std::setprecision(time_decimals) << std::setw(time_width)
      << sim_time_s << " s] [" << participant << "] " << level_word(lvl) << ' ' << text;
  return out.str();
}

void write(Level lvl, std::string_view text) {
  if (!enabled(lvl)) {
    return;
  }
  State &s = state();
  const std::lock_guard lock(s.mutex);
  const std::string line = format_line(lvl, s.sim_time_s.load(), s.participant, text);
  std::cerr << line << '\n';
  std::cerr.flush();
}

} // namespace ifom::log
