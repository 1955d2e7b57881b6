// The per-vehicle time series of a run (CSV, one row per step): the plant's state at
// the start of the step and the command it applied during the step; the multibody
// columns (wheel loads, D, car body accelerations and roll) come next, then track_index:
// the track the front is on, its index in the line's tracks (0 the main track). Numbers are
// printed in their shortest round-trip form, so identical runs give identical files.
#pragma once

#include <ifom/msg/ifom.h>

#include <filesystem>
#include <fstream>

namespace ifom::plant {

class Recorder {
public:
  explicit Recorder(const std::filesystem::path &file);
  void write(const ifom::msg::VehicleState &state, const ifom::msg::TractionBrakeCommand &command,
             const ifom::msg::MultibodyState &multibody, std::uint32_t track_index);
  void close();

private:
  std::ofstream out_;
  std::filesystem::path file_;
};

} // namespace ifom::plant
