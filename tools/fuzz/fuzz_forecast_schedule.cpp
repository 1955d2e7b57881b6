// Fuzz target: the forecast schedule parser (ats/core forecast_schedule.hpp), the text of
// a day-forecast CSV or of an operator's schedule file (ifom_forecast --schedule). A
// refused schedule throws ScheduleError naming the source and line; an accepted one
// holds only forecasts within the bounds, in order, and books as the day's forecasts.
#include "fuzz_target.hpp"

#include "ifom/ats/forecast_schedule.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace {

// A broken promise of the parser: reported, then abort() so that the fuzzer (or the
// corpus replay) stops on it with this input.
void check(bool holds, const char *what) {
  if (!holds) {
    std::cerr << "fuzz_forecast_schedule: " << what << "\n";
    std::abort();
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  const std::string text(reinterpret_cast<const char *>(data), size);
  const std::string source = "fuzz.csv";
  std::vector<ifom::ats::Forecast> schedule;
  try {
    schedule = ifom::ats::parse_forecast_schedule(text, source, 1, "fuzz");
  } catch (const ifom::ats::ScheduleError &error) {
    check(std::string(error.what()).rfind(source + ":", 0) == 0, "error does not name the file");
    return 0;
  }
  check(!schedule.empty(), "accepted an empty schedule");
  double last_s = 0.0;
  for (const ifom::ats::Forecast &f : schedule) {
    check(ifom::ats::forecast_problem(f).empty(), "accepted a forecast out of bounds");
    check(std::isfinite(f.issued_time_s) && f.issued_time_s >= last_s, "times out of order");
    last_s = f.issued_time_s;
  }
  try {
    (void)ifom::ats::day_forecasts(schedule, source);
  } catch (const ifom::ats::ScheduleError &error) {
    check(std::string(error.what()).rfind(source + ":", 0) == 0, "error does not name the file");
  }
  return 0;
}
