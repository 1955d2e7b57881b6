#include "ifom/vobc/vobc.hpp"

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

// Speed step of the start-up check that the braking curves stay inside the EB curves [m/s].
constexpr double kCurveCheckStep_mps = 0.05;

void require(bool condition, const std::string &what) {
  if (!condition) {
    throw std::invalid_argument("VOBC parameters: " + what);
  }
}

void validate_parameters(const config::ControllerParams &controller,
                         const config::VehicleParams &vehicle, double load_kg) {
  require(controller.max_acceleration_mps2 > 0.0, "max_acceleration_mps2 must be > 0");
  require(controller.max_deceleration_mps2 > 0.0, "max_deceleration_mps2 must be > 0");
  require(controller.max_jerk_mps3 > 0.0, "max_jerk_mps3 must be > 0");
  require(controller.speed_gain_per_s > 0.0, "speed_gain_per_s must be > 0");
  require(controller.limit_margin_mps >= 0.0, "limit_margin_mps must be >= 0");
  require(controller.overspeed_eb_margin_mps > 0.0, "overspeed_eb_margin_mps must be > 0");
  require(controller.stopping_deceleration_mps2 > 0.0 &&
              controller.stopping_deceleration_mps2 <= controller.max_deceleration_mps2,
          "stopping_deceleration_mps2 must be in (0, max_deceleration_mps2]");
  require(controller.stop_hold_speed_mps > 0.0, "stop_hold_speed_mps must be > 0");
  require(controller.safety_margin_m >= 0.0, "safety_margin_m must be >= 0");
  require(controller.leader_max_acceleration_mps2 > 0.0 &&
              controller.leader_max_acceleration_mps2 <= controller.max_acceleration_mps2,
          "leader_max_acceleration_mps2 must be in (0, max_acceleration_mps2]");
  require(controller.leader_max_deceleration_mps2 > 0.0 &&
              controller.leader_max_deceleration_mps2 <= controller.max_deceleration_mps2,
          "leader_max_deceleration_mps2 must be in (0, max_deceleration_mps2]");
  require(vehicle.length_m > 0.0, "vehicle length_m must be > 0");
  require(vehicle.empty_mass_kg > 0.0, "vehicle empty_mass_kg must be > 0");
  require(load_kg >= 0.0, "load_kg must be >= 0");
  require(vehicle.rotating_mass_factor >= 1.0, "vehicle rotating_mass_factor must be >= 1");
  require(vehicle.max_speed_mps > 0.0, "vehicle max_speed_mps must be > 0");
  require(vehicle.max_traction_force_N > 0.0, "vehicle max_traction_force_N must be > 0");
  require(vehicle.max_traction_power_W > 0.0, "vehicle max_traction_power_W must be > 0");
  require(vehicle.service_brake_deceleration_mps2 >= controller.max_deceleration_mps2,
          "vehicle service_brake_deceleration_mps2 must be >= max_deceleration_mps2");
  require(vehicle.emergency_brake_deceleration_mps2 > 0.0,
          "vehicle emergency_brake_deceleration_mps2 must be > 0");
  require(vehicle.service_brake_idle_time_s >= 0.0 && vehicle.emergency_brake_idle_time_s >= 0.0,
          "vehicle brake idle times must be >= 0");
}

