#include "ifom/vobc/vobc.hpp"

#include "ifom/common/braking.hpp"
#include "ifom/common/param_spec.hpp"
#include "ifom/common/resistance.hpp"
#include "ifom/common/scenario_loader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ifom::vobc {

namespace {

// The final stop begins below stop_hold_speed_mps within this distance of the stopping
// point (or beyond it); standing there, the vehicle is dwelling [m].
constexpr double kArrivalWindow_m = 0.15;

// Held short of an end of authority or a vehicle ahead, the vehicle drives on once the
// point lies this far ahead [m].
constexpr double kRestartDistance_m = 1.0;

// A leaver hands over to single-vehicle driving this far before the end of its
// opening, where the reference still moves out [m].
constexpr double kHandoverMargin_m = 2.0;

// Speed step of the start-up check that the braking curves stay inside the EB curves [m/s].
constexpr double kCurveCheckStep_mps = 0.05;

std::string file_of(const config::VehicleParams &vehicle) {
  return vehicle.source_file.empty() ? "vehicle parameters" : vehicle.source_file;
}

// The start-up checks of the parameters (a configuration error, exit status 2 in a
// node): the ranges the VOBC relies on (param_spec.hpp), the load, and the vehicle's
// service brake at its mass against the controller's comfort deceleration.
void validate_parameters(const config::ControllerParams &controller,
                         const config::VehicleParams &file_vehicle,
                         const config::VehicleParams &vehicle, double load_kg) {
  config::check_params(controller, config::Core::vobc);
  config::check_params(file_vehicle, config::Core::vobc);
  if (!(load_kg >= 0.0)) {
    throw config::ConfigError(file_of(file_vehicle), "",
                              "VOBC: the load must be >= 0 kg, got " +
                                  config::number_text(load_kg));
  }
  if (vehicle.service_brake_deceleration_mps2 < controller.max_deceleration_mps2) {
    throw config::ConfigError(
        file_of(file_vehicle), "service_brake_deceleration_mps2.value",
        "the service brake at " + config::number_text(vehicle::loaded_mass_kg(vehicle, load_kg)) +
            " kg gives " + config::number_text(vehicle.service_brake_deceleration_mps2) +
            " m/s^2, less than the controller's max_deceleration_mps2 " +
            config::number_text(controller.max_deceleration_mps2) + " m/s^2 (" +
            (controller.source_file.empty() ? "controller parameters" : controller.source_file) +
            ")");
  }
}

// A braking curve of the driving function crosses an EB curve: the controller and the
// vehicle do not fit together (a configuration error).
[[noreturn]] void curves_cross(const config::ControllerParams &controller,
                               const config::VehicleParams &file_vehicle, double load_kg,
                               const std::string &what) {
  throw config::ConfigError(
      controller.source_file.empty() ? "controller parameters" : controller.source_file, "",
      "VOBC start-up check with the vehicle of " + file_of(file_vehicle) + " at load " +
          config::number_text(load_kg) + " kg: " + what +
          " (the emergency brake, its idle time or the grade leave no room for the service "
          "braking curves of this controller)");
}

// The driving function's braking curves must lie inside the EB intervention curves: at
// every speed, the service curve to a target starts braking farther from it than the EB
// intervention point. Each target is checked with the steepest downhill grade over the
// stretch the vehicle brakes on towards it (the service braking distance from the design
// speed plus the vehicle's length).
void validate_curves(const config::ControllerParams &controller,
                     const config::VehicleParams &file_vehicle, double load_kg,
                     const config::VehicleParams &vehicle, const LineGeometry &geometry,
                     const Protection &protection, const DrivingFunction &driving) {
  struct Target {
    BrakingCurve service;   // the driving function's curve to the target
    double service_aim_m;   // where the service curve ends [m]
    double service_aim_mps; // at what speed [m/s]
    double eb_aim_m;        // where the EB curve ends [m]
    double eb_aim_mps;      // at what speed [m/s]
    const char *what;
  };
  std::vector<Target> targets;
  for (const auto &station : geometry.line().stations) {
    targets.push_back({driving.stopping_curve(), driving.stop_aim_m(station.stopping_point_m), 0.0,
                       protection.supervised_location_m(station.stopping_point_m), 0.0,
                       "station braking curve crosses the EB curve to the supervised location"});
  }
  for (const auto &limit : lower_limits_ahead(geometry, -std::numeric_limits<double>::infinity(),
                                              geometry.line().length_m, vehicle.max_speed_mps)) {
    targets.push_back({driving.limit_curve(), limit.start_m,
                       std::max(0.0, limit.limit_mps - controller.limit_margin_mps), limit.start_m,
                       limit.limit_mps + controller.overspeed_eb_margin_mps,
                       "braking curve to a speed limit crosses its EB curve"});
  }
  for (const auto &target : targets) {
    const BrakingCurve &service = target.service;
    const double reach_m =
        service.distance_m(vehicle.max_speed_mps, target.service_aim_mps) + vehicle.length_m;
    const BrakingCurve emergency =
        protection.emergency_curve(target.service_aim_m - reach_m, target.eb_aim_m);
    if (!(emergency.deceleration_mps2 > 0.0)) {
      curves_cross(controller, file_vehicle, load_kg,
                   "emergency deceleration does not cover the downhill grade before a target");
    }
    for (double v = std::max(target.eb_aim_mps, kCurveCheckStep_mps); v <= vehicle.max_speed_mps;
         v += kCurveCheckStep_mps) {
      const double service_start_m =
          target.service_aim_m - service.distance_m(v, target.service_aim_mps);
      const double eb_trigger_m = target.eb_aim_m - emergency.distance_m(v, target.eb_aim_mps);
      if (!(service_start_m < eb_trigger_m)) {
        curves_cross(controller, file_vehicle, load_kg, target.what);
      }
    }
  }
}

void set_forces(VobcOutput &out, const ForceCommand &forces) {
  out.traction_force_N = forces.traction_force_N;
  out.brake_force_N = forces.brake_force_N;
}

// A formation leader drives with lower comfort limits, so that its followers, which
// must also match its speed, keep authority within the limits of Eq. 26.
config::ControllerParams leader_controller(const config::ControllerParams &controller) {
  config::ControllerParams leader = controller;
  leader.max_acceleration_mps2 = controller.leader_max_acceleration_mps2;
  leader.max_deceleration_mps2 = controller.leader_max_deceleration_mps2;
  leader.stopping_deceleration_mps2 =
      std::min(controller.stopping_deceleration_mps2, controller.leader_max_deceleration_mps2);
  return leader;
}

} // namespace

