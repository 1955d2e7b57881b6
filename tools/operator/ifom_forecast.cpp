// ifom_forecast: an operator's passenger-flow forecasts into a running simulation.
//
//   ifom_forecast --domain N --direction up|down --kp X [--sequence N] [--valid-for S]
//                 [--at S] [--issuer NAME] [--wait S] [--repeat N [--rate R]]
//   ifom_forecast --domain N --schedule FILE [--lead S] [--sequence N] [--issuer NAME]
//                 [--wait S]
//
// Publishes one PassengerFlowForecast on ifom/ats/forecast (durable_state QoS) for the
// ATS of the run on DDS domain N (run_scenario.sh prints it and writes <run>/domain.txt).
// Without --at the forecast is for "now": the ATS stamps it with its simulated time on
// arrival and it is valid for --valid-for seconds (default 900, the paper's 15 minutes).
// With --at S it is issued at simulated time S and valid from S; a time the run has
// already passed (the ATS's simulated time, from its SimStatus) is refused, nothing sent
// (the ATS itself clamps a raw writer's forecast valid from a past time to now).
// Bad input is refused before anything is sent: every number against its bounds
// (docs/configuration.md, "Outside inputs"), the message naming the option. The tool waits (--wait,
// default 10 s) for the ATS to match, writes, and waits for the acknowledgment, so the forecast is
// delivered before the tool's participant goes away.
// With --schedule the tool replays a schedule file (format: ats/core/include/ifom/ats/
// forecast_schedule.hpp) over the run's simulated time: the whole file is checked
// first (nothing is sent if a line is bad), then each forecast is sent when the ATS's
// simulated time (its SimStatus, once per simulated second) reaches time_s - lead
// (default 5 s), issued and valid from its time_s, so that it comes into force at
// exactly time_s. The tool ends when the last one is acknowledged, or with status 3 if
// the run ends first.
// --repeat N sends the one forecast N times, --rate R a second of wall time (a burst, to
// test the ATS against a flood): the same sample each time, so the ATS accepts the first
// at most and refuses every repeat as a replay of its sequence number.
// --domain may be left out when IFOM_DOMAIN_ID names it. Numbers are read whole
// (ifom/common/cli.hpp): --sequence 1.5 is bad input, not 1.
// Exit status: 0 delivered; 2 bad input; 3 no ATS matched or no acknowledgment within
// --wait; 4 DDS error; 64 bad command line.
#include "ifom/ats/forecast_schedule.hpp"
#include "ifom/ats/mode_decision.hpp"
#include "ifom/common/cli.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitNotDelivered = 3;
constexpr int kExitDds = 4;
constexpr double kQuarterHour_s = 900.0;
constexpr std::size_t kMaxIssuerLength = 32; // string<32> in idl/ifom.idl
// Longer than any discovery or acknowledgment takes on one machine (a few seconds); a
// longer wait is a typing error [s].
constexpr double kMaxWait_s = 3600.0;
// A burst's rate: above 100,000 writes a second the tool no longer keeps the pace on one
// machine [1/s].
constexpr double kMaxRepeatRate_hz = 100000.0;

// The sample of a validated forecast (issue time -1 = "now", see the header).
ifom::msg::PassengerFlowForecast to_sample(const ifom::ats::Forecast &forecast) {
  ifom::msg::PassengerFlowForecast sample;
  sample.direction(forecast.direction == "up" ? ifom::msg::DIRECTION_UP
                                              : ifom::msg::DIRECTION_DOWN);
  sample.sequence_number(forecast.sequence);
  sample.kp(forecast.kp);
  sample.issued_time_s(forecast.issued_time_s);
  sample.valid_from_s(forecast.valid_from_s);
  sample.valid_until_s(forecast.valid_until_s);
  sample.issuer(forecast.issuer);
  return sample;
}

std::string text_of(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

using ForecastWriter = ifom::dds::Writer<ifom::msg::PassengerFlowForecastPubSubType>;

// Waits for the ATS's acknowledgment of everything written; false if it did not come in
// wait_s (a reliable writer's acknowledgment can take up to its heartbeat period).
bool acknowledged(ForecastWriter &writer, double wait_s) {
  if (!writer.wait_for_acknowledgments(
          std::chrono::milliseconds(static_cast<long>(wait_s * 1000.0)))) {
    std::cerr << "error: the ATS did not acknowledge within " << wait_s << " s\n";
    return false;
  }
  return true;
}

// The ATS's progress in simulated time, from its SimStatus samples.
class AtsClock {
public:
  void on_status(const ifom::msg::SimStatus &status) {
    if (status.participant().to_string() != "ats") {
      return;
    }
    std::lock_guard lock(mutex_);
    sim_time_s_ = status.sim_time_s();
    ended_ = status.state() == ifom::msg::PARTICIPANT_STATE_FINISHED ||
             status.state() == ifom::msg::PARTICIPANT_STATE_FAULT;
    ++samples_;
    changed_.notify_all();
  }
  // Waits until the ATS's simulated time reaches time_s. False if the run ended first
  // or no status came for stall_s of wall time.
  bool wait_until(double time_s, double stall_s) {
    std::unique_lock lock(mutex_);
    while (!(sim_time_s_ >= time_s) && !ended_) {
      const long before = samples_;
      changed_.wait_for(lock, std::chrono::duration<double>(stall_s),
                        [&] { return samples_ != before; });
      if (samples_ == before) {
        return false;
      }
    }
    return sim_time_s_ >= time_s;
  }
  double sim_time_s() {
    std::lock_guard lock(mutex_);
    return sim_time_s_;
  }

private:
  std::mutex mutex_;
  std::condition_variable changed_;
  double sim_time_s_{-1.0};
  bool ended_{false};
  long samples_{0};
};

} // namespace

