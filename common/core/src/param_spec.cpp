#include "ifom/common/param_spec.hpp"

#include "ifom/common/scenario_loader.hpp"
#include "param_reader.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace ifom::config {

namespace {

constexpr bool required = true;
constexpr bool optional = false;
constexpr Relation none{};
constexpr Bounds rotating_mass_bounds{1.0, 2.0, false, false};
constexpr Bounds rolling_bounds{0.0, 1.0, false, true};
constexpr Bounds adhesion_bounds{0.0, 2.0, true, false};
constexpr Bounds formation_size_bounds{2.0, 64.0, false, false};
constexpr Bounds side_wheels{1.0, 8.0, false, false}; // wheels per bogie side [-]
constexpr Bounds below_beam_top{-std::numeric_limits<double>::infinity(), 0.0, false, true};

using V = VehicleParams;
using C = ControllerParams;
using S = SupervisionParams;
using M = MultibodyParams;
using P = ServiceParams;
using D = ServiceDirection;
using B = ServiceBandDirection;
using W = StationWeights;
constexpr Bounds time_of_day{0.0, kMaxDuration_s, false, true}; // [0, 86400) s of day
constexpr Bounds count_bounds{0.0, 1000.0, false, false};
constexpr Bounds door_bounds{1.0, 16.0, false, false};

} // namespace