Vobc::Vobc(const config::ControllerParams &controller, const config::VehicleParams &vehicle,
           double load_kg, const config::Line &line, const config::SpeedCurve &speed_curve,
           const config::Environment &environment)
    : controller_(controller),
      vehicle_(vehicle::at_mass(vehicle, vehicle::loaded_mass_kg(vehicle, load_kg), environment)),
      geometry_(line), protection_(controller, vehicle_, geometry_, environment.gravity_mps2),
      follower_(controller, vehicle_, geometry_, environment.gravity_mps2),
      alone_driving_(controller, vehicle_, geometry_, SpeedCurveProfile(speed_curve)),
      leader_driving_(leader_controller(controller), vehicle_, geometry_,
                      SpeedCurveProfile(speed_curve)),
      forces_(vehicle_, load_kg, geometry_, environment, controller.max_jerk_mps3) {
  for (const auto &point : line.stabling_points) {
    stabling_stops_.push_back({point.id, point.id, point.stopping_point_m, 0.0, 0.0});
  }
  validate_parameters(controller, vehicle, vehicle_, load_kg);
  validate_curves(controller, vehicle, load_kg, vehicle_, geometry_, protection_, alone_driving_);
  validate_curves(leader_controller(controller), vehicle, load_kg, vehicle_, geometry_, protection_,
                  leader_driving_);
}

void Vobc::set_mass_kg(double mass_kg) {
  const double load_kg = mass_kg - vehicle_.empty_mass_kg;
  if (!(load_kg >= 0.0 && load_kg <= vehicle_.max_payload_kg)) {
    throw std::invalid_argument("vobc: a new mass must be the empty mass plus a load in [0, "
                                "max_payload_kg], got " +
                                config::number_text(mass_kg) + " kg");
  }
  forces_.set_mass_kg(mass_kg);
}

