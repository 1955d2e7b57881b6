// The command line of every program (the four nodes and the tools), on CLI11: one
// place for the options they share (--domain with its range and IFOM_DOMAIN_ID,
// --help, --version), strict numbers, and the mapping of errors to exit statuses.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace ifom::cli {

// The largest DDS domain id whose RTPS ports (7400 + 250 x domain + offsets, the
// specification's default port mapping) stay below 65536 [-].
constexpr int kMaxDomainId = 232;
// The environment variable a domain id is taken from when --domain is not given.
constexpr const char *kDomainEnv = "IFOM_DOMAIN_ID";
// Exit status of a bad command line (EX_USAGE, sysexits.h), the programs' convention.
constexpr int kExitUsage = 64;

// A decimal number that is the whole text and finite ("1.5", "-2", "1e3"); none for
// anything else ("1.5x", " 1", "0x10", "inf", "nan", ""). With `allow_non_finite`, "inf"
// and "nan" are numbers too (for a program that checks its values itself and names them).
std::optional<double> parse_number(std::string_view text, bool allow_non_finite = false);
// A decimal integer that is the whole text ("12", "-3"); none for "1.5", "1e3", "0x10",
// "+1", " 1" or a value outside long long.
std::optional<long long> parse_integer(std::string_view text);
// A DDS domain id 0..kMaxDomainId as a whole decimal integer; none otherwise.
std::optional<int> parse_domain_id(std::string_view text);
// The domain of a tool that follows the run in `run_dir` (a run folder of
// launch_scripts/run_scenario.sh): left as it is when --domain (`domain_option`) was
// given, else the first line of the folder's domain.txt. False, with the message on
// stderr, when the file is missing or holds no domain id.
bool take_run_domain(const std::filesystem::path &run_dir, const CLI::Option &domain_option,
                     int &domain);

// Which numbers an option takes.
enum class Sign { any, non_negative, positive };

// One program's command line: a CLI11 app with --help (-h) and --version.
class CommandLine {
public:
  CommandLine(const std::string &program, const std::string &description);

  CLI::App &app() { return app_; }

  // --domain N: the DDS domain id 0..232, default $IFOM_DOMAIN_ID, else `domain_id`
  // as given. `required`: one of the two must give it.
  CLI::Option *add_domain(int &domain_id, bool required = false);
  // RUN_DIR, a run folder of launch_scripts/run_scenario.sh (`more`: what else the tool
  // takes from it, "; ..."), and --domain N, by default RUN_DIR's (take_run_domain).
  // Returns the --domain option.
  CLI::Option *add_run_dir(std::string &run_dir, int &domain_id, const std::string &more);
  // A number option parsed by parse_number, refused when it has not the sign asked for.
  CLI::Option *add_number(const std::string &name, double &target, const std::string &description,
                          Sign sign = Sign::any);
  CLI::Option *add_number(const std::string &name, std::optional<double> &target,
                          const std::string &description, Sign sign = Sign::any);
  // A number option that takes "inf" and "nan" too: the program checks the value itself.
  CLI::Option *add_unchecked_number(const std::string &name, double &target,
                                    const std::string &description);
  CLI::Option *add_unchecked_number(const std::string &name, std::optional<double> &target,
                                    const std::string &description);
  // An integer option parsed by parse_integer, refused outside T's range.
  template <typename T>
  CLI::Option *add_integer(const std::string &name, T &target, const std::string &description) {
    static_assert(std::is_integral_v<T>);
    return app_.add_option_function<std::string>(
        name,
        [name, &target](const std::string &text) {
          const auto value = parse_integer(text);
          if (!value || !fits<T>(*value)) {
            throw CLI::ValidationError(name, "expected an integer " + range_text<T>() + ", got '" +
                                                 text + "'");
          }
          target = static_cast<T>(*value);
        },
        description);
  }

  // Parses argv. None: go on. Otherwise the program should return the status given:
  // 0 after --help or --version (printed to stdout); `bad_value_status` when a value
  // cannot be read (not a number, a domain id out of range); `usage_status` for any
  // other mistake (unknown option, missing value, missing required option). The
  // problem and the usage go to stderr.
  std::optional<int> parse(int argc, const char *const *argv, int usage_status = kExitUsage,
                           std::optional<int> bad_value_status = std::nullopt);

private:
  template <typename T> static bool fits(long long value) {
    if constexpr (std::is_unsigned_v<T>) {
      return value >= 0 && static_cast<unsigned long long>(value) <= std::numeric_limits<T>::max();
    } else {
      return value >= std::numeric_limits<T>::min() && value <= std::numeric_limits<T>::max();
    }
  }
  template <typename T> static std::string range_text() {
    return std::to_string(std::numeric_limits<T>::min()) + ".." +
           std::to_string(std::numeric_limits<T>::max());
  }

  std::string program_;
  CLI::App app_;
};

} // namespace ifom::cli
