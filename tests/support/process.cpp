#include "process.hpp"

#include <algorithm>
#include <csignal>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace ifom::test {
namespace {
constexpr std::chrono::milliseconds kPollInterval{20};
constexpr std::chrono::seconds kTermGrace{10};

int decode(int raw) {
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}
} // namespace

ChildProcess::ChildProcess(const std::vector<std::string> &argv,
                           const std::filesystem::path &log_file) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  std::vector<char *> args;
  for (const auto &arg : argv) {
    args.push_back(const_cast<char *>(arg.c_str()));
  }
  args.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) {
    throw std::runtime_error("cannot start " + argv[0]);
  }
  pid_ = pid;
}

ChildProcess::~ChildProcess() {
  if (status_ || pid_ < 0) {
    return;
  }
  signal_group(SIGTERM);
  if (!wait_for(kTermGrace)) {
    signal_group(SIGKILL);
    wait_for(kTermGrace);
  }
}

void ChildProcess::signal_group(int signal) const {
  if (pid_ > 0) {
    ::kill(-pid_, signal);
  }
}

std::optional<int> ChildProcess::wait_for(std::chrono::duration<double> timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!status_) {
    int raw = 0;
    const pid_t done = ::waitpid(pid_, &raw, WNOHANG);
    if (done == pid_) {
      status_ = decode(raw);
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      break;
    }
    std::this_thread::sleep_for(kPollInterval);
  }
  return status_;
}

int run_command(const std::vector<std::string> &argv, const std::filesystem::path &log_file,
                std::chrono::duration<double> timeout) {
  ChildProcess child(argv, log_file);
  const auto status = child.wait_for(timeout);
  if (!status) {
    throw std::runtime_error(argv[0] + " did not finish in time; see " + log_file.string());
  }
  return *status;
}

std::string read_file(const std::filesystem::path &file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot read " + file.string());
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Csv::Csv(const std::filesystem::path &file) {
  std::ifstream in(file);
  if (!in) {
    throw std::runtime_error("cannot read " + file.string());
  }
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) {
    header_.push_back(name);
  }
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) {
      row.push_back(std::stod(field));
    }
    rows_.push_back(std::move(row));
  }
}

double Csv::at(std::size_t row, const std::string &column) const {
  const auto found = std::find(header_.begin(), header_.end(), column);
  if (found == header_.end()) {
    throw std::out_of_range("no column " + column);
  }
  return rows_.at(row).at(static_cast<std::size_t>(found - header_.begin()));
}

std::vector<double> Csv::column(const std::string &name) const {
  std::vector<double> values;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    values.push_back(at(i, name));
  }
  return values;
}

std::map<double, std::vector<std::pair<double, std::string>>>
fronts_by_track(const std::map<std::string, Csv> &csv, std::size_t row) {
  std::map<double, std::vector<std::pair<double, std::string>>> on_track;
  for (const auto &[id, records] : csv) {
    on_track[records.at(row, "track_index")].emplace_back(records.at(row, "position_m"), id);
  }
  for (auto &[track, fronts] : on_track) {
    std::sort(fronts.begin(), fronts.end());
  }
  return on_track;
}

} // namespace ifom::test
