// System tier, the fleet across hosts (docs/deployment.md): the ATS and the OC in one
// network namespace, the plants and VOBCs in another, joined by a veth pair (a stand-in
// for two machines), one launcher per namespace (--only) over the UDP-only QoS profile.
// The lock-step makes the recordings those of the same run on one host, byte for byte:
// - with default discovery (multicast over the veth), and the report from the parts;
// - with a discovery server in the wayside namespace and no multicast route;
// - over a link that delays each frame by 2 ms and loses 5 % of them (lossy_link in a
//   third namespace between two veth pairs: this kernel has no netem).
// Needs root (ip netns, veth); without it the tests fail and say so.
#include "process.hpp"
#include "system_run.hpp"

#include "ifom/dds/domain_lock.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ifom::test::ChildProcess;
using ifom::test::fresh_dir;
using ifom::test::kBuild;
using ifom::test::kRunTimeout;
using ifom::test::kSource;
using ifom::test::launch;
using ifom::test::read_file;
using ifom::test::run_command;

const fs::path kScenario = kSource / "scenarios" / "three_vehicle_ifom_15s.yaml";
const fs::path kDefaultQos = kSource / "config" / "qos_profiles.xml";
const fs::path kUdpQos = kSource / "config" / "qos_profiles_udp.xml";

// The children are spawned by path: env finds ip on the PATH.
std::vector<std::string> on_path(std::vector<std::string> argv) {
  argv.insert(argv.begin(), "/usr/bin/env");
  return argv;
}

// Runs `ip` (or any command); throws with its output when it fails.
std::string command(const std::vector<std::string> &argv, const fs::path &log) {
  if (run_command(on_path(argv), log, 30s) != 0) {
    std::string line;
    for (const auto &arg : argv) {
      line += arg + " ";
    }
    throw std::runtime_error(line + "failed: " + read_file(log));
  }
  return read_file(log);
}

// Throws unless the test runs as root (ip netns add, veth): a clear failure, no skip.
bool require_root() {
  if (::geteuid() != 0) {
    throw std::runtime_error("the cross-host tests need root (ip netns add, veth); "
                             "run them as root");
  }
  return true;
}

// Two network namespaces, "wayside" and "vehicles", with 10.77.<domain>.1 and .2 and a
// multicast route on each end (the default discovery's announcements go to
// 239.255.0.1), joined by a veth pair or, `through_link`, each by a veth pair to a
// third namespace "link" (devices lw and lv, for lossy_link); deleted (with the veths)
// when the object goes. Names carry the domain id and this process's id, so that
// parallel runs never share one.
class TwoHosts {
public:
  TwoHosts(int domain, const fs::path &dir, bool through_link) : log_(dir / "netns.log") {
    const std::string tag = std::to_string(domain) + "-" + std::to_string(::getpid());
    const std::string net = "10.77." + std::to_string(domain) + ".";
    wayside_ = {"ifom-wayside-" + tag, "wayside0", net + "1"};
    vehicles_ = {"ifom-vehicles-" + tag, "vehicles0", net + "2"};
    link_ = "ifom-link-" + tag;
    for (const std::string &ns : {wayside_.ns, vehicles_.ns, link_}) {
      if (ns != link_ || through_link) {
        command({"ip", "netns", "add", ns}, log_);
        created_.names.push_back(ns);
      }
    }
    if (through_link) {
      for (const auto &[host, end] : {std::pair{&wayside_, "lw"}, std::pair{&vehicles_, "lv"}}) {
        command({"ip", "link", "add", host->dev, "netns", host->ns, "type", "veth", "peer", "name",
                 end, "netns", link_},
                log_);
        command({"ip", "-n", link_, "link", "set", end, "up"}, log_);
      }
    } else {
      command({"ip", "link", "add", wayside_.dev, "netns", wayside_.ns, "type", "veth", "peer",
               "name", vehicles_.dev, "netns", vehicles_.ns},
              log_);
    }
    for (const Host *host : {&wayside_, &vehicles_}) {
      command({"ip", "-n", host->ns, "link", "set", "lo", "up"}, log_);
      command({"ip", "-n", host->ns, "addr", "add", host->addr + "/24", "dev", host->dev}, log_);
      command({"ip", "-n", host->ns, "link", "set", host->dev, "up"}, log_);
      command({"ip", "-n", host->ns, "route", "add", "224.0.0.0/4", "dev", host->dev}, log_);
    }
  }
  TwoHosts(const TwoHosts &) = delete;
  TwoHosts &operator=(const TwoHosts &) = delete;

