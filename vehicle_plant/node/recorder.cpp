#include "recorder.hpp"

#include "ifom/common/csv.hpp"
#include "ifom/common/vehicle_records.hpp"

#include <array>
#include <charconv>
#include <stdexcept>
#include <string>

namespace ifom::plant {
namespace {

class Row {
public:
  explicit Row(std::ofstream &out) : out_(out) {}
  Row &operator<<(double value) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    sep();
    out_.write(buffer.data(), result.ptr - buffer.data());
    return *this;
  }
  Row &operator<<(std::uint32_t value) {
    sep();
    out_ << value;
    return *this;
  }
  Row &operator<<(bool value) {
    sep();
    out_ << (value ? '1' : '0');
    return *this;
  }
  ~Row() { out_ << '\n'; }

private:
  void sep() {
    if (!first_) {
      out_ << ',';
    }
    first_ = false;
  }
  std::ofstream &out_;
  bool first_{true};
};

} // namespace

Recorder::Recorder(const std::filesystem::path &file, bool with_mass)
    : out_(file), file_(file), with_mass_(with_mass) {
  if (!out_) {
    throw std::runtime_error("cannot write " + file.string());
  }
  out_ << csv::header(records::kVehicleColumns);
  if (with_mass_) {
    out_ << ',' << records::column::mass;
  }
  out_ << '\n';
}

bool Recorder::write(const ifom::msg::VehicleState &state,
                     const ifom::msg::TractionBrakeCommand &command,
                     const ifom::msg::MultibodyState &multibody, std::uint32_t track_index) {
  const auto &r = state.resistance();
  {
    Row row(out_); // the line ends when it goes out of scope
    row << state.step() << state.sim_time_s() << state.position_m() << state.speed_mps()
        << state.acceleration_mps2() << state.traction_force_N() << state.brake_force_N()
        << state.emergency_brake_active() << r.rolling_N() << r.air_N() << r.grade_N()
        << r.curve_running_N() << r.curve_horizontal_N() << r.tunnel_N() << r.total_N()
        << state.grade() << state.curve_radius_m() << state.superelevation_rad()
        << state.in_tunnel() << state.battery_soc() << state.battery_energy_J()
        << state.regenerated_energy_J() << state.traction_energy_J() << command.traction_force_N()
        << command.brake_force_N() << command.emergency_brake()
        << static_cast<std::uint32_t>(command.source()) << command.demanded_acceleration_mps2()
        << command.target_speed_mps() << command.speed_limit_mps() << command.distance_to_stop_m()
        << multibody.wheel_load_left_N() << multibody.wheel_load_right_N()
        << multibody.overturning_coefficient() << multibody.overturning_front()
        << multibody.overturning_rear() << multibody.body_lateral_acceleration_mps2()
        << multibody.body_vertical_acceleration_mps2() << multibody.body_roll_rad() << track_index
        << state.lap();
    if (with_mass_) {
      row << state.mass_kg();
    }
  }
  ++rows_;
  return check("at step " + std::to_string(state.step()));
}

bool Recorder::close() {
  out_.close();
  return check("on closing");
}

bool Recorder::check(const std::string &when) {
  if (out_ || !failure_.empty()) {
    return failure_.empty();
  }
  failure_ = "cannot write " + file_.string() + " " + when +
             " (no space left on the device?): the recording stops, it holds the header and at "
             "most the first " +
             std::to_string(rows_) + " step(s)";
  return false;
}

} // namespace ifom::plant