const std::vector<ParamSpec<VehicleParams>> &vehicle_spec() {
  static const std::vector<ParamSpec<V>> spec{
      {"length_m", &V::length_m, "m", positive, required, none, "body length",
       Core::vobc | Core::plant},
      {"empty_mass_kg", &V::empty_mass_kg, "kg", positive, required, none, "tare mass",
       Core::vobc | Core::plant},
      {"max_payload_kg", &V::max_payload_kg, "kg", non_negative, required, none,
       "upper bound of a scenario's `load_kg`"},
      {"rotating_mass_factor", &V::rotating_mass_factor, "-", rotating_mass_bounds, required, none,
       "delta of Eq. 19: effective mass = delta x M", Core::vobc | Core::plant},
      {"max_speed_mps", &V::max_speed_mps, "m/s", positive, required, none, "design speed",
       Core::vobc},
      {"min_curve_radius_m", &V::min_curve_radius_m, "m", positive, required, none,
       "tightest horizontal curve the vehicle may run; every curve of a scenario's line must be "
       "at least as wide"},
      {"rolling_coefficient", &V::rolling_coefficient, "-", rolling_bounds, required, none,
       "f of Eq. 13"},
      {"guide_wheel_preload_N", &V::guide_wheel_preload_N, "N", non_negative, required, none,
       "F_spre of Eq. 13, per guide wheel"},
      {"stabilizing_wheel_preload_N", &V::stabilizing_wheel_preload_N, "N", non_negative, required,
       none, "F_wpre of Eq. 13, per stabilizing wheel"},
      {"drag_coefficient", &V::drag_coefficient, "-", positive, required, none, "C_D of Eq. 14"},
      {"frontal_area_m2", &V::frontal_area_m2, "m^2", positive, required, none, "A of Eq. 14"},
      {"cornering_stiffness_N_per_rad", &V::cornering_stiffness_N_per_rad, "N/rad", positive,
       required, none, "k_alpha of Eq. 16, all running tyres together"},
      {"bogie_half_wheelbase_m", &V::bogie_half_wheelbase_m, "m", positive, required, none,
       "alpha = half wheelbase / radius in Eq. 16"},
      {"tunnel_resistance_N_per_kN_per_m", &V::tunnel_resistance_N_per_kN_per_m, "N/kN/m",
       non_negative, required, none, "0.00013 of Eq. 20, per kN of weight per m of tunnel"},
      {"max_traction_force_N", &V::max_traction_force_N, "N", positive, required, none,
       "traction force limit", Core::vobc | Core::plant},
      {"max_traction_power_W", &V::max_traction_power_W, "W", positive, required, none,
       "traction power limit (at the wheel)", Core::vobc | Core::plant},
      {"service_brake_deceleration_mps2", &V::service_brake_deceleration_mps2, "m/s^2", positive,
       required, none,
       "maximum service brake; at the vehicle's mass at least the controller's "
       "`max_deceleration_mps2` (checked when a scenario is loaded and by the VOBC)",
       Core::plant},
      {"emergency_brake_deceleration_mps2", &V::emergency_brake_deceleration_mps2, "m/s^2",
       positive, required, at_least("service_brake_deceleration_mps2"),
       "guaranteed emergency brake", Core::vobc | Core::plant},
      {"service_brake_max_force_N", &V::service_brake_max_force_N, "N", positive, optional, none,
       "force limit of the service brake equipment; with the tyres' adhesion it caps the rate, so "
       "a heavier vehicle decelerates less (common/braking.hpp); none: no limit"},
      {"emergency_brake_max_force_N", &V::emergency_brake_max_force_N, "N", positive, optional,
       none, "the same for the emergency brake"},
      {"tyre_adhesion_dry", &V::tyre_adhesion_dry, "-", adhesion_bounds, optional, none,
       "largest braking force per normal force of a rubber tyre on the dry beam; none: not "
       "limited"},
      {"tyre_adhesion_wet", &V::tyre_adhesion_wet, "-", adhesion_bounds, optional, none,
       "the same on the wet beam (scenario `environment.surface: wet`)"},
      {"service_brake_idle_time_s", &V::service_brake_idle_time_s, "s", non_negative, required,
       none, "delay from request to force", Core::vobc | Core::plant},
      {"emergency_brake_idle_time_s", &V::emergency_brake_idle_time_s, "s", non_negative, required,
       none, "delay from request to force (t_free)", Core::vobc | Core::plant},
      {"command_deadline_s", &V::command_deadline_s, "s", positive, required, none,
       "with no command from the VOBC for this long the vehicle applies the emergency brake; "
       "a whole multiple of the scenario's period_s and, in a formation, at least the "
       "v2v_timeout_s of the member behind (it must not brake later)",
       Core::plant},
      {"max_regenerative_power_W", &V::max_regenerative_power_W, "W", non_negative, required, none,
       "electric brake power limit", Core::plant},
      {"battery_capacity_J", &V::battery_capacity_J, "J", positive, required, none, "usable energy",
       Core::plant},
      {"battery_initial_soc", &V::battery_initial_soc, "-", unit_interval, required, none,
       "state of charge at t = 0"},
      {"battery_voltage_V", &V::battery_voltage_V, "V", positive, required, none, "nominal",
       Core::plant},
      {"motor_efficiency", &V::motor_efficiency, "-", efficiency, required, none,
       "motor and inverter", Core::plant},
      {"transmission_efficiency", &V::transmission_efficiency, "-", efficiency, required, none,
       "gearbox", Core::plant},
      {"auxiliary_power_W", &V::auxiliary_power_W, "W", non_negative, required, none, "hotel load"},
      {"radar_range_m", &V::radar_range_m, "m", positive, required, none, "radar range"},
      {"radar_noise_m", &V::radar_noise_m, "m", non_negative, required, none,
       "1-sigma range noise"},
      {"odometry_noise_mps", &V::odometry_noise_mps, "m/s", non_negative, required, none,
       "1-sigma speed noise"},
  };
  return spec;
}

