// The shared command line: strict numbers, --domain with its range and IFOM_DOMAIN_ID,
// --help/--version and the exit statuses.
#include "ifom/common/cli.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

using ifom::cli::CommandLine;

constexpr int kBadValue = 2;

// Sets or clears IFOM_DOMAIN_ID for one test and restores it afterwards.
class DomainEnv {
public:
  explicit DomainEnv(const char *value) {
    if (const char *old = std::getenv(ifom::cli::kDomainEnv)) {
      saved_ = old;
    }
    if (value != nullptr) {
      ::setenv(ifom::cli::kDomainEnv, value, 1);
    } else {
      ::unsetenv(ifom::cli::kDomainEnv);
    }
  }
  ~DomainEnv() {
    if (saved_) {
      ::setenv(ifom::cli::kDomainEnv, saved_->c_str(), 1);
    } else {
      ::unsetenv(ifom::cli::kDomainEnv);
    }
  }
  DomainEnv(const DomainEnv &) = delete;
  DomainEnv &operator=(const DomainEnv &) = delete;

private:
  std::optional<std::string> saved_;
};

// A program with --domain, a number and an integer, parsed from `args`.
struct Program {
  int domain = 0;
  double rate = 0.0;
  std::uint32_t sequence = 7;
  std::optional<int> status;

  explicit Program(std::vector<std::string> args, bool domain_required = false) {
    CommandLine command_line("prog", "a test program");
    command_line.add_domain(domain, domain_required);
    command_line.add_number("--rate", rate, "a rate", ifom::cli::Sign::non_negative);
    command_line.add_integer("--sequence", sequence, "a sequence number");
    args.insert(args.begin(), "prog");
    std::vector<const char *> argv;
    for (const auto &arg : args) {
      argv.push_back(arg.c_str());
    }
    status = command_line.parse(static_cast<int>(argv.size()), argv.data(), ifom::cli::kExitUsage,
                                kBadValue);
  }
};

TEST(CliNumbers, OnlyAWholeFiniteDecimalTextIsANumber) {
  EXPECT_EQ(ifom::cli::parse_number("1.5"), 1.5);
  EXPECT_EQ(ifom::cli::parse_number("-2"), -2.0);
  EXPECT_EQ(ifom::cli::parse_number("1e3"), 1000.0);
  for (const char *bad : {"", "1.5x", " 1", "1 ", "0x10", "inf", "nan", "1,5", "--1"}) {
    EXPECT_FALSE(ifom::cli::parse_number(bad)) << bad;
  }
}

TEST(CliNumbers, InfinityAndNanOnlyWhenTheProgramChecksThemItself) {
  EXPECT_TRUE(std::isnan(*ifom::cli::parse_number("nan", true)));
  EXPECT_TRUE(std::isinf(*ifom::cli::parse_number("inf", true)));
  EXPECT_FALSE(ifom::cli::parse_number("1.5x", true));
}

TEST(CliNumbers, IntegersAreNotTruncatedAndAreDecimal) {
  EXPECT_EQ(ifom::cli::parse_integer("12"), 12);
  EXPECT_EQ(ifom::cli::parse_integer("-3"), -3);
  EXPECT_EQ(ifom::cli::parse_integer("010"), 10); // not octal
  for (const char *bad : {"1.5", "1.0", "1e3", "0x10", "+1", " 1", "", "99999999999999999999"}) {
    EXPECT_FALSE(ifom::cli::parse_integer(bad)) << bad;
  }
}

TEST(CliNumbers, AFractionForAnIntegerOptionIsABadValueNotTruncated) {
  const Program p({"--sequence", "1.5"});
  EXPECT_EQ(p.status, kBadValue);
  EXPECT_EQ(p.sequence, 7u);
  EXPECT_EQ(Program({"--sequence", "-1"}).status, kBadValue); // outside uint32
  EXPECT_EQ(Program({"--sequence", "4294967296"}).status, kBadValue);
  EXPECT_EQ(Program({"--sequence", "4294967295"}).sequence, 4294967295u);
}

TEST(CliNumbers, ANumberOptionRefusesTextAndTheWrongSign) {
  EXPECT_EQ(Program({"--rate", "1.5"}).rate, 1.5);
  EXPECT_FALSE(Program({"--rate", "0"}).status);
  EXPECT_EQ(Program({"--rate", "1.5x"}).status, kBadValue);
  EXPECT_EQ(Program({"--rate", "-1"}).status, kBadValue);
}