void Vobc::refuse(const OperationCommand &command, std::string reason) {
  command_status_ = {command.revision, false, std::move(reason)};
  destination_ = nullptr;
  state_ = VobcState::waiting;
}

void Vobc::accept(const OperationCommand &command) {
  const bool was_following = following();
  const std::string ahead_before = was_following ? command_->vehicle_ahead_id : std::string();
  const std::string rear_before = leading() ? command_->formation_rear_id : std::string();
  const double demand_mps2 = driving().shaper().demand_mps2();
  const bool standing = state_ == VobcState::waiting || state_ == VobcState::dwelling;
  take(command);
  // The role may have changed: the demand carries over to its shaper (no step).
  driving().shaper().reset(demand_mps2);
  if (!leading() || command.formation_rear_id != rear_before) {
    rear_admitted_ = false; // another formation rear: admitted anew
  }
  if (following()) {
    if (!was_following || command.vehicle_ahead_id != ahead_before) {
      follower_.reset(); // a new vehicle ahead: a join if the gap is off the reference
      separating_ = false;
      final_stop_.end();
      held_ = false;
      state_ = standing ? VobcState::waiting : VobcState::running;
    }
  } else if (was_following && command_status_.accepted && command.mode != OperationMode::inactive) {
    // A split: keep following the vehicle left until single-vehicle spacing.
    follower_.reset();
    follower_.begin_manoeuvre();
    separating_ = true;
  } else if (!command_status_.accepted || command.mode == OperationMode::inactive) {
    separating_ = false;
  }
}

void Vobc::take(const OperationCommand &command) {
  command_ = command;
  held_ = false;
  if (command.mode == OperationMode::inactive) {
    command_status_ = {command.revision, true, {}};
    destination_ = nullptr;
    state_ = VobcState::waiting;
    return;
  }
  if (command.mode == OperationMode::ifom && command.position_in_formation > 0 &&
      command.vehicle_ahead_id.empty()) {
    refuse(command, "a formation follower's command names no vehicle ahead");
    return;
  }
  const config::Station *destination = geometry_.station(command.destination_station);
  for (const auto &stop : stabling_stops_) {
    if (destination == nullptr && stop.id == command.destination_station) {
      destination = &stop;
    }
  }
  if (destination == nullptr) {
    refuse(command, "unknown destination '" + command.destination_station +
                        "' (neither a station nor a stabling point)");
    return;
  }
  const bool follower = command.mode == OperationMode::ifom && command.position_in_formation > 0;
  if (!follower && command.profile == config::DrivingProfile::speed_curve &&
      !driving().has_speed_curve()) {
    refuse(command, "speed curve profile without a speed curve");
    return;
  }
  command_status_ = {command.revision, true, {}};
  if (destination != destination_) {
    final_stop_.end();
  }
  const bool moving = state_ == VobcState::running || state_ == VobcState::stopping;
  if (!moving) {
    state_ = VobcState::waiting;
  } else if (destination != destination_) {
    state_ = VobcState::running;
  }
  destination_ = destination;
}

double Vobc::destination_stop_m(const MeasuredState &own) const {
  return running_chainage_near_m(geometry_.line(), own.position_m, destination_->stopping_point_m,
                                 kOverrunAllowance_m);
}

void Vobc::advance_state(const VobcInputs &inputs, double stop_target_m, bool held) {
  const double speed_mps = inputs.own.speed_mps;
  const double to_target_m = stop_target_m - inputs.own.position_m;
  const bool at_point = to_target_m < kArrivalWindow_m;
  const bool standing = speed_mps <= 0.0;
  switch (state_) {
  case VobcState::waiting:
    if (inputs.sim_time_s >= command_->departure_time_s &&
        !(held && standing && to_target_m <= kRestartDistance_m)) {
      state_ = at_point && standing && !held ? VobcState::dwelling : VobcState::running;
      if (!held_) {
        departed_at_s_ = inputs.sim_time_s; // a restart after a hold is no departure
      }
      held_ = false;
    }
    break;
  case VobcState::running:
  case VobcState::stopping:
    if (standing && (final_stop_.active() || at_point)) {
      state_ = held ? VobcState::waiting : VobcState::dwelling;
      held_ = held;
    } else if (!final_stop_.active() && at_point && speed_mps < controller_.stop_hold_speed_mps) {
      state_ = VobcState::stopping;
      final_stop_.begin(speed_mps, driving().shaper().demand_mps2(), controller_.max_jerk_mps3);
    }
    break;
  case VobcState::dwelling:
    break;
  }
}