const std::vector<ParamSpec<MultibodyParams>> &multibody_spec() {
  static const std::vector<ParamSpec<M>> spec{
      {"bogie_mass_kg", &M::bogie_mass_kg, "kg", positive, required, none,
       "one bogie (the load is in the car body); two bogies weigh less than `empty_mass_kg`"},
      {"body_roll_gyration_radius_m", &M::body_roll_gyration_radius_m, "m", positive, required,
       none, "I_body,x = m_body r^2"},
      {"body_pitch_gyration_radius_m", &M::body_pitch_gyration_radius_m, "m", positive, required,
       none, "I_body,y = m_body r^2"},
      {"bogie_roll_gyration_radius_m", &M::bogie_roll_gyration_radius_m, "m", positive, required,
       none, "a bogie's roll inertia = its mass x r^2"},
      {"bogie_pitch_gyration_radius_m", &M::bogie_pitch_gyration_radius_m, "m", positive, required,
       none, "a bogie's pitch inertia = its mass x r^2"},
      {"bogie_half_spacing_m", &M::bogie_half_spacing_m, "m", positive, required, none,
       "body centre to each bogie centre; > `bogie_half_wheelbase_m`, the outer axles within half "
       "the length"},
      {"bogie_cg_height_m", &M::bogie_cg_height_m, "m", any_finite, required, none,
       "bogie centre of gravity"},
      {"l_bz_m", &M::l_bz_m, "m", positive, required, none,
       "bogie CG up to the secondary suspension (Eq. 28)"},
      {"l_fz_m", &M::l_fz_m, "m", positive, required, none,
       "secondary suspension up to the body CG (Eq. 28)"},
      {"air_spring_half_spacing_m", &M::air_spring_half_spacing_m, "m", positive, required, none,
       "lateral, 2 air springs per bogie"},
      {"secondary_vertical_stiffness_N_per_m", &M::secondary_vertical_stiffness_N_per_m, "N/m",
       positive, required, none, "k_az of Eq. 27-28, per air spring"},
      {"secondary_vertical_damping_Ns_per_m", &M::secondary_vertical_damping_Ns_per_m, "N s/m",
       non_negative, required, none, "c_az, per air spring"},
      {"secondary_lateral_stiffness_N_per_m", &M::secondary_lateral_stiffness_N_per_m, "N/m",
       positive, required, none, "k_ay, per air spring"},
      {"secondary_lateral_damping_Ns_per_m", &M::secondary_lateral_damping_Ns_per_m, "N s/m",
       non_negative, required, none, "c_ay, per air spring"},
      {"running_tyre_half_spacing_m", &M::running_tyre_half_spacing_m, "m", positive, required,
       none,
       "lateral, left/right running tyre of an axle; <= `beam_half_width_m`; twice it is the "
       "line's `running_surface.wheel_line_spacing_m` (checked when a scenario is loaded)"},
      {"running_tyre_stiffness_N_per_m", &M::running_tyre_stiffness_N_per_m, "N/m", positive,
       required, none, "vertical, per tyre"},
      {"running_tyre_damping_Ns_per_m", &M::running_tyre_damping_Ns_per_m, "N s/m", non_negative,
       required, none, "vertical, per tyre"},
      {"beam_half_width_m", &M::beam_half_width_m, "m", positive, required, none,
       "guide and stabilizing wheels' contact"},
      {"guide_wheels_per_bogie_side", &M::guide_wheels_per_bogie_side, "-", side_wheels, required,
       none, "per bogie and side; Eq. 13 counts 2 bogies x 2 sides x this"},
      {"guide_wheel_height_m", &M::guide_wheel_height_m, "m", below_beam_top, required, none,
       "contact height, below the beam top"},
      {"guide_wheel_stiffness_N_per_m", &M::guide_wheel_stiffness_N_per_m, "N/m", positive,
       required, none, "radial, per wheel"},
      {"guide_wheel_damping_Ns_per_m", &M::guide_wheel_damping_Ns_per_m, "N s/m", non_negative,
       required, none, "radial, per wheel"},
      {"stabilizing_wheels_per_bogie_side", &M::stabilizing_wheels_per_bogie_side, "-", side_wheels,
       required, none, "per bogie and side; Eq. 13 counts 2 bogies x 2 sides x this"},
      {"stabilizing_wheel_height_m", &M::stabilizing_wheel_height_m, "m", below_beam_top, required,
       none, "contact height, below the guide wheels (< `guide_wheel_height_m`)"},
      {"stabilizing_wheel_stiffness_N_per_m", &M::stabilizing_wheel_stiffness_N_per_m, "N/m",
       positive, required, none, "radial, per wheel"},
      {"stabilizing_wheel_damping_Ns_per_m", &M::stabilizing_wheel_damping_Ns_per_m, "N s/m",
       non_negative, required, none, "radial, per wheel"},
  };
  return spec;
}

