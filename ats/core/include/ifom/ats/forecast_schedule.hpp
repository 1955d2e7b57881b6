// A schedule of passenger-flow forecasts that an operator replays over a run's
// simulated time (tools/operator/ifom_forecast --schedule). Pure: text in, values out.
//
// Format: CSV, one forecast per line, '#' starts a comment, blank lines are skipped,
// an optional header line "time_s,direction,kp[,valid_for_s]":
//   time_s      simulated time of issue and start of validity, in [0, kMaxDuration_s],
//               non-decreasing [s]
//   direction   up or down
//   kp          passenger flow coefficient, in [0, kMaxForecastKp] [-]
//   valid_for_s validity from time_s, in (0, kMaxForecastValidity_s] (default 900, the
//               paper's 15 minutes) [s]
#pragma once

#include "ifom/ats/mode_decision.hpp"

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ifom::ats {

// A bad schedule: what() reads "<source>:<line>: <message>".
class ScheduleError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

inline constexpr double kDefaultForecastValidity_s = 900.0;

// Parses the whole schedule; every line is checked (forecast_problem, times in order)
// before anything is returned. Forecast i gets sequence first_sequence + i and issuer
// `issuer`. Throws ScheduleError naming the first bad line.
std::vector<Forecast> parse_forecast_schedule(const std::string &text, const std::string &source,
                                              std::uint32_t first_sequence,
                                              const std::string &issuer);

// The day's forecasts (a parsed schedule, e.g. scenarios/forecasts/morning_peak.csv:
// 15-minute slots per direction) as a book, each accepted at its issue time. Throws
// ScheduleError naming `source` if the book refuses one (it is checked against limits).
ForecastBook day_forecasts(const std::vector<Forecast> &schedule, const std::string &source,
                           const ForecastLimits &limits = {});

// The issuer of the forecasts of a scenario's day_forecast file.
inline constexpr const char *kDayForecastIssuer = "day_forecast";

// A scenario's day_forecast file (config::Scenario::day_forecast_file) read, parsed and
// booked (day_forecasts, sequences from 1, issuer kDayForecastIssuer) against `limits`,
// without the slots issued after limits.max_time_s (the run's end); an empty book when the scenario
// names none. Throws config::ConfigError naming the scenario's key and the file's bad line.
ForecastBook scenario_day_forecasts(const std::string &file, const std::string &scenario_file,
                                    const ForecastLimits &limits);

// The Kp in force for the direction at now_s [-]: a live forecast (the operator's,
// ifom_forecast) in force then overrides the day's file from its valid_from_s until its
// validity ends; else the day's forecast in force; none when neither covers now_s.
std::optional<double> kp_in_force(const ForecastBook &day, const ForecastBook &live,
                                  Direction direction, double now_s);

} // namespace ifom::ats