int main(int argc, char **argv) {
  int domain = 0;
  std::optional<double> kp;
  std::optional<double> at_s;
  std::optional<double> valid_for_s;
  std::string direction;
  std::string schedule_file;
  std::string issuer = "operator";
  double wait_s = 10.0;
  double lead_s = 5.0;
  std::uint32_t repeat = 1;
  double repeat_rate_hz = 1000.0;
  auto sequence =
      static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::seconds>(
                                     std::chrono::system_clock::now().time_since_epoch())
                                     .count());
  ifom::cli::CommandLine command_line(
      "ifom_forecast",
      "An operator's passenger-flow forecasts into a running simulation: either one forecast "
      "(--direction and --kp) or a schedule replayed over the run's simulated time (--schedule).\n"
      "Exit status: 0 delivered; 2 bad input; 3 not delivered; 4 DDS error; 64 usage.");
  CLI::App &app = command_line.app();
  command_line.add_domain(domain, true)
      ->description("DDS domain of the run, 0 to 232 (run_scenario.sh prints it; "
                    "<run>/domain.txt; default: $IFOM_DOMAIN_ID)");
  CLI::Option *direction_option =
      app.add_option("--direction", direction, "up or down")->type_name("D");
  CLI::Option *kp_option = command_line.add_unchecked_number(
      "--kp", kp, "passenger flow coefficient for the next period, in [0, 100] [-]");
  command_line
      .add_integer("--sequence", sequence,
                   "the issuer's sequence number, increasing (default: seconds since the epoch, "
                   "so successive calls increase)")
      ->type_name("N");
  CLI::Option *valid_for_option =
      command_line
          .add_unchecked_number("--valid-for", valid_for_s,
                                "validity from the issue, in (0, 86400] [s] (default 900)")
          ->type_name("S");
  CLI::Option *at_option =
      command_line
          .add_unchecked_number(
              "--at", at_s,
              "simulated time of issue, in [0, 86400] and not already past [s] (default: "
              "now, stamped by the ATS)")
          ->type_name("S");
  app.add_option("--issuer", issuer, "who issues it (default operator)")->type_name("NAME");
  command_line
      .add_unchecked_number("--wait", wait_s,
                            "how long to wait for the ATS and its acknowledgment, in (0, 3600] [s] "
                            "(default 10)")
      ->type_name("S");
  app.add_option("--schedule", schedule_file,
                 "replay FILE (CSV time_s,direction,kp[,valid_for_s]) over the run's simulated "
                 "time; the sequence numbers count up from --sequence")
      ->type_name("FILE")
      ->excludes(direction_option, kp_option, valid_for_option, at_option);
  command_line
      .add_unchecked_number(
          "--lead", lead_s,
          "send each scheduled forecast S simulated seconds before its time, in [0, "
          "86400] (default 5)")
      ->type_name("S");
  CLI::Option *repeat_option =
      command_line
          .add_integer("--repeat", repeat,
                       "send the forecast N times, the same sample each time: the ATS refuses "
                       "every repeat as a replay of its sequence (a burst; default 1)")
          ->type_name("N");
  command_line
      .add_unchecked_number("--rate", repeat_rate_hz,
                            "the --repeat burst's writes per second of wall time, in (0, 100000] "
                            "(default 1000)")
      ->type_name("R");
  repeat_option->excludes("--schedule");
  if (const auto status = command_line.parse(argc, argv, ifom::cli::kExitUsage, kExitBadInput)) {
    return *status;
  }
  const bool replay = !schedule_file.empty();
  if (!replay && (!kp || direction.empty())) {
    std::cerr << "ifom_forecast: give either --direction and --kp, or --schedule (not both)\n\n"
              << app.help();
    return ifom::cli::kExitUsage;
  }
  std::vector<ifom::ats::Forecast> forecasts;
  std::string problem;
  if (replay) {
    std::ifstream in(schedule_file);
    if (!in) {
      std::cerr << "error: " << schedule_file << ": cannot be read, nothing sent\n";
      return kExitBadInput;
    }
    std::stringstream text;
    text << in.rdbuf();
    try {
      forecasts = ifom::ats::parse_forecast_schedule(text.str(), schedule_file, sequence, issuer);
    } catch (const ifom::ats::ScheduleError &error) {
      std::cerr << "error: schedule refused, nothing sent: " << error.what() << "\n";
      return kExitBadInput;
    }
    if (!(lead_s >= 0.0 && lead_s <= ifom::config::kMaxDuration_s)) {
      problem = "--lead " + text_of(lead_s) +
                " s: must be in [0, 86400] s (one operating day, the longest run)";
    }
  } else if (at_s && !(*at_s >= 0.0 && *at_s <= ifom::config::kMaxDuration_s)) {
    problem = "--at " + text_of(*at_s) +
              " s: the simulated time of issue must be in [0, 86400] s (one operating day, the "
              "longest run)";
  } else if (valid_for_s &&
             !(*valid_for_s > 0.0 && *valid_for_s <= ifom::ats::kMaxForecastValidity_s)) {
    problem = "--valid-for " + text_of(*valid_for_s) +
              " s: the validity must be in (0, 86400] s (one operating day, the longest run)";
  } else {
    // "now" is sent as issue time -1: the ATS stamps it (ats/README.md).
    const double issued_s = at_s.value_or(-1.0);
    forecasts.push_back({direction, sequence, *kp, issued_s, issued_s,
                         issued_s + valid_for_s.value_or(kQuarterHour_s), issuer});
    problem = ifom::ats::forecast_problem(forecasts.front());
  }
  if (problem.empty() && issuer.size() > kMaxIssuerLength) {
    problem = "--issuer: at most 32 characters";
  }
  if (problem.empty() && repeat == 0) {
    problem = "--repeat 0: send at least once";
  }
  if (problem.empty() && !(repeat_rate_hz > 0.0 && repeat_rate_hz <= kMaxRepeatRate_hz)) {
    problem = "--rate " + text_of(repeat_rate_hz) + " /s: must be in (0, 100000] /s";
  }
  if (problem.empty() && !(wait_s > 0.0 && wait_s <= kMaxWait_s)) {
    problem = "--wait " + text_of(wait_s) + " s: must be in (0, 3600] s";
  }
  if (!problem.empty()) {
    std::cerr << "error: forecast refused, nothing sent: " << problem << "\n";
    return kExitBadInput;
  }
  try {
    const std::filesystem::path qos = IFOM_QOS_PROFILES;
    ifom::dds::Participant participant("operator.forecast", domain, qos);
    ForecastWriter writer(participant, ifom::dds::kTopicForecast,
                          ifom::dds::QosKind::durable_state);
    AtsClock clock;
    std::unique_ptr<ifom::dds::Reader<ifom::msg::SimStatusPubSubType>> status;
    if (replay || at_s) {
      status = std::make_unique<ifom::dds::Reader<ifom::msg::SimStatusPubSubType>>(
          participant, ifom::dds::kTopicSimStatus, ifom::dds::QosKind::durable_state,
          [&clock](const ifom::msg::SimStatus &sample) { clock.on_status(sample); });
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
    while (writer.matched_readers() == 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20)); // discovery, wall time
    }
    if (writer.matched_readers() == 0) {
      std::cerr << "error: no ATS on domain " << domain << " within " << wait_s << " s\n";
      return kExitNotDelivered;
    }
    if (at_s) {
      if (!clock.wait_until(0.0, wait_s)) {
        std::cerr << "error: no simulated time from the ATS within " << wait_s << " s\n";
        return kExitNotDelivered;
      }
      if (*at_s < clock.sim_time_s()) {
        std::cerr << "error: forecast refused, nothing sent: --at " << *at_s
                  << " s is already past, the run is at " << clock.sim_time_s()
                  << " s (give a later time, or no --at for now)\n";
        return kExitBadInput;
      }
    }
    for (std::size_t k = 0; k < forecasts.size(); ++k) {
      const ifom::ats::Forecast &f = forecasts[k];
      if (replay && !clock.wait_until(f.issued_time_s - lead_s, wait_s)) {
        std::cerr << "error: the run ended or stalled at simulated time " << clock.sim_time_s()
                  << " s; " << forecasts.size() - k << " of " << forecasts.size()
                  << " forecasts not sent\n";
        return kExitNotDelivered;
      }
      ifom::msg::PassengerFlowForecast sample = to_sample(f);
      // Acknowledged below, not one by one (see acknowledged()); a burst's writes paced
      // from its start, so that a slow write does not lower the rate.
      const auto start = std::chrono::steady_clock::now();
      for (std::uint32_t n = 0; n < repeat; ++n) {
        std::this_thread::sleep_until(start + std::chrono::duration<double>(n / repeat_rate_hz));
        writer.write(sample);
      }
      std::cout << "ifom_forecast: sent " << f.direction << " Kp " << f.kp << " (sequence "
                << f.sequence;
      if (repeat > 1) {
        std::cout << ", " << repeat << " times in "
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
                  << " s";
      }
      if (replay) {
        std::cout << ", for " << f.issued_time_s << " s, sent at " << clock.sim_time_s() << " s";
      }
      std::cout << ")" << std::endl;
    }
    if (!acknowledged(writer, wait_s)) {
      return kExitNotDelivered;
    }
    std::cout << "ifom_forecast: " << forecasts.size() << " forecast(s) delivered" << std::endl;
    participant.close();
  } catch (const ifom::dds::DdsError &error) {
    std::cerr << "error: " << error.what() << "\n";
    return kExitDds;
  }
  return kExitOk;
}