const std::vector<ParamSpec<ControllerParams>> &controller_spec() {
  static const std::vector<ParamSpec<C>> spec{
      {"max_acceleration_mps2", &C::max_acceleration_mps2, "m/s^2", positive, required, none,
       "comfort limit a_tmax of Eq. 26", Core::vobc},
      {"max_deceleration_mps2", &C::max_deceleration_mps2, "m/s^2", positive, required, none,
       "comfort limit a_bmax of Eq. 26; at most each vehicle's service brake", Core::vobc},
      {"max_jerk_mps3", &C::max_jerk_mps3, "m/s^3", positive, required, none,
       "jerk the controller allows itself (0.6, under the 0.75 of Eq. 12)", Core::vobc},
      {"speed_gain_per_s", &C::speed_gain_per_s, "1/s", positive, required, none,
       "speed error to acceleration demand", Core::vobc},
      {"limit_margin_mps", &C::limit_margin_mps, "m/s", non_negative, required, none,
       "ATO target below each permitted speed", Core::vobc},
      {"overspeed_eb_margin_mps", &C::overspeed_eb_margin_mps, "m/s", positive, required, none,
       "emergency brake above permitted speed + margin", Core::vobc},
      {"stopping_deceleration_mps2", &C::stopping_deceleration_mps2, "m/s^2", positive, required,
       at_most("max_deceleration_mps2"), "station braking curve", Core::vobc},
      {"stop_hold_speed_mps", &C::stop_hold_speed_mps, "m/s", positive, required, none,
       "hold brake below this near the stopping point", Core::vobc},
      {"apf_k1_mps2", &C::apf_k1_mps2, "m/s^2", positive, required, none, "k1 of Eq. 23"},
      {"apf_k2_mps2", &C::apf_k2_mps2, "m/s^2", positive, required, none, "k2 of Eq. 23"},
      {"apf_feedforward_gain", &C::apf_feedforward_gain, "-", non_negative, required, none,
       "share of the front vehicle's acceleration (V2V) added to Eq. 23; 0 is the paper's law "
       "alone"},
      {"safe_gap_margin_m", &C::safe_gap_margin_m, "m", positive, required, none,
       "the follower's reference gap is at least Eq. 9's D_vmin + this; service brake below "
       "D_vmin + half of it, emergency brake below D_vmin"},
      {"spacing_preview_s", &C::spacing_preview_s, "s", non_negative, required, none,
       "the follower's reference gap takes the largest Eq. 9 distance (at matched speeds) over "
       "the grades the pair will be on in the next this many seconds"},
      {"leader_max_acceleration_mps2", &C::leader_max_acceleration_mps2, "m/s^2", positive,
       required, at_most("max_acceleration_mps2"),
       "a formation leader's comfort limit: below the followers' so that they can close a speed "
       "difference within Eq. 26",
       Core::vobc},
      {"leader_max_deceleration_mps2", &C::leader_max_deceleration_mps2, "m/s^2", positive,
       required, at_most("max_deceleration_mps2"), "the same for braking", Core::vobc},
      {"standstill_distance_m", &C::standstill_distance_m, "m", non_negative, required, none,
       "d_stop of Eq. 24; r of `ploeg_cacc`'s spacing policy r + h v"},
      {"time_gap_s", &C::time_gap_s, "s", non_negative, required, none,
       "t_s of Eq. 24; h of `ploeg_cacc` (there > 0)"},
      {"safety_margin_m", &C::safety_margin_m, "m", non_negative, required, none,
       "L_safe (Eq. 3, 9)", Core::vobc},
      {"v2v_timeout_s", &C::v2v_timeout_s, "s", positive, required, none,
       "V2V older than this counts as lost"},
      {"max_formation_size", &C::max_formation_size, "-", formation_size_bounds, required, none,
       "n of Eq. 4-6, most vehicles in one formation"},
      {"manoeuvre_speed_difference_mps", &C::manoeuvre_speed_difference_mps, "m/s", positive,
       required, none,
       "a joining vehicle closes (a leaving one opens) its gap at most this much faster (slower) "
       "than the vehicle ahead (docs/equations.md, Joining and splitting)"},
      {"manoeuvre_acceleration_mps2", &C::manoeuvre_acceleration_mps2, "m/s^2", positive, required,
       at_most("max_acceleration_mps2"), "largest relative acceleration of a join or split"},
      {"manoeuvre_jerk_mps3", &C::manoeuvre_jerk_mps3, "m/s^3", positive, required,
       at_most("max_jerk_mps3"), "largest rate of that relative acceleration"},
      {"cacc_kp_per_s2", &C::cacc_kp_per_s2, "1/s^2", positive, optional, none,
       "k_p of the CACC of Ploeg et al. (ITSC 2011), on the spacing error d - (r + h v); "
       "required with `follower_law: ploeg_cacc`, unused otherwise",
       Core::vobc},
      {"cacc_kd_per_s", &C::cacc_kd_per_s, "1/s", positive, optional, none,
       "k_d of the same CACC, on the rate of the spacing error; with `ploeg_cacc` above k_p x "
       "`cacc_actuator_lag_s` (Ploeg et al.: the follower's own loop stable)",
       Core::vobc},
      {"cacc_actuator_lag_s", &C::cacc_actuator_lag_s, "s", non_negative, optional, none,
       "tau of the first-order drive-line model the CACC gains are designed for (Ploeg et al.); "
       "only in the check on `cacc_kd_per_s` (the plant has no such lag)",
       Core::vobc},
  };
  return spec;
}

