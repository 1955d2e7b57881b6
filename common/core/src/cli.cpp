#include "ifom/common/cli.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>

namespace ifom::cli {

std::optional<double> parse_number(std::string_view text, bool allow_non_finite) {
  double value{};
  const char *end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (text.empty() || result.ec != std::errc() || result.ptr != end ||
      (!allow_non_finite && !std::isfinite(value))) {
    return std::nullopt;
  }
  return value;
}

std::optional<long long> parse_integer(std::string_view text) {
  long long value{};
  const char *end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (text.empty() || result.ec != std::errc() || result.ptr != end) {
    return std::nullopt;
  }
  return value;
}

std::optional<int> parse_domain_id(std::string_view text) {
  const auto value = parse_integer(text);
  if (!value || *value < 0 || *value > kMaxDomainId) {
    return std::nullopt;
  }
  return static_cast<int>(*value);
}

namespace {
std::optional<int> run_domain(const std::filesystem::path &run_dir) {
  std::ifstream in(run_dir / "domain.txt");
  std::string line;
  if (!in || !std::getline(in, line)) {
    return std::nullopt;
  }
  return parse_domain_id(line);
}
} // namespace

bool take_run_domain(const std::filesystem::path &run_dir, const CLI::Option &domain_option,
                     int &domain) {
  if (domain_option.count() > 0) {
    return true;
  }
  const auto id = run_domain(run_dir);
  if (!id) {
    std::cerr << "error: " << (run_dir / "domain.txt").string()
              << ": no domain id (is it a run folder?)\n";
    return false;
  }
  domain = *id;
  return true;
}

CommandLine::CommandLine(const std::string &program, const std::string &description)
    : program_(program), app_(description, program) {
  app_.set_version_flag("--version", program + " " + IFOM_VERSION);
  // An option given twice takes its last value, as the hand-written parsers did (a
  // wrapper such as forecast.sh may pass --domain before the user's own).
  app_.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

CLI::Option *CommandLine::add_run_dir(std::string &run_dir, int &domain_id,
                                      const std::string &more) {
  app_.add_option("RUN_DIR", run_dir,
                  "the run folder (launch_scripts/run_scenario.sh): its domain.txt gives the "
                  "domain" +
                      more)
      ->type_name("DIR");
  return add_domain(domain_id)->description(
      "DDS domain of the run, 0 to 232 (default: RUN_DIR/domain.txt, else $IFOM_DOMAIN_ID)");
}

CLI::Option *CommandLine::add_domain(int &domain_id, bool required) {
  CLI::Option *option = app_.add_option_function<std::string>(
      "--domain",
      [&domain_id](const std::string &text) {
        const auto value = parse_domain_id(text);
        if (!value) {
          throw CLI::ValidationError("--domain (or " + std::string(kDomainEnv) + ")",
                                     "expected a domain id 0.." + std::to_string(kMaxDomainId) +
                                         ", got '" + text + "'");
        }
        domain_id = *value;
      },
      "DDS domain id 0.." + std::to_string(kMaxDomainId) + " (default: $" + kDomainEnv +
          (required ? ")" : ", else " + std::to_string(domain_id) + ")"));
  option->envname(kDomainEnv)->type_name("N");
  if (required) {
    option->required();
  }
  return option;
}

namespace {

// The number of `text`, or a ValidationError naming the option.
double checked_number(const std::string &name, const std::string &text, Sign sign,
                      bool allow_non_finite) {
  const auto value = parse_number(text, allow_non_finite);
  if (!value || (sign == Sign::non_negative && *value < 0.0) ||
      (sign == Sign::positive && *value <= 0.0)) {
    const char *kind = sign == Sign::positive       ? "a positive number"
                       : sign == Sign::non_negative ? "a non-negative number"
                                                    : "a number";
    throw CLI::ValidationError(name, std::string("expected ") + kind + ", got '" + text + "'");
  }
  return *value;
}

} // namespace

namespace {

// A number option that stores into `target` (a double or an optional one).
template <typename Target>
CLI::Option *number_option(CLI::App &app, const std::string &name, Target &target,
                           const std::string &description, Sign sign,
                           bool allow_non_finite = false) {
  return app
      .add_option_function<std::string>(
          name,
          [name, &target, sign, allow_non_finite](const std::string &text) {
            target = checked_number(name, text, sign, allow_non_finite);
          },
          description)
      ->type_name("X");
}

} // namespace

CLI::Option *CommandLine::add_number(const std::string &name, double &target,
                                     const std::string &description, Sign sign) {
  return number_option(app_, name, target, description, sign);
}

CLI::Option *CommandLine::add_number(const std::string &name, std::optional<double> &target,
                                     const std::string &description, Sign sign) {
  return number_option(app_, name, target, description, sign);
}

CLI::Option *CommandLine::add_unchecked_number(const std::string &name, double &target,
                                               const std::string &description) {
  return number_option(app_, name, target, description, Sign::any, true);
}

CLI::Option *CommandLine::add_unchecked_number(const std::string &name,
                                               std::optional<double> &target,
                                               const std::string &description) {
  return number_option(app_, name, target, description, Sign::any, true);
}

std::optional<int> CommandLine::parse(int argc, const char *const *argv, int usage_status,
                                      std::optional<int> bad_value_status) {
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp &) {
    std::cout << app_.help();
    return 0;
  } catch (const CLI::CallForAllHelp &) {
    std::cout << app_.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion &error) {
    std::cout << error.what() << "\n";
    return 0;
  } catch (const CLI::ParseError &error) {
    std::cerr << program_ << ": " << error.what() << "\n\n" << app_.help();
    const bool bad_value = dynamic_cast<const CLI::ValidationError *>(&error) != nullptr ||
                           dynamic_cast<const CLI::ConversionError *>(&error) != nullptr;
    return bad_value ? bad_value_status.value_or(usage_status) : usage_status;
  }
  return std::nullopt;
}

} // namespace ifom::cli
