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
// same way; the leader's permitted speed holds over its whole formation, down to the
// rear of the last member (VobcInputs::formation_rear_m). A formation follower (IFOM,
// position > 0, a vehicle ahead named) follows the vehicle ahead with the artificial
// potential field controller and the spacing protection of follower.hpp:
//   waiting   before the departure time, or standing while the vehicle ahead stands:
//             holding brake
//   running   following (the APF demand, or the spacing protection's brake)
// A follower never dwells on its own: it stands when the vehicle ahead stands.
//
// Topology changes (docs/equations.md, "Joining and splitting"): a command with a new
// revision is taken from the first step at or after its effective_time_s. Becoming a
// follower of another vehicle (or of one at all) resets the follower's per-front state
// and, far from the reference gap, begins a join (follower.hpp: the reference moves from
// the gap the vehicle has to the formation's). A follower that is told to run alone or
// lead (a split) keeps following the vehicle it followed, separating: its reference
// moves out to the single-vehicle spacing, and when the gap has reached it, it drives
// alone. The demand carries over between the roles (no step). A leader given a new
// formation rear counts it in its protection's permitted speed from the first step it
// is not above the permitted speed over the new formation; until then its driving
// function slows it to that speed.
//
// A single vehicle or leader keeps single-vehicle spacing behind the vehicle ahead
// (its V2V if fresh, else the radar): that vehicle's rear less
// max(standstill_distance_m, safety_margin_m + safe_gap_margin_m) is a stopping point
// like a station's (the station braking curve, the EB curve to it + L_safe: the
// vehicle ahead taken as able to stop at once). The end of movement authority
// (VobcInputs::end_of_authority_m) is another. Held short of either, the vehicle waits
// with its holding brake and drives on once the point lies kRestartDistance_m
// (vobc.cpp) ahead.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/vobc/driving.hpp"
#include "ifom/vobc/follower.hpp"
#include "ifom/vobc/protection.hpp"
#include "ifom/vobc/types.hpp"

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ifom::vobc {

enum class VobcState { waiting, running, stopping, dwelling };

// Chainages are running chainages (line_pieces.hpp): on a circuit they run on across the
// wrap (the node lifts every position to the own vehicle's lap), so the core differences
// them as on any line.
struct VobcInputs {
  double sim_time_s{};                     // simulated time of the step [s]
  MeasuredState own;                       // own measured state at the start of the step
  std::optional<OperationCommand> command; // the command in force, none before the first
  double own_grade{};                      // mean grade under the own vehicle [-]
  std::optional<FrontVehicle> front;       // followers: latest V2V of the vehicle ahead
  RadarReading radar;                      // the plant's radar of this step
  std::optional<double> formation_rear_m;  // leaders: rear of the last member [m]
  bool emergency_stop_request{false};      // a driver's emergency stop in this step
  // End of movement authority (the OC's): the front chainage on the own track up to
  // which the vehicle may run; none: no limit but the destination [m].
  std::optional<double> end_of_authority_m;
};

struct VobcOutput {
  double traction_force_N{}; // traction demand at the wheel, >= 0 [N]
  double brake_force_N{};    // service brake demand, >= 0 [N]
  bool emergency_brake{false};
  ControlSource source{ControlSource::none};
  double demanded_acceleration_mps2{}; // [m/s^2]
  double target_speed_mps{};           // [m/s]
  double speed_limit_mps{};            // permitted speed over the vehicle's length [m/s]
  double distance_to_stop_m{-1.0};     // to the stopping point in force, -1 none [m]
  VobcState state{VobcState::waiting};
  std::optional<SpacingStatus> spacing; // followers: gap, D_vmin, reference, action
};

// Whether the last operation command was taken.
struct CommandStatus {
  std::optional<std::uint32_t> revision; // none before the first command
  bool accepted{false};
  std::string reason; // why refused, empty when accepted
};

class Vobc {
public:
  // Throws config::ConfigError (a configuration error: exit status 2 in the node) when a
  // parameter it relies on is out of range (param_spec.hpp), the vehicle's service brake
  // at its mass is below the controller's max_deceleration_mps2, or the driving
  // function's braking curves would cross the protection's EB intervention curves
  // somewhere on the line; std::invalid_argument when the speed curve is malformed. The
  // environment (gravity, air density, wind) feeds the on-board resistance estimate and
  // the protection's grade term.
  Vobc(const config::ControllerParams &controller, const config::VehicleParams &vehicle,
       double load_kg, const config::Line &line, const config::SpeedCurve &speed_curve = {},
       const config::Environment &environment = {});
  Vobc(const Vobc &) = delete; // the parts hold a reference to geometry_
  Vobc &operator=(const Vobc &) = delete;

  // One control period of dt_s seconds.
  VobcOutput update(const VobcInputs &inputs, double dt_s);

  VobcState state() const { return state_; }
  bool following() const;  // a formation follower's command is in force
  bool leading() const;    // a formation leader's command is in force
  bool separating() const; // told to leave, still opening the gap to single spacing
  // The join or split in progress (the follower's moving reference), if any.
  const std::optional<ManoeuvreProfile> &manoeuvre() const { return follower_.manoeuvre(); }
  // The gap a single vehicle keeps at speed_mps behind a vehicle ahead: where its station
  // braking curve to the stopping point behind that vehicle meets the speed [m].
  double single_vehicle_gap_m(double speed_mps) const;
  const CommandStatus &command_status() const { return command_status_; }
  const LineGeometry &geometry() const { return geometry_; }
  double mass_kg() const { return forces_.mass_kg(); }
  // A new mass (empty + passengers, the ATS's at a stop) from the next update on: the
  // force allocation's effective mass and resistance estimate (Eq. 13-20). The brake
  // rates of the protection and the braking curves stay those at the scenario's load
  // (vobc/README.md, "Mass"). Throws std::invalid_argument for a load outside
  // [0, max_payload_kg] [kg].
  void set_mass_kg(double mass_kg);
  // The brakes at this vehicle's load (ifom/common/braking.hpp): what its protection,
  // braking curves and V2V use [m/s^2].
  double emergency_deceleration_mps2() const { return vehicle_.emergency_brake_deceleration_mps2; }
  double service_deceleration_mps2() const { return vehicle_.service_brake_deceleration_mps2; }

private:
  void accept(const OperationCommand &command); // with the role change it makes
  void take(const OperationCommand &command);   // the command itself
  void refuse(const OperationCommand &command, std::string reason);
  // stop_target_m: the nearest of the stopping point, the end of authority and the
  // point behind the vehicle ahead; held: that is not the destination's.
  void advance_state(const VobcInputs &inputs, double stop_target_m, bool held);
  // The destination's stopping point in the running chainage of own.position_m (on a
  // circuit the next one ahead, or one overrun by at most kOverrunAllowance_m) [m].
  double destination_stop_m(const MeasuredState &own) const;
  // The separation kept behind the rear of a vehicle ahead [m].
  double spacing_separation_m() const;
  DrivingFunction &driving(); // of the role in force
  // One period of either role, in four phases: supervise (spacing, protection,
  // stopping points), choose the mode (the state machine, then what drives: protection,
  // the final stop, the profile or the follower law, or the holding brake), the demand
  // (the shaper), and the allocation of the forces.
  VobcOutput update_follower(const VobcInputs &inputs, double dt_s);
  VobcOutput update_alone_or_leading(const VobcInputs &inputs, double dt_s);

  enum class Mode { emergency_brake, intervention, final_stop, drive, hold };
  // How the demand becomes forces: released for the emergency brake; at once
  // (ForceAllocator::intervene: an intervention, the paper's law); tracked at the jerk
  // limit (ForceAllocator::allocate); the holding brake.
  enum class Drive { emergency_brake, at_once, tracked, hold };
  struct Demand {
    Drive drive{Drive::hold};
    double acceleration_mps2{};   // the demand reported [m/s^2]
    bool keep_brake_ready{false}; // tracked: the brake stays ready
    ControlSource source{ControlSource::none};
    double target_speed_mps{}; // [m/s]
  };
  struct FollowerSupervision {
    SpacingStatus spacing;
    ProtectionStatus protection;
    bool alone{false}; // a leaver with single-vehicle spacing (or no V2V of the one left)
  };
  struct AloneSupervision {
    std::optional<double> stopping_point_m; // the nearest point to stop at [m]
    double stopping_point_speed_mps{};      // of the vehicle ahead when it is that point [m/s]
    bool held{false};                       // that point is not the destination's
    double formation_limit_mps{std::numeric_limits<double>::infinity()}; // over a new rear
    ProtectionStatus protection;
  };
  FollowerSupervision supervise_follower(const VobcInputs &inputs, double dt_s);
  Mode follower_mode(const VobcInputs &inputs, const FollowerSupervision &sup);
  Demand follower_demand(Mode mode, const VobcInputs &inputs, const FollowerSupervision &sup,
                         double dt_s);
  AloneSupervision supervise_alone(const VobcInputs &inputs);
  Mode alone_mode(const VobcInputs &inputs, const AloneSupervision &sup);
  Demand alone_demand(Mode mode, const VobcInputs &inputs, const AloneSupervision &sup,
                      double dt_s);
  // The emergency brake, a service brake intervention and the holding brake.
  Demand protection_demand(Mode mode, double dt_s);
  void allocate(const Demand &demand, const MeasuredState &own, double dt_s, VobcOutput &out);

  config::ControllerParams controller_;
  config::VehicleParams vehicle_; // the brake rates at the vehicle's load (vehicle::at_mass)
  LineGeometry geometry_;
  Protection protection_;
  Follower follower_;
  DrivingFunction alone_driving_;  // single vehicle (SVOM)
  DrivingFunction leader_driving_; // formation leader: the leader_* comfort limits
  ForceAllocator forces_;
  FinalStop final_stop_;

  VobcState state_{VobcState::waiting};
  std::optional<OperationCommand> command_;
  CommandStatus command_status_;
  // A stabling point as a destination: a stop without platform or dwell.
  std::vector<config::Station> stabling_stops_;
  const config::Station *destination_{nullptr}; // in geometry_.line() or stabling_stops_
  double departed_at_s_{};                      // sim time the run started [s]
  double emergency_elapsed_s_{};                // since the emergency brake was requested [s]
  double brake_before_emergency_N_{};           // service brake of the last output before it [N]
  bool separating_{false};                      // a leaver still following the vehicle it left
  bool held_{false};          // waiting short of an authority or a vehicle ahead, not to depart
  bool rear_admitted_{false}; // a leader: the formation rear counts in its protection
};

// The start-up checks of the VOBC of vehicle (its constructor's, as the node builds it),
// for ifom_validate: throws config::ConfigError when the process would refuse to start.
void check_startup(const config::Scenario &scenario, const config::ScenarioVehicle &vehicle);

} // namespace ifom::vobc
