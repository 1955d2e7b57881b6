// The per-vehicle time series of a run (CSV, one row per step): the plant's state at
// the start of the step and the command it applied during the step; the multibody
// columns (wheel loads, D, car body accelerations and roll) come next, then track_index:
// the track the front is on, its index in the line's tracks (0 the main track); last the
// lap (VehicleState.lap, 0 off a circuit); in a run with a service plan (the ATS
// changes the loads at its stops) one more, mass_kg, after it. Numbers are
// printed in their shortest round-trip form, so identical runs give identical files.
#pragma once

#include <ifom/msg/ifom.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ifom::plant {

class Recorder {
public:
  // with_mass: the column mass_kg last (runs with a service plan). Throws if the file
  // cannot be created.
  Recorder(const std::filesystem::path &file, bool with_mass);
  // False once the file takes no more (a full disk): failure() then says what the file
  // holds; the caller stops the run with it.
  bool write(const ifom::msg::VehicleState &state, const ifom::msg::TractionBrakeCommand &command,
             const ifom::msg::MultibodyState &multibody, std::uint32_t track_index);
  bool close(); // false as write()
  const std::string &failure() const { return failure_; }

private:
  bool check(const std::string &when);

  std::ofstream out_;
  std::filesystem::path file_;
  bool with_mass_;
  std::uint32_t rows_{0}; // rows written to the stream, some maybe still in its buffer
  std::string failure_;
};

} // namespace ifom::plant