TEST(CliDomain, TheRangeIsZeroTo232) {
  const DomainEnv env(nullptr);
  EXPECT_EQ(Program({"--domain", "0"}).domain, 0);
  EXPECT_EQ(Program({"--domain", "232"}).domain, 232);
  EXPECT_FALSE(Program({"--domain", "232"}).status);
  for (const char *bad : {"233", "-1", "1.5", "x", ""}) {
    EXPECT_EQ(Program({"--domain", bad}).status, kBadValue) << bad;
  }
}

TEST(CliDomain, TheEnvironmentGivesTheDomainWhenTheCommandLineDoesNot) {
  const DomainEnv env("17");
  EXPECT_EQ(Program({}).domain, 17);
  EXPECT_EQ(Program({"--domain", "3"}).domain, 3); // the command line wins
  const Program required({}, true);
  EXPECT_FALSE(required.status);
  EXPECT_EQ(required.domain, 17);
}

TEST(CliDomain, AnEmptyOrUnsetEnvironmentLeavesTheDefault) {
  {
    const DomainEnv env("");
    EXPECT_EQ(Program({}).domain, 0);
    EXPECT_EQ(Program({}, true).status, ifom::cli::kExitUsage); // required, not given
  }
  const DomainEnv env(nullptr);
  EXPECT_EQ(Program({}).domain, 0);
}

TEST(CliDomain, ABadEnvironmentValueIsRefused) {
  const DomainEnv env("300");
  EXPECT_EQ(Program({}).status, kBadValue);
}

TEST(CliCommonOptions, HelpAndVersionEndWithZeroMistakesWithTheUsageStatus) {
  const DomainEnv env(nullptr);
  EXPECT_EQ(Program({"--help"}).status, 0);
  EXPECT_EQ(Program({"-h"}).status, 0);
  EXPECT_EQ(Program({"--version"}).status, 0);
  EXPECT_EQ(Program({"--bogus"}).status, ifom::cli::kExitUsage);
  EXPECT_EQ(Program({"--rate"}).status, ifom::cli::kExitUsage); // missing value
  EXPECT_EQ(Program({"stray"}).status, ifom::cli::kExitUsage);
  EXPECT_FALSE(Program({}).status);
}

TEST(CliCommonOptions, AnOptionGivenTwiceTakesItsLastValue) {
  const DomainEnv env(nullptr);
  const Program p({"--domain", "3", "--domain", "4"});
  EXPECT_FALSE(p.status);
  EXPECT_EQ(p.domain, 4);
}

} // namespace

// RUN_DIR and --domain of the tools that follow a run: the run folder's domain.txt
// unless --domain was given; a folder without a domain id is refused.
TEST(CliRunDir, TheRunFolderGivesTheDomainUnlessTheCommandLineDoes) {
  const DomainEnv env(nullptr);
  const std::filesystem::path run =
      std::filesystem::temp_directory_path() / ("ifom-test-run-" + std::to_string(::getpid()));
  std::filesystem::create_directories(run);
  const auto take = [&run](std::vector<std::string> args, int &domain) {
    CommandLine command_line("prog", "a test program");
    std::string run_dir;
    CLI::Option *domain_option = command_line.add_run_dir(run_dir, domain, "");
    args.insert(args.begin(), "prog");
    std::vector<const char *> argv;
    for (const auto &arg : args) {
      argv.push_back(arg.c_str());
    }
    EXPECT_FALSE(command_line.parse(static_cast<int>(argv.size()), argv.data()));
    EXPECT_EQ(run_dir, run.string());
    return ifom::cli::take_run_domain(run_dir, *domain_option, domain);
  };
  int domain = 0;
  EXPECT_FALSE(take({run.string()}, domain)); // no domain.txt
  std::ofstream(run / "domain.txt") << "x12\n";
  EXPECT_FALSE(take({run.string()}, domain)); // not a domain id
  std::ofstream(run / "domain.txt") << "42\n";
  EXPECT_TRUE(take({run.string()}, domain));
  EXPECT_EQ(domain, 42);
  EXPECT_TRUE(take({run.string(), "--domain", "7"}, domain));
  EXPECT_EQ(domain, 7);
  std::filesystem::remove_all(run);
}