bool Vobc::leading() const {
  return command_ && command_status_.accepted && command_->mode == OperationMode::ifom &&
         command_->position_in_formation == 0 && command_->formation_size > 1;
}

DrivingFunction &Vobc::driving() {
  return leading() ? leader_driving_ : alone_driving_;
}

bool Vobc::following() const {
  return command_ && command_status_.accepted && command_->mode == OperationMode::ifom &&
         command_->position_in_formation > 0;
}

bool Vobc::separating() const {
  return separating_ && !following();
}

double Vobc::spacing_separation_m() const {
  return std::max(controller_.standstill_distance_m,
                  controller_.safety_margin_m + controller_.safe_gap_margin_m);
}

double Vobc::single_vehicle_gap_m(double speed_mps) const {
  // The curve to stop_aim_m(rear - separation) reaches speed_mps at D(speed) before it.
  return alone_driving_.stopping_curve().distance_m(speed_mps, 0.0) + spacing_separation_m() -
         alone_driving_.stop_aim_m(0.0);
}

// ------------------------------------------------------------------ allocate (both roles)

void Vobc::allocate(const Demand &demand, const MeasuredState &own, double dt_s, VobcOutput &out) {
  out.source = demand.source;
  out.demanded_acceleration_mps2 = demand.acceleration_mps2;
  out.target_speed_mps = demand.target_speed_mps;
  switch (demand.drive) {
  case Drive::emergency_brake: {
    const ForceCommand released = forces_.release();
    out.traction_force_N = released.traction_force_N;
    // The service brake applied when the emergency brake was requested stays applied
    // until the emergency brake acts (t_free): the vehicle does not coast through the
    // idle time.
    out.brake_force_N = emergency_elapsed_s_ + dt_s < vehicle_.emergency_brake_idle_time_s
                            ? brake_before_emergency_N_
                            : released.brake_force_N;
    emergency_elapsed_s_ += dt_s;
    out.emergency_brake = true;
    return;
  }
  case Drive::at_once:
    set_forces(out, forces_.intervene(demand.acceleration_mps2, own, dt_s));
    return;
  case Drive::tracked:
    set_forces(out, forces_.allocate(demand.acceleration_mps2, own, dt_s, demand.keep_brake_ready));
    return;
  case Drive::hold:
    set_forces(out, forces_.hold(own, controller_.stopping_deceleration_mps2, dt_s));
    return;
  }
}

// The demands both roles share: the emergency brake (the shaper at standstill when the
// latch opens), a service brake intervention (-a_sb, beyond the comfort limits, at
// once) and the holding brake (the demand reported ramps to 0).
Vobc::Demand Vobc::protection_demand(Mode mode, double dt_s) {
  switch (mode) {
  case Mode::emergency_brake:
    driving().shaper().reset(0.0);
    return {Drive::emergency_brake, -vehicle_.emergency_brake_deceleration_mps2, false,
            ControlSource::protection};
  case Mode::intervention: {
    const double demand_mps2 = -vehicle_.service_brake_deceleration_mps2;
    driving().shaper().reset(demand_mps2);
    return {Drive::at_once, demand_mps2, false, ControlSource::protection};
  }
  case Mode::final_stop:
  case Mode::drive:
  case Mode::hold:
    break;
  }
  return {Drive::hold, driving().shaper().shape(0.0, dt_s), false, ControlSource::dwell};
}

// ------------------------------------------------------------------ follower

