// System tier, DDS Security (docs/design.md, "Security"): a run with a plant certificate
// of another CA does not start. Not here: a secure run's recordings against a plain
// run's. They were byte-identical in every secure run that completed, but about one
// secure run in three does not get through start-up (docs/design.md, "Security"), so
// such a test would fail at random.
#include "process.hpp"
#include "system_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using ifom::test::fresh_dir;
using ifom::test::kRunTimeout;
using ifom::test::kSource;
using ifom::test::launch;
using ifom::test::read_file;
using ifom::test::run_command;

// Three vehicles for 1.2 s: the radar sets change twice (its comment).
const fs::path kShortThreeVehicles =
    kSource / "tests" / "component" / "data" / "short_three_vehicles.yaml";

int make_security(const fs::path &dir) {
  return run_command({"/bin/bash", (kSource / "launch_scripts" / "make_security.sh").string(),
                      dir.string(), "--days", "1"},
                     dir.string() + ".log", std::chrono::seconds(60));
}

TEST(SystemSecure, APlantCertificateOfAnotherCaStartsNoRun) {
  const fs::path material = fresh_dir("secure_material_mixed");
  const fs::path other = fresh_dir("secure_material_other");
  ASSERT_EQ(make_security(material), 0) << read_file(material.string() + ".log");
  ASSERT_EQ(make_security(other), 0) << read_file(other.string() + ".log");
  // The plants' certificate and key are of the other CA.
  for (const char *file : {"plant.pem", "plant.key"}) {
    fs::copy_file(other / file, material / file, fs::copy_options::overwrite_existing);
  }
  const fs::path run = fresh_dir("secure_mixed");
  const fs::path log = run.string() + ".log";
  EXPECT_EQ(run_command(launch(kShortThreeVehicles, run,
                               {"--secure", "--security-dir", material.string(), "--no-report"}),
                        log, kRunTimeout),
            3)
      << read_file(log);
  // Whichever plant is first: each has the certificate of the other CA.
  EXPECT_NE(read_file(log).find("with the security identity 'plant'"), std::string::npos)
      << read_file(log);
  EXPECT_NE(read_file(log).find("exited with status 4 (DDS error)"), std::string::npos)
      << read_file(log);
}

} // namespace