// The driving function's braking curves must lie inside the EB intervention curves: at
// every speed, the service curve to a target starts braking farther from it than the EB
// intervention point. Each target is checked with the steepest downhill grade over the
// stretch the vehicle brakes on towards it (the service braking distance from the design
// speed plus the vehicle's length).
void validate_curves(const config::ControllerParams &controller,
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
    require(emergency.deceleration_mps2 > 0.0,
            "emergency deceleration does not cover the downhill grade before a target");
    for (double v = std::max(target.eb_aim_mps, kCurveCheckStep_mps); v <= vehicle.max_speed_mps;
         v += kCurveCheckStep_mps) {
      const double service_start_m =
          target.service_aim_m - service.distance_m(v, target.service_aim_mps);
      const double eb_trigger_m = target.eb_aim_m - emergency.distance_m(v, target.eb_aim_mps);
      require(service_start_m < eb_trigger_m, target.what);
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
    : controller_(controller), vehicle_(vehicle), geometry_(line),
      protection_(controller, vehicle, geometry_, environment.gravity_mps2),
      follower_(controller, vehicle, geometry_, environment.gravity_mps2),
      alone_driving_(controller, vehicle, geometry_, SpeedCurveProfile(speed_curve)),
      leader_driving_(leader_controller(controller), vehicle, geometry_,
                      SpeedCurveProfile(speed_curve)),
      forces_(vehicle, load_kg, geometry_, environment, controller.max_jerk_mps3) {
  validate_parameters(controller, vehicle, load_kg);
  validate_curves(controller, vehicle, geometry_, protection_, alone_driving_);
  validate_curves(leader_controller(controller), vehicle, geometry_, protection_, leader_driving_);
}

void Vobc::refuse(const OperationCommand &command, std::string reason) {
  command_status_ = {command.revision, false, std::move(reason)};
  destination_ = nullptr;
  state_ = VobcState::waiting;
}

void Vobc::accept(const OperationCommand &command) {
  command_ = command;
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
  if (destination == nullptr) {
    refuse(command, "unknown destination station '" + command.destination_station + "'");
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

void Vobc::advance_state(const VobcInputs &inputs, std::optional<double> stopping_point_m) {
  if (!stopping_point_m) {
    state_ = VobcState::waiting;
    return;
  }
  const double speed_mps = inputs.own.speed_mps;
  const bool at_point = *stopping_point_m - inputs.own.position_m < kArrivalWindow_m;
  const bool standing = speed_mps <= 0.0;
  switch (state_) {
  case VobcState::waiting:
    if (inputs.sim_time_s >= command_->departure_time_s) {
      state_ = at_point && standing ? VobcState::dwelling : VobcState::running;
      departed_at_s_ = inputs.sim_time_s;
    }
    break;
  case VobcState::running:
  case VobcState::stopping:
    if (standing && (final_stop_.active() || at_point)) {
      state_ = VobcState::dwelling;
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

void Vobc::emergency_brake(VobcOutput &out, double dt_s) {
  const ForceCommand released = forces_.release();
  driving().shaper().reset(0.0); // standstill when the latch opens
  out.traction_force_N = released.traction_force_N;
  // The service brake applied when the emergency brake was requested stays applied until
  // the emergency brake acts (t_free): the vehicle does not coast through the idle time.
  out.brake_force_N = emergency_elapsed_s_ + dt_s < vehicle_.emergency_brake_idle_time_s
                          ? brake_before_emergency_N_
                          : released.brake_force_N;
  emergency_elapsed_s_ += dt_s;
  out.emergency_brake = true;
  out.source = ControlSource::protection;
  out.demanded_acceleration_mps2 = -vehicle_.emergency_brake_deceleration_mps2;
}

void Vobc::service_brake_intervention(VobcOutput &out, const MeasuredState &own, double dt_s) {
  const double demand_mps2 = -vehicle_.service_brake_deceleration_mps2;
  driving().shaper().reset(demand_mps2);
  const ForceCommand forces = forces_.intervene(demand_mps2, own, dt_s);
  set_forces(out, forces);
  out.source = ControlSource::protection;
  out.demanded_acceleration_mps2 = demand_mps2;
}

void Vobc::hold(VobcOutput &out, const MeasuredState &own, double dt_s) {
  const ForceCommand forces = forces_.hold(own, controller_.stopping_deceleration_mps2, dt_s);
  set_forces(out, forces);
  out.demanded_acceleration_mps2 = driving().shaper().shape(0.0, dt_s);
}

VobcOutput Vobc::update_follower(const VobcInputs &inputs, double dt_s) {
  const MeasuredState &own = inputs.own;
  const ProtectionStatus protection = protection_.supervise(own, std::nullopt);
  SpacingStatus spacing =
      follower_.supervise(own, inputs.own_grade, inputs.sim_time_s, inputs.front, inputs.radar);
  if (spacing.action == SpacingAction::emergency_brake && own.speed_mps > 0.0) {
    protection_.request_emergency_brake();
  }
  const bool standing = own.speed_mps <= 0.0;
  const bool front_standing = spacing.v2v_fresh && spacing.front_speed_mps <= 0.0;
  if (state_ == VobcState::waiting && inputs.sim_time_s >= command_->departure_time_s &&
      spacing.v2v_fresh && (!front_standing || spacing.spacing_error_m > kArrivalWindow_m)) {
    state_ = VobcState::running;
  } else if (state_ == VobcState::running && standing && front_standing &&
             spacing.spacing_error_m <= kArrivalWindow_m) {
    state_ = VobcState::waiting;
  }

  VobcOutput out;
  out.speed_limit_mps = protection.permitted_speed_mps;
  out.target_speed_mps = spacing.front_speed_mps;
  if (protection_.emergency_brake_latched()) {
    emergency_brake(out, dt_s);
  } else if (protection.service_brake_intervention ||
             (spacing.action == SpacingAction::service_brake && !standing)) {
    service_brake_intervention(out, own, dt_s);
  } else if (state_ == VobcState::running) {
    const double demand_mps2 = driving().shaper().shape(
        follower_.demand_mps2(spacing, own.speed_mps, protection.permitted_speed_mps), dt_s);
    // The brake is kept ready (ForceAllocator): a follower must brake when the vehicle
    // ahead does, not one brake idle time later.
    const ForceCommand forces = forces_.allocate(demand_mps2, own, dt_s, true);
    set_forces(out, forces);
    out.source = ControlSource::formation;
    out.demanded_acceleration_mps2 = demand_mps2;
  } else {
    hold(out, own, dt_s);
    out.source = ControlSource::dwell;
  }
  out.state = state_;
  out.spacing = spacing;
  return out;
}

VobcOutput Vobc::update(const VobcInputs &inputs, double dt_s) {
  if (inputs.command &&
      (!command_status_.revision || inputs.command->revision != *command_status_.revision)) {
    accept(*inputs.command);
  }
  if (inputs.emergency_stop_request) {
    protection_.request_emergency_brake();
  }
  VobcOutput out =
      following() ? update_follower(inputs, dt_s) : update_alone_or_leading(inputs, dt_s);
  if (!out.emergency_brake) {
    emergency_elapsed_s_ = 0.0;
    brake_before_emergency_N_ = out.brake_force_N;
  }
  return out;
}

VobcOutput Vobc::update_alone_or_leading(const VobcInputs &inputs, double dt_s) {
  const MeasuredState &own = inputs.own;
  std::optional<double> stopping_point_m;
  if (destination_ != nullptr) {
    stopping_point_m = destination_->stopping_point_m;
  }
  const ProtectionStatus protection =
      protection_.supervise(own, stopping_point_m, inputs.formation_rear_m);
  advance_state(inputs, stopping_point_m);
  if (state_ != VobcState::stopping) {
    final_stop_.end();
  }

  VobcOutput out;
  out.speed_limit_mps = protection.permitted_speed_mps;
  if (stopping_point_m) {
    out.distance_to_stop_m = *stopping_point_m - own.position_m;
  }

  if (protection.emergency_brake) {
    emergency_brake(out, dt_s);
  } else if (protection.service_brake_intervention) {
    service_brake_intervention(out, own, dt_s);
    out.target_speed_mps = protection.permitted_speed_mps - controller_.limit_margin_mps;
  } else if (final_stop_.active()) {
    const double demand_mps2 =
        driving().shaper().shape(final_stop_.demand_mps2(own.speed_mps), dt_s);
    const ForceCommand forces = forces_.allocate(demand_mps2, own, dt_s, true);
    set_forces(out, forces);
    out.source = ControlSource::station_stop;
    out.demanded_acceleration_mps2 = demand_mps2;
    out.target_speed_mps = 0.0; // the final stop aims at standstill
  } else if (state_ == VobcState::running || state_ == VobcState::stopping) {
    const DrivingTarget target =
        driving().target(command_->profile, own, inputs.sim_time_s - departed_at_s_,
                         *stopping_point_m, protection.permitted_speed_mps);
    if (target.source == ControlSource::station_stop) {
      state_ = VobcState::stopping;
    }
    const double demand_mps2 = driving().demand(target, own.speed_mps, dt_s);
    const ForceCommand forces = forces_.allocate(
        demand_mps2, own, dt_s, driving().keep_brake_ready(own, *stopping_point_m));
    set_forces(out, forces);
    out.source = target.source;
    out.demanded_acceleration_mps2 = demand_mps2;
    out.target_speed_mps = target.speed_mps;
  } else {
    hold(out, own, dt_s);
    out.source = stopping_point_m ? ControlSource::dwell : ControlSource::none;
  }
  out.state = state_;
  return out;
}

} // namespace ifom::vobc