const std::vector<ParamSpec<SupervisionParams>> &supervision_spec() {
  static const std::vector<ParamSpec<S>> spec{
      {"adjustment_coefficient", &S::adjustment_coefficient, "-", positive, required, none,
       "Kq of Eq. 1", Core::ats},
      {"hold_s", &S::hold_s, "s", non_negative, required, none,
       "minimum time between adjustments of one direction", Core::ats},
      {"evaluation_interval_s", &S::evaluation_interval_s, "s", positive, required, none,
       "how often the ATS judges; a whole multiple of `ats_cycle_s` (checked when a scenario is "
       "loaded)",
       Core::ats},
      {"command_lead_s", &S::command_lead_s, "s", positive, required, none,
       "an order takes effect this long after its judgment (rounded to whole periods; "
       "docs/design.md)",
       Core::ats},
      {"reference_capacity_pph", &S::reference_capacity_pph, "passengers/h", positive, required,
       none, "C_ref, the capacity a coefficient of 1 stands for", Core::ats},
      {"vehicle_capacity_pax", &S::vehicle_capacity_pax, "-", positive, required, none,
       "passengers per vehicle", Core::ats},
      {"cycle_time_s", &S::cycle_time_s, "s", positive, required, none,
       "one round trip of a vehicle", Core::ats},
      {"route_request_distance_m", &S::route_request_distance_m, "m", positive, required, none,
       "the ATS asks for a vehicle's route at a switch when its front is this close to the "
       "switch",
       Core::ats},
      {"route_retry_s", &S::route_retry_s, "s", positive, required, none,
       "a refused route request is repeated after this time", Core::ats},
      {"ats_cycle_s", &S::ats_cycle_s, "s", positive, required, none,
       "the ATS's cycle, a whole multiple of the scenario's `period_s` (checked when a scenario "
       "is loaded): route requests, route answers and the orders' marker on this grid "
       "(docs/design.md, \"Cycles of the ATS and the OC\"). Default file: 1 s (estimate, CBTC "
       "ATS cycles of about 1 s)",
       Core::ats},
  };
  return spec;
}

