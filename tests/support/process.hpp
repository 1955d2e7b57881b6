// Test support: child processes in their own process group, stopped also on failure.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ifom::test {

class ChildProcess {
public:
  // Starts argv[0] with argv in a new process group; stdout and stderr go to `log_file`.
  ChildProcess(const std::vector<std::string> &argv, const std::filesystem::path &log_file);
  ~ChildProcess(); // SIGTERM, then SIGKILL to the whole group if still running
  ChildProcess(const ChildProcess &) = delete;
  ChildProcess &operator=(const ChildProcess &) = delete;

  int pid() const { return pid_; }
  // Exit status (128 + signal when killed), or nullopt if still running after `timeout`.
  std::optional<int> wait_for(std::chrono::duration<double> timeout);
  void signal_group(int signal) const;

private:
  int pid_{-1};
  std::optional<int> status_;
};

// Runs a command to completion (with a timeout) and returns its exit status.
int run_command(const std::vector<std::string> &argv, const std::filesystem::path &log_file,
                std::chrono::duration<double> timeout);

std::string read_file(const std::filesystem::path &file);

// The CSV written by a plant, columns by name.
class Csv {
public:
  explicit Csv(const std::filesystem::path &file);
  std::size_t rows() const { return rows_.size(); }
  double at(std::size_t row, const std::string &column) const;
  std::vector<double> column(const std::string &name) const;

private:
  std::vector<std::string> header_;
  std::vector<std::vector<double>> rows_;
};

// The fronts (position_m) of the vehicles in `csv` at one row, by track (track_index),
// each track's in chainage order, with their ids.
std::map<double, std::vector<std::pair<double, std::string>>>
fronts_by_track(const std::map<std::string, Csv> &csv, std::size_t row);

} // namespace ifom::test