Vobc::FollowerSupervision Vobc::supervise_follower(const VobcInputs &inputs, double dt_s) {
  const MeasuredState &own = inputs.own;
  FollowerSupervision sup;
  // The lock-step's V2V is one period old (the node): only an older one is credited.
  sup.spacing = follower_.supervise(own, inputs.own_grade, inputs.sim_time_s, inputs.front,
                                    inputs.radar, dt_s);
  if (separating_ &&
      (!inputs.front || (sup.spacing.v2v_fresh &&
                         sup.spacing.protected_gap_m >= single_vehicle_gap_m(own.speed_mps)))) {
    // Single-vehicle spacing reached (or no V2V of the vehicle left at all): alone.
    sup.alone = true;
    return sup;
  }
  sup.protection = protection_.supervise(own, inputs.end_of_authority_m);
  if (sup.spacing.action == SpacingAction::emergency_brake && own.speed_mps > 0.0) {
    protection_.request_emergency_brake();
  }
  return sup;
}

Vobc::Mode Vobc::follower_mode(const VobcInputs &inputs, const FollowerSupervision &sup) {
  const MeasuredState &own = inputs.own;
  const SpacingStatus &spacing = sup.spacing;
  const bool standing = own.speed_mps <= 0.0;
  const bool front_standing = spacing.v2v_fresh && spacing.front_speed_mps <= 0.0;
  // Standing at the formation's reference, not at a manoeuvre's moving one.
  const double formation_error_m = spacing.gap_m - spacing.formation_reference_gap_m;
  const bool authority_ahead = !inputs.end_of_authority_m ||
                               *inputs.end_of_authority_m - own.position_m > kRestartDistance_m;
  // At the end of authority below the hold speed the final stop ends the stop, as at a
  // station (the tail of the station curve that caps the APF demand never reaches 0).
  const bool at_authority = inputs.end_of_authority_m &&
                            *inputs.end_of_authority_m - own.position_m < kArrivalWindow_m &&
                            own.speed_mps < controller_.stop_hold_speed_mps;
  if (state_ != VobcState::running) {
    final_stop_.end();
  } else if (at_authority && !final_stop_.active() && !standing) {
    final_stop_.begin(own.speed_mps, driving().shaper().demand_mps2(), controller_.max_jerk_mps3);
  }
  if (state_ == VobcState::waiting && inputs.sim_time_s >= command_->departure_time_s &&
      spacing.v2v_fresh && authority_ahead &&
      (!front_standing || formation_error_m > kArrivalWindow_m)) {
    state_ = VobcState::running;
    if (held_) {
      // Held at an authority while the vehicle ahead ran on: from the next step a join
      // closes the gap again, as after a topology change.
      follower_.reset();
      held_ = false;
    }
  } else if (state_ == VobcState::running && standing &&
             ((front_standing && formation_error_m <= kArrivalWindow_m) || !authority_ahead)) {
    state_ = VobcState::waiting;
    held_ = !authority_ahead;
    final_stop_.end();
  }
  if (protection_.emergency_brake_latched()) {
    return Mode::emergency_brake;
  }
  if (sup.protection.service_brake_intervention ||
      (spacing.action == SpacingAction::service_brake && !standing)) {
    return Mode::intervention;
  }
  return state_ == VobcState::running ? Mode::drive : Mode::hold;
}

Vobc::Demand Vobc::follower_demand(Mode mode, const VobcInputs &inputs,
                                   const FollowerSupervision &sup, double dt_s) {
  const MeasuredState &own = inputs.own;
  Demand demand;
  if (mode != Mode::drive) {
    demand = protection_demand(mode, dt_s);
  } else {
    const double permitted_mps = sup.protection.permitted_speed_mps;
    double raw_mps2 =
        follower_.demand_mps2(sup.spacing, {own.speed_mps, own.acceleration_mps2, permitted_mps,
                                            driving().shaper().demand_mps2(), dt_s});
    // The station braking curve to the end of authority caps the following; a leaver
    // separating from the vehicle it left also brakes for its own destination (it may
    // reach it before it has single-vehicle spacing: the gap then opens as it stops).
    std::optional<double> cap_m = inputs.end_of_authority_m;
    if (separating_ && destination_ != nullptr && (!cap_m || destination_stop_m(own) < *cap_m)) {
      cap_m = destination_stop_m(own);
    }
    if (final_stop_.active()) {
      raw_mps2 = std::min(raw_mps2, final_stop_.demand_mps2(own.speed_mps));
    } else if (cap_m) {
      // Only where the braking curve binds: far from the point the target is the ATO's
      // cruise below the permitted speed, which would replace the follower law.
      const DrivingTarget target =
          driving().target(config::DrivingProfile::ato, own, 0.0, *cap_m, permitted_mps);
      if (target.source == ControlSource::station_stop) {
        raw_mps2 = std::min(raw_mps2, target.slope_mps2 + controller_.speed_gain_per_s *
                                                              (target.speed_mps - own.speed_mps));
      }
    }
    // The project's law (and the CACC): jerk-limited, the brake kept ready
    // (ForceAllocator), so that a follower brakes when the vehicle ahead does, not one
    // brake idle time later. The paper's: Eq. 26's bounds only, the force at once.
    if (follower_.law().jerk_limited()) {
      demand = {Drive::tracked, driving().shaper().shape(raw_mps2, dt_s), true,
                ControlSource::formation};
    } else {
      demand = {Drive::at_once, driving().shaper().bound(raw_mps2), false,
                ControlSource::formation};
    }
  }
  demand.target_speed_mps = sup.spacing.front_speed_mps;
  return demand;
}