const std::vector<ParamSpec<ServiceParams>> &service_spec() {
  static const std::vector<ParamSpec<P>> spec{
      {"day_start_s", &P::day_start_s, "s of day", time_of_day, required, none,
       "the time of day at the run's t = 0 (06:00 = 21600); the plan's times are of the day"},
      {"kc_window_s", &P::kc_window_s, "s", positive, required, none,
       "Kc from the service run counts the units that passed the reference point in the last "
       "this many seconds (docs/equations.md, \"How Kc, Kp and Kq are computed\")"},
      {"seated_pax", &P::seated_pax, "passengers", count_bounds, required, none,
       "seats per vehicle"},
      {"standing_pax", &P::standing_pax, "passengers", count_bounds, required, none,
       "standing load limit per vehicle; (seated + standing) x `mass_per_passenger_kg` is at most "
       "every scenario vehicle's `max_payload_kg` (checked when a scenario is loaded)"},
      {"doors_per_vehicle", &P::doors_per_vehicle, "-", door_bounds, required, none,
       "doors on the platform side of one vehicle"},
      {"door_flow_pax_per_s", &P::door_flow_pax_per_s, "passengers/s", positive, required, none,
       "passengers boarding or alighting through one door per second"},
      {"door_overhead_s", &P::door_overhead_s, "s", non_negative, required, none,
       "doors opening and closing, added to the time the passengers take"},
      {"mass_per_passenger_kg", &P::mass_per_passenger_kg, "kg", positive, required, none,
       "design mass of one passenger: a vehicle's load is its passengers x this"},
  };
  return spec;
}

const std::vector<ParamSpec<ServiceDirection>> &service_direction_spec() {
  static const std::vector<ParamSpec<D>> spec{
      {"first_departure_s", &D::first_departure_s, "s of day", time_of_day, required, none,
       "first departure from the direction's first station, inside the bands"},
      {"last_departure_s", &D::last_departure_s, "s of day", time_of_day, required,
       at_least("first_departure_s"), "last departure, inside the bands"},
      {"fleet_at_start", &D::fleet_at_start, "vehicles", count_bounds, required, none,
       "vehicles put in service in the direction at the start"},
  };
  return spec;
}

const std::vector<ParamSpec<ServiceBandDirection>> &service_band_spec() {
  static const std::vector<ParamSpec<B>> spec{
      {"headway_s", &B::headway_s, "s", positive, required, none,
       "target headway between units in the band"},
      {"dwell_min_s", &B::dwell_min_s, "s", non_negative, required, none,
       "shortest dwell at a station: a unit that is early is held up to its headway, within the "
       "bounds"},
      {"dwell_max_s", &B::dwell_max_s, "s", positive, required, at_least("dwell_min_s"),
       "longest dwell: boarding stops when the doors cannot move more passengers in it"},
  };
  return spec;
}

const std::vector<ParamSpec<StationWeights>> &station_weights_spec() {
  static const std::vector<ParamSpec<W>> spec{
      {"arrival_weight", &W::arrival_weight, "-", non_negative, required, none,
       "the platform's share of its direction's arrivals, relative to the other stations of "
       "the direction (their sum > 0)"},
      {"alighting_weight", &W::alighting_weight, "-", non_negative, required, none,
       "the station as a destination: of those on board, the share w / (w + the weights of the "
       "stations still ahead) alights; all alight at the last station of the direction"},
  };
  return spec;
}

// The scenario's V2V channel (bare numbers: a scenario's settings, not sourced data).
const std::vector<ParamSpec<V2VChannelParams>> &v2v_channel_spec() {
  static const std::vector<ParamSpec<V2VChannelParams>> spec{
      {"seed", &V2VChannelParams::seed, "-", Bounds{0.0, 2147483647.0, false, false}, required,
       none,
       "seed of the loss draws: the same seed loses the same samples run after run, each link "
       "its own (vobc/core v2v_channel.hpp)",
       Core::none, false},
  };
  return spec;
}

