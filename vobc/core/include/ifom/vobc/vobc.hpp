// The VOBC core of one vehicle: the state machine that owns the protection and the
// driving function. No DDS: the node converts the DDS samples to VobcInputs, calls
// update() once per control period and publishes VobcOutput.
//
// States (VobcState):
//   waiting   no operation command, an inactive or refused one, or before the departure
//             time: holding brake applied
//   running   driving the profile (speed curve or ATO) towards the destination
//   stopping  the station braking curve to the destination's stopping point binds;
//             below stop_hold_speed_mps within kArrivalWindow_m of the stopping point
//             the final stop (FinalStop) brings speed and deceleration to zero together
//   dwelling  at standstill at the destination (within kArrivalWindow_m of the stopping
//             point, after the final stop): holding brake; the run has ended
// Protection overrides every state: service brake intervention or the emergency brake,
// latched until standstill; after it the state machine resumes where it was.
//
// Roles: a single vehicle (SVOM) and a formation leader (IFOM, position 0) drive the
// same way. A formation follower (IFOM, position > 0) needs the artificial potential
// field controller (Eq. 23-26) on V2V and radar data, which is not implemented: its
// command is refused (command_status()) and the vehicle holds its brake.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/vobc/driving.hpp"
#include "ifom/vobc/protection.hpp"
#include "ifom/vobc/types.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace ifom::vobc {

enum class VobcState { waiting, running, stopping, dwelling };

struct VobcInputs {
  double sim_time_s{};                     // simulated time of the step [s]
  MeasuredState own;                       // own measured state at the start of the step
  std::optional<OperationCommand> command; // the command in force, none before the first
};

struct VobcOutput {
  double traction_force_N{}; // traction demand at the wheel, >= 0 [N]
  double brake_force_N{};    // service brake demand, >= 0 [N]
  bool emergency_brake{false};
  ControlSource source{ControlSource::none};
  double demanded_acceleration_mps2{}; // [m/s^2]
  double target_speed_mps{};           // [m/s]
  double speed_limit_mps{};            // permitted speed over the vehicle's length [m/s]
  double distance_to_stop_m{-1.0};     // to the destination's stopping point, -1 none [m]
  VobcState state{VobcState::waiting};
};

// Whether the last operation command was taken.
struct CommandStatus {
  std::optional<std::uint32_t> revision; // none before the first command
  bool accepted{false};
  std::string reason; // why refused, empty when accepted
};

class Vobc {
public:
  // Throws std::invalid_argument when a parameter is out of range, the speed curve is
  // malformed, or the driving function's braking curves would cross the protection's
  // EB intervention curves somewhere on the line. The environment (gravity, air density,
  // wind) feeds the on-board resistance estimate and the protection's grade term.
  Vobc(const config::ControllerParams &controller, const config::VehicleParams &vehicle,
       double load_kg, const config::Line &line, const config::SpeedCurve &speed_curve = {},
       const config::Environment &environment = {});
  Vobc(const Vobc &) = delete; // the parts hold a reference to geometry_
  Vobc &operator=(const Vobc &) = delete;

  // One control period of dt_s seconds.
  VobcOutput update(const VobcInputs &inputs, double dt_s);

  VobcState state() const { return state_; }
  const CommandStatus &command_status() const { return command_status_; }
  const LineGeometry &geometry() const { return geometry_; }
  double mass_kg() const { return forces_.mass_kg(); }

private:
  void accept(const OperationCommand &command);
  void refuse(const OperationCommand &command, std::string reason);
  void advance_state(const VobcInputs &inputs, std::optional<double> stopping_point_m);

  config::ControllerParams controller_;
  config::VehicleParams vehicle_;
  LineGeometry geometry_;
  Protection protection_;
  DrivingFunction driving_;
  ForceAllocator forces_;
  FinalStop final_stop_;

  VobcState state_{VobcState::waiting};
  std::optional<OperationCommand> command_;
  CommandStatus command_status_;
  const config::Station *destination_{nullptr}; // in geometry_.line()
  double departed_at_s_{};                      // sim time the run started [s]
};

} // namespace ifom::vobc
