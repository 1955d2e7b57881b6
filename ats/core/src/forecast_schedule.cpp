#include "ifom/ats/forecast_schedule.hpp"

#include "ifom/common/csv.hpp"
#include "ifom/common/scenario_loader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace ifom::ats {
namespace {

std::string trim(const std::string &text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) {
    return {};
  }
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

// The fields of one line (ifom/common/csv.hpp), trimmed.
std::vector<std::string> fields(const std::string &line, const std::string &source,
                                int line_number) {
  std::vector<std::string> out;
  try {
    for (const auto &field : csv::split(line, source, line_number)) {
      out.push_back(trim(field));
    }
  } catch (const csv::Error &error) {
    throw ScheduleError(source + ":" + std::to_string(line_number) + ": " + error.message());
  }
  return out;
}

// "nan" and "inf" parse as numbers here so that forecast_problem names them.
bool parse_number(const std::string &text, double &value) {
  const char *end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  return !text.empty() && result.ec == std::errc() && result.ptr == end;
}

} // namespace

std::vector<Forecast> parse_forecast_schedule(const std::string &text, const std::string &source,
                                              std::uint32_t first_sequence,
                                              const std::string &issuer) {
  std::vector<Forecast> schedule;
  std::stringstream in(text);
  std::string raw;
  int line_number = 0;
  double last_time_s = -std::numeric_limits<double>::infinity();
  while (std::getline(in, raw)) {
    ++line_number;
    const auto fail = [&](const std::string &message) {
      throw ScheduleError(source + ":" + std::to_string(line_number) + ": " + message);
    };
    const std::string line = trim(raw.substr(0, raw.find('#')));
    if (line.empty()) {
      continue;
    }
    const auto f = fields(line, source, line_number);
    if (f.size() >= 3 && f[0] == "time_s" && f[1] == "direction" && f[2] == "kp") {
      if (!schedule.empty()) {
        fail("header after the first forecast");
      }
      continue;
    }
    if (f.size() < 3 || f.size() > 4) {
      fail("expected time_s,direction,kp[,valid_for_s], got " + std::to_string(f.size()) +
           " field(s)");
    }
    Forecast forecast;
    double time_s{};
    if (!parse_number(f[0], time_s)) {
      fail("time_s: '" + f[0] + "' is not a number");
    }
    if (!std::isfinite(time_s) || time_s < 0.0 || time_s > config::kMaxDuration_s) {
      fail("time_s: must be in [0, " + std::to_string(static_cast<int>(config::kMaxDuration_s)) +
           "] s (the longest run), got " + f[0]);
    }
    if (time_s < last_time_s) {
      fail("time_s " + f[0] + " is before the previous line's: the schedule is out of order");
    }
    if (!parse_number(f[2], forecast.kp)) {
      fail("kp: '" + f[2] + "' is not a number");
    }
    double valid_for_s = kDefaultForecastValidity_s;
    if (f.size() == 4 && !parse_number(f[3], valid_for_s)) {
      fail("valid_for_s: '" + f[3] + "' is not a number");
    }
    if (!(valid_for_s > 0.0 && valid_for_s <= kMaxForecastValidity_s)) {
      fail("valid_for_s: must be in (0, " +
           std::to_string(static_cast<int>(kMaxForecastValidity_s)) +
           "] s (the longest run), got " + f[3]);
    }
    // A wrapped sequence number would be refused by the ATS as a replay, after the tool
    // said it was sent.
    if (schedule.size() > std::numeric_limits<std::uint32_t>::max() - first_sequence) {
      fail("the sequence numbers from " + std::to_string(first_sequence) + " run past " +
           std::to_string(std::numeric_limits<std::uint32_t>::max()) + " at this line");
    }
    forecast.direction = f[1];
    forecast.sequence = first_sequence + static_cast<std::uint32_t>(schedule.size());
    forecast.issued_time_s = time_s;
    forecast.valid_from_s = time_s;
    forecast.valid_until_s = time_s + valid_for_s;
    forecast.issuer = issuer;
    if (const std::string problem = forecast_problem(forecast); !problem.empty()) {
      fail(problem);
    }
    last_time_s = time_s;
    schedule.push_back(forecast);
  }
  if (schedule.empty()) {
    throw ScheduleError(source + ": no forecast in the schedule");
  }
  return schedule;
}

ForecastBook day_forecasts(const std::vector<Forecast> &schedule, const std::string &source,
                           const ForecastLimits &limits) {
  ForecastBook book(limits);
  for (const Forecast &forecast : schedule) {
    if (const std::string problem = book.offer(forecast, forecast.issued_time_s);
        !problem.empty()) {
      throw ScheduleError(source + ": forecast " + std::to_string(forecast.sequence) + ": " +
                          problem);
    }
  }
  return book;
}

ForecastBook scenario_day_forecasts(const std::string &file, const std::string &scenario_file,
                                    const ForecastLimits &limits) {
  if (file.empty()) {
    return ForecastBook(limits);
  }
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) {
    throw config::ConfigError(scenario_file, "day_forecast", "cannot read " + file);
  }
  try {
    std::vector<Forecast> schedule =
        parse_forecast_schedule(text.str(), file, 1, kDayForecastIssuer);
    // Slots that start after the run's end never come into force in it (a slice of the day).
    std::erase_if(schedule, [&](const Forecast &f) { return f.issued_time_s > limits.max_time_s; });
    return day_forecasts(schedule, file, limits);
  } catch (const ScheduleError &error) {
    throw config::ConfigError(scenario_file, "day_forecast", error.what());
  }
}

std::optional<double> kp_in_force(const ForecastBook &day, const ForecastBook &live,
                                  Direction direction, double now_s) {
  if (const auto forecast = live.in_force(direction, now_s)) {
    return forecast->kp;
  }
  if (const auto forecast = day.in_force(direction, now_s)) {
    return forecast->kp;
  }
  return std::nullopt;
}

} // namespace ifom::ats