const std::vector<ParamSpec<V2VLinkParams>> &v2v_link_spec() {
  static const std::vector<ParamSpec<V2VLinkParams>> spec{
      {"loss_probability", &V2VLinkParams::loss_probability, "-", unit_interval, optional, none,
       "probability that a V2V sample is lost on the link, drawn for each sample alone "
       "(default 0; a link override: the block's)",
       Core::none, false},
      {"delay_s", &V2VLinkParams::delay_s, "s", Bounds{0.0, 10.0, false, false}, optional, none,
       "transport delay of the link: a whole number of period_s (not rounded; the receiver sees "
       "the sample of step k - 1 - delay_s / period_s at step k; default 0; a link override: "
       "the block's)",
       Core::none, false},
  };
  return spec;
}

namespace {

template <typename Params>
void check_against(const std::vector<ParamSpec<Params>> &spec, const Params &p,
                   const std::string &what, unsigned core) {
  const std::string file = p.source_file.empty() ? what + " parameters" : p.source_file;
  for (const auto &row : spec) {
    if ((row.checked_by & core) == 0U) {
      continue;
    }
    const std::optional<double> value = detail::spec_value(spec, p, row.key);
    if (!value) {
      continue; // an optional parameter left out
    }
    const std::string field = std::string(row.key) + (row.source_required ? ".value" : "");
    if (!inside(*value, row.bounds)) {
      throw ConfigError(file, field, describe(row.bounds) + ", got " + number_text(*value));
    }
    if (const std::string problem = detail::relation_problem(spec, p, row, *value);
        !problem.empty()) {
      throw ConfigError(file, field, problem);
    }
  }
}

// The rule column: the bounds, the relation, whole numbers, optional.
template <typename Params> std::string rule_text(const ParamSpec<Params> &row) {
  std::string rule = describe(row.bounds);
  const std::string must = "must be ";
  if (rule.rfind(must, 0) == 0) {
    rule = rule.substr(must.size());
  }
  if (rule.rfind("in ", 0) == 0) {
    rule = rule.substr(3);
  }
  if (std::holds_alternative<int Params::*>(row.member)) {
    rule = "integer " + rule;
  }
  if (row.relation.kind != Relation::Kind::none) {
    rule += std::string(", ") + (row.relation.kind == Relation::Kind::at_least ? ">= " : "<= ") +
            "`" + row.relation.other_key + "`";
  }
  if (!row.required) {
    rule = "*optional*, " + rule;
  }
  return rule;
}

// The cores that check a parameter again at start-up, for the doc ("VOBC, plant").
std::string checked_by_text(unsigned cores) {
  std::string out;
  for (const auto &[bit, name] : {std::pair{Core::vobc, "VOBC"}, std::pair{Core::plant, "plant"},
                                  std::pair{Core::ats, "ATS"}}) {
    if ((cores & bit) != 0U) {
      out += (out.empty() ? "" : ", ") + std::string(name);
    }
  }
  return out.empty() ? "-" : out;
}

template <typename Params> std::string table(const std::vector<ParamSpec<Params>> &spec) {
  std::string out = "| parameter | unit | rule | meaning | checked again by |\n"
                    "|---|---|---|---|---|\n";
  for (const auto &row : spec) {
    out += std::string("| `") + row.key + "` | " + row.unit + " | " + rule_text(row) + " | " +
           row.description + " | " + checked_by_text(row.checked_by) + " |\n";
  }
  return out;
}

} // namespace

void check_params(const VehicleParams &params, unsigned core) {
  check_against(vehicle_spec(), params, "vehicle", core);
}
void check_params(const ControllerParams &params, unsigned core) {
  check_against(controller_spec(), params, "controller", core);
}
void check_params(const SupervisionParams &params, unsigned core) {
  check_against(supervision_spec(), params, "supervision", core);
}

