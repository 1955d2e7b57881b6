// ifom_forecast: an operator's passenger-flow forecast into a running simulation.
//
//   ifom_forecast --domain N --direction up|down --kp X [--sequence N] [--valid-for S]
//                 [--at S] [--issuer NAME] [--wait S]
//
// Publishes one PassengerFlowForecast on ifom/ats/forecast (durable_state QoS) for the
// ATS of the run on DDS domain N (run_scenario.sh prints it and writes <run>/domain.txt).
// Without --at the forecast is for "now": the ATS stamps it with its simulated time on
// arrival and it is valid for --valid-for seconds (default 900, the paper's 15 minutes).
// With --at S it is issued at simulated time S and valid from S.
// Bad input is refused before anything is sent. The tool waits (--wait, default 10 s)
// for the ATS to match, writes, and waits for the acknowledgment, so the forecast is
// delivered before the tool's participant goes away.
// Exit status: 0 delivered; 2 bad input; 3 no ATS matched or no acknowledgment within
// --wait; 4 DDS error; 64 bad command line.
#include "ifom/ats/mode_decision.hpp"
#include "ifom/dds/participant.hpp"
#include "ifom/dds/run_reporter.hpp"

#include <charconv>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitNotDelivered = 3;
constexpr int kExitDds = 4;
constexpr int kExitUsage = 64;
constexpr double kQuarterHour_s = 900.0;
constexpr std::size_t kMaxIssuerLength = 32; // string<32> in idl/ifom.idl

constexpr const char *kUsage =
    "usage: ifom_forecast --domain N --direction up|down --kp X [--sequence N]\n"
    "                     [--valid-for S] [--at S] [--issuer NAME] [--wait S]\n"
    "  --domain N       DDS domain of the run (run_scenario.sh prints it; <run>/domain.txt)\n"
    "  --direction D    up or down\n"
    "  --kp X           passenger flow coefficient for the next period, finite, >= 0 [-]\n"
    "  --sequence N     the issuer's sequence number, increasing (default: seconds since\n"
    "                   the epoch, so successive calls increase)\n"
    "  --valid-for S    validity from the issue [s] (default 900)\n"
    "  --at S           simulated time of issue [s] (default: now, stamped by the ATS)\n"
    "  --issuer NAME    who issues it (default operator)\n"
    "  --wait S         how long to wait for the ATS and its acknowledgment [s] (default 10)\n"
    "Exit status: 0 delivered; 2 bad input; 3 not delivered; 4 DDS error; 64 usage.\n";

std::optional<double> number(const char *text) {
  double value{};
  const char *end = text + std::strlen(text);
  const auto result = std::from_chars(text, end, value);
  if (result.ec != std::errc() || result.ptr != end) {
    return std::nullopt;
  }
  return value;
}

} // namespace

int main(int argc, char **argv) {
  std::optional<int> domain;
  std::optional<double> kp;
  std::optional<double> at_s;
  std::string direction;
  std::string issuer = "operator";
  double valid_for_s = kQuarterHour_s;
  double wait_s = 10.0;
  auto sequence =
      static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::seconds>(
                                     std::chrono::system_clock::now().time_since_epoch())
                                     .count());
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return kExitOk;
    }
    if (i + 1 >= argc) {
      std::cerr << "ifom_forecast: " << arg << " needs a value (or is unknown)\n" << kUsage;
      return kExitUsage;
    }
    const char *value = argv[++i];
    const auto parsed = number(value);
    if (arg == "--direction") {
      direction = value;
    } else if (arg == "--issuer") {
      issuer = value;
    } else if (arg == "--domain" || arg == "--kp" || arg == "--sequence" || arg == "--valid-for" ||
               arg == "--at" || arg == "--wait") {
      if (!parsed) {
        std::cerr << "error: " << arg << ": '" << value << "' is not a number\n";
        return kExitBadInput;
      }
      if (arg == "--domain") {
        domain = static_cast<int>(*parsed);
      } else if (arg == "--kp") {
        kp = *parsed;
      } else if (arg == "--sequence") {
        if (*parsed < 0.0 || *parsed > 4294967295.0) {
          std::cerr << "error: --sequence: must be in [0, 4294967295]\n";
          return kExitBadInput;
        }
        sequence = static_cast<std::uint32_t>(*parsed);
      } else if (arg == "--valid-for") {
        valid_for_s = *parsed;
      } else if (arg == "--at") {
        at_s = *parsed;
      } else {
        wait_s = *parsed;
      }
    } else {
      std::cerr << "ifom_forecast: unknown option " << arg << "\n" << kUsage;
      return kExitUsage;
    }
  }
  if (!domain || !kp || direction.empty()) {
    std::cerr << "ifom_forecast: --domain, --direction and --kp are required\n" << kUsage;
    return kExitUsage;
  }
  // "now" is sent as issue time -1: the ATS stamps it (ats/README.md).
  const double issued_s = at_s.value_or(-1.0);
  const ifom::ats::Forecast forecast{
      direction, sequence, *kp, issued_s, issued_s, issued_s + valid_for_s, issuer};
  std::string problem = ifom::ats::forecast_problem(forecast);
  if (problem.empty() && at_s && *at_s < 0.0) {
    problem = "--at must be >= 0";
  }
  if (problem.empty() && issuer.size() > kMaxIssuerLength) {
    problem = "--issuer: at most 32 characters";
  }
  if (problem.empty() && !(wait_s > 0.0)) {
    problem = "--wait must be > 0";
  }
  if (!problem.empty()) {
    std::cerr << "error: forecast refused, nothing sent: " << problem << "\n";
    return kExitBadInput;
  }
  try {
    const std::filesystem::path qos = IFOM_QOS_PROFILES;
    ifom::dds::Participant participant("operator.forecast", *domain, qos);
    ifom::dds::Writer<ifom::msg::PassengerFlowForecastPubSubType> writer(
        participant, ifom::dds::kTopicForecast, ifom::dds::QosKind::durable_state);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
    while (writer.matched_readers() == 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20)); // discovery, wall time
    }
    if (writer.matched_readers() == 0) {
      std::cerr << "error: no ATS on domain " << *domain << " within " << wait_s << " s\n";
      return kExitNotDelivered;
    }
    ifom::msg::PassengerFlowForecast sample;
    sample.direction(direction == "up" ? ifom::msg::DIRECTION_UP : ifom::msg::DIRECTION_DOWN);
    sample.sequence_number(sequence);
    sample.kp(*kp);
    sample.issued_time_s(forecast.issued_time_s);
    sample.valid_from_s(forecast.valid_from_s);
    sample.valid_until_s(forecast.valid_until_s);
    sample.issuer(issuer);
    writer.write(sample);
    if (!writer.wait_for_acknowledgments(
            std::chrono::milliseconds(static_cast<long>(wait_s * 1000.0)))) {
      std::cerr << "error: the ATS did not acknowledge within " << wait_s << " s\n";
      return kExitNotDelivered;
    }
    participant.close();
  } catch (const ifom::dds::DdsError &error) {
    std::cerr << "error: " << error.what() << "\n";
    return kExitDds;
  }
  std::cout << "ifom_forecast: delivered " << direction << " Kp " << *kp << " (sequence "
            << sequence << ")\n";
  return kExitOk;
}
