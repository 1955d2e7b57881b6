// System tier, DDS Security (docs/design.md, "Security"): a run with
// run_scenario.sh --secure records the same bytes as the same run without it, and a run
// with a plant certificate of another CA does not start.
#include "process.hpp"
#include "system_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using ifom::test::fresh_dir;
using ifom::test::kRunTimeout;
using ifom::test::kSource;
using ifom::test::launch;
using ifom::test::read_file;
using ifom::test::run_command;

// Three vehicles for 1.2 s: the radar sets change twice (its comment).
const fs::path kScenario = kSource / "tests" / "component" / "data" / "short_three_vehicles.yaml";

int make_security(const fs::path &dir) {
  return run_command({"/bin/bash", (kSource / "launch_scripts" / "make_security.sh").string(),
                      dir.string(), "--days", "1"},
                     dir.string() + ".log", std::chrono::seconds(60));
}

// The recordings of a run: vehicles/*.csv, operation/*.csv and report.json.
std::vector<fs::path> recordings(const fs::path &run) {
  std::vector<fs::path> files{"report.json"};
  for (const char *folder : {"vehicles", "operation"}) { // operation/: the ATS's, if any
    if (!fs::is_directory(run / folder)) {
      continue;
    }
    for (const auto &entry : fs::directory_iterator(run / folder)) {
      if (entry.path().extension() == ".csv") {
        files.push_back(fs::relative(entry.path(), run));
      }
    }
  }
  return files;
}

TEST(SystemSecure, ASecureRunRecordsTheSameBytesAsAPlainOne) {
  const fs::path plain = fresh_dir("secure_plain");
  const fs::path secure = fresh_dir("secure_run");
  const fs::path material = fresh_dir("secure_material");
  ASSERT_EQ(make_security(material), 0) << read_file(material.string() + ".log");
  const fs::path plain_log = plain.string() + ".log";
  const fs::path secure_log = secure.string() + ".log";
  ASSERT_EQ(run_command(launch(kScenario, plain), plain_log, kRunTimeout), 0)
      << read_file(plain_log);
  ASSERT_EQ(
      run_command(launch(kScenario, secure, {"--secure", "--security-dir", material.string()}),
                  secure_log, kRunTimeout),
      0)
      << read_file(secure_log);
  const auto files = recordings(plain);
  ASSERT_GT(files.size(), 2U);
  EXPECT_EQ(files.size(), recordings(secure).size());
  for (const auto &file : files) {
    EXPECT_EQ(read_file(secure / file), read_file(plain / file)) << file;
  }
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
  EXPECT_EQ(run_command(launch(kScenario, run,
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