  struct Host {
    std::string ns, dev, addr;
  };
  const Host &wayside() const { return wayside_; }
  const Host &vehicles() const { return vehicles_; }
  const std::string &link() const { return link_; }
  // Deletes the multicast routes: no multicast leaves either namespace.
  void without_multicast() const {
    for (const Host *host : {&wayside_, &vehicles_}) {
      command({"ip", "-n", host->ns, "route", "del", "224.0.0.0/4", "dev", host->dev}, log_);
    }
  }

private:
  fs::path log_;
  Host wayside_, vehicles_;
  std::string link_;
  // the namespaces made so far: deleted (with their veths) also when the constructor throws
  struct Created {
    const fs::path &log;
    std::vector<std::string> names;
    ~Created() {
      for (const auto &ns : names) {
        run_command(on_path({"ip", "netns", "del", ns}), log, 30s);
      }
    }
  } created_{log_, {}};
};

std::vector<std::string> in_namespace(const std::string &ns, std::vector<std::string> argv) {
  argv.insert(argv.begin(), {"ip", "netns", "exec", ns});
  return on_path(argv);
}

// Runs the scenario with `argv` (a launcher's command line) and returns its wall time
// in seconds; the launcher must complete.
double timed_run(const std::vector<std::string> &argv, const fs::path &log) {
  const auto start = std::chrono::steady_clock::now();
  ChildProcess launcher(argv, log);
  const auto status = launcher.wait_for(kRunTimeout);
  EXPECT_EQ(status, std::optional<int>(0)) << read_file(log);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The run split over the two namespaces: ATS and OC in "wayside", the vehicles in
// "vehicles", each with its own launcher and run folder; both must complete. Returns
// the wall time until both have ended, in seconds.
double split_run(const TwoHosts &hosts, int domain, const fs::path &run,
                 const std::vector<std::string> &wayside_extra,
                 const std::vector<std::string> &vehicles_extra) {
  const std::vector<std::string> common{"--domain", std::to_string(domain), "--qos",
                                        kUdpQos.string()};
  auto args = [&](const std::string &only, const std::vector<std::string> &extra) {
    std::vector<std::string> all = common;
    all.insert(all.end(), {"--only", only});
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  };
  fs::create_directories(run);
  const auto start = std::chrono::steady_clock::now();
  ChildProcess wayside(in_namespace(hosts.wayside().ns, launch(kScenario, run / "wayside",
                                                               args("ats,oc", wayside_extra))),
                       run / "wayside.log");
  ChildProcess vehicles(in_namespace(hosts.vehicles().ns, launch(kScenario, run / "vehicles",
                                                                 args("vehicles", vehicles_extra))),
                        run / "vehicles.log");
  const auto wayside_status = wayside.wait_for(kRunTimeout);
  const auto vehicles_status = vehicles.wait_for(kRunTimeout);
  EXPECT_EQ(wayside_status, std::optional<int>(0)) << read_file(run / "wayside.log");
  EXPECT_EQ(vehicles_status, std::optional<int>(0)) << read_file(run / "vehicles.log");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Every CSV file in `reference` has an equal file (byte for byte) in `other`, and
// `other` has no CSV file more.
void expect_same_csv(const fs::path &reference, const fs::path &other) {
  std::vector<std::string> names;
  for (const auto &entry : fs::directory_iterator(reference)) {
    if (entry.path().extension() == ".csv") {
      names.push_back(entry.path().filename().string());
      EXPECT_TRUE(fs::exists(other / names.back())) << (other / names.back());
      EXPECT_TRUE(read_file(entry.path()) == read_file(other / names.back()))
          << entry.path() << " and " << (other / names.back()) << " differ";
    }
  }
  EXPECT_FALSE(names.empty()) << "no recordings in " << reference;
  std::size_t others = 0;
  for (const auto &entry : fs::directory_iterator(other)) {
    others += entry.path().extension() == ".csv" ? 1 : 0;
  }
  EXPECT_EQ(others, names.size()) << other;
}

// Each test: the namespaces on a domain of its own (held, shared with the two launchers,
// for the whole test), the run on one host (default profile, shared memory), then split
// over the namespaces; the recordings must be equal.
class AcrossHosts : public ::testing::Test {
protected:
  AcrossHosts()
      : root_(require_root()),
        dir_(fresh_dir(std::string("hosts_") +
                       ::testing::UnitTest::GetInstance()->current_test_info()->name())),
        lock_(ifom::dds::DomainLock::acquire()) {
    fs::create_directories(dir_);
    lock_.share();
  }
  // shared-memory segments of the one-host run's processes if they were killed (the
  // launcher cleans too, unless it was killed itself)
  ~AcrossHosts() override {
    run_command(on_path({"fastdds", "shm", "clean"}), dir_ / "shm_clean.log", 30s);
  }

  // The run on one host, then split with the launchers' extra options; logs the wall
  // times and their ratio. `check_report`: the reports of both must be equal too.
  void compare(const std::vector<std::string> &wayside_extra,
               const std::vector<std::string> &vehicles_extra, bool check_report = false) {
    // no report in the timed runs: the parts write none
    const double one_host_s =
        timed_run(launch(kScenario, dir_ / "one_host", {"--no-report"}), dir_ / "one_host.log");
    const double split_s =
        split_run(*hosts_, lock_.id(), dir_ / "split", wayside_extra, vehicles_extra);
    std::cout << "wall time: one host " << one_host_s << " s, across two namespaces " << split_s
              << " s (x" << split_s / one_host_s << ")\n";
    expect_same_csv(dir_ / "one_host" / "vehicles", dir_ / "split" / "vehicles" / "vehicles");
    expect_same_csv(dir_ / "one_host" / "operation", dir_ / "split" / "wayside" / "operation");
    if (!check_report) {
      return;
    }
    // the report of the parts copied into one folder, as docs/deployment.md tells a user
    const fs::path merged = dir_ / "split" / "wayside";
    fs::copy(dir_ / "split" / "vehicles" / "vehicles", merged / "vehicles",
             fs::copy_options::overwrite_existing | fs::copy_options::recursive);
    report(dir_ / "one_host");
    report(merged);
    EXPECT_TRUE(read_file(merged / "report.json") == read_file(dir_ / "one_host" / "report.json"))
        << "the reports differ";
  }

  void report(const fs::path &run) const {
    const fs::path log = run.string() + ".report.log";
    ASSERT_EQ(run_command({(kBuild / "tools" / "report" / "ifom_report").string(), "--run",
                           run.string(), "--scenario", kScenario.string()},
                          log, 120s),
              0)
        << read_file(log);
  }

  void make_hosts(bool through_link = false) {
    hosts_ = std::make_unique<TwoHosts>(lock_.id(), dir_, through_link);
  }

  bool root_; // first: nothing is made without root
  fs::path dir_;
  ifom::dds::DomainLock lock_;
  std::unique_ptr<TwoHosts> hosts_;
};

TEST_F(AcrossHosts, DefaultDiscoveryGivesTheRecordingsOfOneHost) {
  make_hosts();
  compare({}, {}, true); // and the report from the parts' folders
}

TEST_F(AcrossHosts, DiscoveryServerGivesTheRecordingsOfOneHost) {
  make_hosts();
  hosts_->without_multicast(); // the processes must find each other through the server
  const std::string server = hosts_->wayside().addr; // the server runs beside the ATS
  compare({"--discovery-server", server}, {"--discovery-client", server});
}

// Each frame 2 ms late, 5 % lost, both ways (seeded by the domain id): reliable QoS
// repairs the losses, the lock-step waits for the repairs.
TEST_F(AcrossHosts, DelayAndLossGiveTheRecordingsOfOneHost) {
  make_hosts(true);
  const fs::path log = dir_ / "lossy_link.log";
  ChildProcess link(
      in_namespace(hosts_->link(), {(kBuild / "tests" / "support" / "lossy_link").string(), "lw",
                                    "lv", "2", "0.05", std::to_string(lock_.id())}),
      log);
  compare({}, {});
  link.signal_group(SIGTERM);
  ASSERT_EQ(link.wait_for(30s), std::optional<int>(0)) << read_file(log);
  std::smatch counts;
  const std::string said = read_file(log);
  ASSERT_TRUE(
      std::regex_search(said, counts, std::regex("forwarded ([0-9]+) frames, lost ([0-9]+)")))
      << said;
  std::cout << "lossy_link: " << counts[0] << "\n";
  EXPECT_GT(std::stol(counts[2].str()), 0) << "the link lost nothing: the test tests no repair";
}

// --only: a part of a run needs the run's domain, and names parts the scenario has.
TEST(Launcher, OnlyNeedsADomainAndKnownParts) {
  const fs::path dir = fresh_dir("hosts_only_usage");
  fs::create_directories(dir);
  EXPECT_EQ(
      run_command(launch(kScenario, dir / "run", {"--only", "ats"}), dir / "no_domain.log", 60s),
      64);
  EXPECT_NE(read_file(dir / "no_domain.log").find("--only needs --domain"), std::string::npos)
      << read_file(dir / "no_domain.log");
  EXPECT_EQ(run_command(launch(kScenario, dir / "run", {"--domain", "50", "--only", "ats,V9"}),
                        dir / "unknown.log", 60s),
            64);
  EXPECT_NE(read_file(dir / "unknown.log").find("V9 is none of ats, oc, vehicles, V1 V2 V3"),
            std::string::npos)
      << read_file(dir / "unknown.log");
  EXPECT_FALSE(fs::exists(dir / "run")) << "a process was started";
}

// config/qos_profiles_udp.xml is config/qos_profiles.xml with its marked blocks.
TEST(QosProfiles, UdpIsTheDefaultProfileWithUdpOnly) {
  const std::string udp = read_file(kUdpQos);
  const std::regex marked(R"([ ]*<!-- UDP only: begin[\s\S]*?<!-- UDP only: end -->\n)");
  EXPECT_NE(std::regex_replace(udp, marked, ""), udp) << "no marked block in " << kUdpQos;
  EXPECT_EQ(std::regex_replace(udp, marked, ""), read_file(kDefaultQos));
}

} // namespace