void check_follower_law(const ControllerParams &params) {
  if (params.follower_law != FollowerLaw::ploeg_cacc) {
    return;
  }
  const std::string file =
      params.source_file.empty() ? "controller parameters" : params.source_file;
  for (const auto &[key, value] : {std::pair{"cacc_kp_per_s2", params.cacc_kp_per_s2},
                                   std::pair{"cacc_kd_per_s", params.cacc_kd_per_s},
                                   std::pair{"cacc_actuator_lag_s", params.cacc_actuator_lag_s}}) {
    if (!value) {
      throw ConfigError(file, key, "required with follower_law ploeg_cacc");
    }
  }
  if (!(params.time_gap_s > 0.0)) {
    throw ConfigError(file, "time_gap_s.value",
                      "must be > 0 with follower_law ploeg_cacc (its h divides the controller's "
                      "dynamics), got " +
                          number_text(params.time_gap_s));
  }
  const double least_kd = *params.cacc_kp_per_s2 * *params.cacc_actuator_lag_s;
  if (!(*params.cacc_kd_per_s > least_kd)) {
    throw ConfigError(file, "cacc_kd_per_s.value",
                      "must be > cacc_kp_per_s2 x cacc_actuator_lag_s = " + number_text(least_kd) +
                          " (Ploeg et al. 2011: the follower's own loop is stable only then), "
                          "got " +
                          number_text(*params.cacc_kd_per_s));
  }
}

std::string markdown_table(const std::vector<ParamSpec<VehicleParams>> &spec) {
  return table(spec);
}
std::string markdown_table(const std::vector<ParamSpec<ControllerParams>> &spec) {
  return table(spec);
}
std::string markdown_table(const std::vector<ParamSpec<SupervisionParams>> &spec) {
  return table(spec);
}
std::string markdown_table(const std::vector<ParamSpec<MultibodyParams>> &spec) {
  return table(spec);
}
std::string markdown_table(const std::vector<ParamSpec<ServiceParams>> &spec) {
  return table(spec);
}
std::string markdown_table(const std::vector<ParamSpec<ServiceDirection>> &spec) {
  return table(spec);
}
std::string markdown_table(const std::vector<ParamSpec<ServiceBandDirection>> &spec) {
  return table(spec);
}
std::string markdown_table(const std::vector<ParamSpec<StationWeights>> &spec) {
  return table(spec);
}

std::string markdown_table(const std::vector<ParamSpec<V2VChannelParams>> &spec) {
  return table(spec);
}
std::string markdown_table(const std::vector<ParamSpec<V2VLinkParams>> &spec) {
  return table(spec);
}

std::string with_generated_tables(const std::string &text) {
  const std::string begin = "<!-- generated from the parameter spec: ";
  const std::string end = "<!-- end of generated table -->";
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t start = text.find(begin, at);
    if (start == std::string::npos) {
      return out + text.substr(at);
    }
    const std::size_t name_end = text.find(" -->\n", start);
    const std::size_t stop = text.find(end, start);
    if (name_end == std::string::npos || stop == std::string::npos || stop < name_end) {
      throw std::runtime_error("a generated section without its end: " + text.substr(start, 60));
    }
    const std::string name = text.substr(start + begin.size(), name_end - start - begin.size());
    std::string generated;
    if (name == "vehicle") {
      generated = markdown_table(vehicle_spec());
    } else if (name == "controller") {
      generated = markdown_table(controller_spec());
    } else if (name == "supervision") {
      generated = markdown_table(supervision_spec());
    } else if (name == "multibody") {
      generated = markdown_table(multibody_spec());
    } else if (name == "service") {
      generated = markdown_table(service_spec());
    } else if (name == "service_direction") {
      generated = markdown_table(service_direction_spec());
    } else if (name == "service_band") {
      generated = markdown_table(service_band_spec());
    } else if (name == "station_weights") {
      generated = markdown_table(station_weights_spec());
    } else if (name == "v2v_channel") {
      generated = markdown_table(v2v_channel_spec());
    } else if (name == "v2v_link") {
      generated = markdown_table(v2v_link_spec());
    } else {
      throw std::runtime_error("unknown parameter spec '" + name + "'");
    }
    out += text.substr(at, name_end + 5 - at) + generated;
    at = stop;
  }
}

} // namespace ifom::config