VobcOutput Vobc::update_follower(const VobcInputs &inputs, double dt_s) {
  const FollowerSupervision sup = supervise_follower(inputs, dt_s);
  if (sup.alone) {
    separating_ = false;
    follower_.reset();
    return update_alone_or_leading(inputs, dt_s);
  }
  const Mode mode = follower_mode(inputs, sup);
  const Demand demand = follower_demand(mode, inputs, sup, dt_s);
  VobcOutput out;
  out.speed_limit_mps = sup.protection.permitted_speed_mps;
  allocate(demand, inputs.own, dt_s, out);
  out.state = state_;
  out.spacing = sup.spacing;
  const double target_gap_m = separating_
                                  ? single_vehicle_gap_m(inputs.own.speed_mps) + kHandoverMargin_m
                                  : sup.spacing.formation_reference_gap_m;
  follower_.advance_manoeuvre(sup.spacing, target_gap_m, sup.protection.permitted_speed_mps, dt_s);
  return out;
}

VobcOutput Vobc::update(const VobcInputs &inputs, double dt_s) {
  if (inputs.command &&
      (!command_status_.revision || inputs.command->revision != *command_status_.revision) &&
      inputs.sim_time_s + 0.5 * dt_s >= inputs.command->effective_time_s) {
    accept(*inputs.command);
  }
  if (inputs.emergency_stop_request) {
    protection_.request_emergency_brake();
  }
  VobcOutput out = following() || separating() ? update_follower(inputs, dt_s)
                                               : update_alone_or_leading(inputs, dt_s);
  if (!out.emergency_brake) {
    emergency_elapsed_s_ = 0.0;
    brake_before_emergency_N_ = out.brake_force_N;
  }
  return out;
}

// ------------------------------------------------------------------ alone or leading

Vobc::AloneSupervision Vobc::supervise_alone(const VobcInputs &inputs) {
  const MeasuredState &own = inputs.own;
  AloneSupervision sup;
  // Stopping points: the destination's, the end of authority, behind the vehicle ahead
  // (the control one on the V2V gap, the protected one on the smaller of V2V and radar).
  std::optional<double> protected_point_m;
  if (destination_ != nullptr) {
    sup.stopping_point_m = destination_stop_m(own);
    protected_point_m = sup.stopping_point_m;
    const auto lower = [&](std::optional<double> &point, double candidate_m) {
      if (candidate_m < *point) {
        point = candidate_m;
        return true;
      }
      return false;
    };
    if (inputs.end_of_authority_m) {
      sup.held = lower(sup.stopping_point_m, *inputs.end_of_authority_m);
      lower(protected_point_m, *inputs.end_of_authority_m);
    }
    const std::optional<VehicleAhead> ahead = vehicle_ahead(
        own, inputs.sim_time_s, inputs.front, inputs.radar, controller_.v2v_timeout_s);
    if (ahead) {
      const double separation_m = spacing_separation_m();
      if (lower(sup.stopping_point_m, own.position_m + ahead->control_gap_m - separation_m)) {
        sup.held = true;
        sup.stopping_point_speed_mps = ahead->speed_mps;
      }
      lower(protected_point_m, own.position_m + ahead->protected_gap_m - separation_m);
    }
  }
  // A newly named formation rear (a join) counts in the protection's permitted speed
  // from the first step the leader is not above the permitted speed over it: until
  // then the driving function slows the leader to it, instead of a service brake
  // intervention at the topology change.
  std::optional<double> supervised_rear_m;
  if (inputs.formation_rear_m) {
    sup.formation_limit_mps = protection_.permitted_speed_over(
        std::min(*inputs.formation_rear_m, own.position_m - vehicle_.length_m), own.position_m);
    rear_admitted_ = rear_admitted_ || own.speed_mps <= sup.formation_limit_mps;
    if (rear_admitted_) {
      supervised_rear_m = inputs.formation_rear_m;
    }
  }
  sup.protection = protection_.supervise(own, protected_point_m, supervised_rear_m);
  return sup;
}

Vobc::Mode Vobc::alone_mode(const VobcInputs &inputs, const AloneSupervision &sup) {
  if (sup.stopping_point_m) {
    advance_state(inputs, *sup.stopping_point_m, sup.held);
  } else {
    state_ = VobcState::waiting;
  }
  if (state_ != VobcState::stopping) {
    final_stop_.end();
  }
  if (sup.protection.emergency_brake) {
    return Mode::emergency_brake;
  }
  if (sup.protection.service_brake_intervention) {
    return Mode::intervention;
  }
  if (final_stop_.active()) {
    return Mode::final_stop;
  }
  return state_ == VobcState::running || state_ == VobcState::stopping ? Mode::drive : Mode::hold;
}

Vobc::Demand Vobc::alone_demand(Mode mode, const VobcInputs &inputs, const AloneSupervision &sup,
                                double dt_s) {
  const MeasuredState &own = inputs.own;
  switch (mode) {
  case Mode::intervention: {
    Demand demand = protection_demand(mode, dt_s);
    demand.target_speed_mps = sup.protection.permitted_speed_mps - controller_.limit_margin_mps;
    return demand;
  }
  case Mode::final_stop: // the final stop aims at standstill
    return {Drive::tracked, driving().shaper().shape(final_stop_.demand_mps2(own.speed_mps), dt_s),
            true, ControlSource::station_stop, 0.0};
  case Mode::drive: {
    const DrivingTarget target = driving().target(
        command_->profile, own, inputs.sim_time_s - departed_at_s_, *sup.stopping_point_m,
        std::min(sup.protection.permitted_speed_mps, sup.formation_limit_mps),
        sup.stopping_point_speed_mps);
    if (target.source == ControlSource::station_stop) {
      state_ = VobcState::stopping;
    }
    const double demand_mps2 = driving().demand(target, own.speed_mps, dt_s);
    return {Drive::tracked, demand_mps2, driving().keep_brake_ready(own, *sup.stopping_point_m),
            target.source, target.speed_mps};
  }
  case Mode::emergency_brake:
  case Mode::hold:
    break;
  }
  Demand demand = protection_demand(mode, dt_s);
  if (mode == Mode::hold && !sup.stopping_point_m) {
    demand.source = ControlSource::none;
  }
  return demand;
}

VobcOutput Vobc::update_alone_or_leading(const VobcInputs &inputs, double dt_s) {
  const AloneSupervision sup = supervise_alone(inputs);
  const Mode mode = alone_mode(inputs, sup);
  const Demand demand = alone_demand(mode, inputs, sup, dt_s);
  VobcOutput out;
  out.speed_limit_mps = sup.protection.permitted_speed_mps;
  if (sup.stopping_point_m) {
    out.distance_to_stop_m = *sup.stopping_point_m - inputs.own.position_m;
  }
  allocate(demand, inputs.own, dt_s, out);
  out.state = state_;
  return out;
}

void check_startup(const config::Scenario &scenario, const config::ScenarioVehicle &vehicle) {
  const Vobc vobc(scenario.controller_of(vehicle), vehicle.params, vehicle.load_kg, scenario.line,
                  vehicle.speed_curve, scenario.environment);
  (void)vobc;
}

} // namespace ifom::vobc
