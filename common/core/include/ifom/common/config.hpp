// Configuration of a run: scenario, line, vehicle parameters, controller parameters.
// Plain values, loaded and validated once at start-up (scenario_loader.hpp); cores
// take these structs and never read files. Units are in every name.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ifom::config {

// ------------------------------------------------------------------ line

struct Station {
  std::string id;             // e.g. "A"
  std::string name;           // e.g. "Airport"
  double stopping_point_m{};  // chainage where the vehicle's front stops [m]
  double platform_length_m{}; // [m]
  double dwell_s{};           // scheduled dwell [s]
};

// A horizontal curve. Curvature ramps linearly from 0 to 1/radius over transition_m
// at both ends (clothoid transitions), inside [start_m, end_m].
struct Curve {
  double start_m{};
  double end_m{};
  double radius_m{};           // > 0 [m]
  double superelevation_rad{}; // full superelevation angle in the body of the curve [rad]
  double transition_m{};       // length of each transition [m], 2*transition_m <= length
  int direction{1};            // +1 curves to the left, -1 to the right [-]
};

// A stretch of constant gradient. Where the grade changes (between two gradients, or
// a gradient and level track) a vertical curve joins them: see Line and
// LineGeometry::conditions_at.
struct Gradient {
  double start_m{};
  double end_m{};
  double slope{}; // rise/run [-], positive uphill in the running direction
};

struct Tunnel {
  std::string id;
  double start_m{};
  double end_m{};
};

struct SpeedLimit {
  double start_m{};
  double end_m{};
  double limit_mps{}; // [m/s]
};

// A switch on the main track that connects a side track (depot or turnback).
struct Switch {
  std::string id;
  double position_m{};       // chainage of the switch on the main track [m]
  double length_m{};         // length the switch occupies [m]
  std::string reverse_track; // track id reached in the reverse position
  bool initially_reverse{false};
  double throw_time_s{}; // time to move from one position to the other [s] (lines with routes)
};

enum class TrackKind { main, depot, turnback };

struct Track {
  std::string id;
  TrackKind kind{TrackKind::main};
  double length_m{};
  std::string via_switch; // side tracks: the (first) switch that connects them; empty for main
  // The track's chainage runs [start_m, end_m()]; 0 for the main track. A depot track
  // beside the main track uses the main track's chainage alongside it [m].
  double start_m{};

  double end_m() const { return start_m + length_m; } // [m]
};

// A place on a side track where a vehicle parks, its front at stopping_point_m on
// track_id (line file: stabling_points). Not a station: no journey stops there.
struct StablingPoint {
  std::string id;
  std::string track_id;
  double stopping_point_m{}; // on track_id's chainage [m]
};

// A piece of the main track's circuit p of a two-track line (layout: two_track,
// docs/configuration.md): "UP" (+1, UP track chainage x = p - start_m), "LOOP-D" (0,
// the turning loop beyond D), "DOWN" (-1, x = end_m - p), "LOOP-A" (0, beyond A).
struct TrackPiece {
  std::string id;
  double start_m{}; // main track chainage p [m]
  double end_m{};   // [m]
  int direction{};  // +1 up, -1 down, 0 a turning loop [-]
};

// A section for occupancy detection (axle-counter or track-circuit block).
struct Section {
  std::string id;
  std::string track_id;
  double start_m{};
  double end_m{};
};

// A switch a route needs, in the position it needs (oc/README.md).
struct RouteSwitch {
  std::string switch_id;
  bool reverse{false};
};

// A route the OC sets and locks for one vehicle (oc/README.md, docs/configuration.md):
// from entry_m on from_track over its switches to exit_m on to_track. A route between
// two tracks changes track at its junction: chainage leave_m on from_track continues as
// join_m on to_track (for a route on one track leave_m == join_m == entry_m).
struct Route {
  std::string id;
  std::string from_track;
  std::string to_track;
  std::vector<RouteSwitch> switches; // at least one
  std::vector<std::string> sections; // section ids the route covers
  double entry_m{};                  // from_track: where the route begins (its first switch) [m]
  double leave_m{};                  // from_track: where a vehicle's front leaves it [m]
  double join_m{};                   // to_track: where the front arrives [m]
  double exit_m{};                   // to_track: a rear at or beyond it has passed [m]
};

// Whether two routes move one switch (the routes of one switch area).
bool share_a_switch(const Route &a, const Route &b);

// The interlocking cycle of a line file without interlocking_cycle_s [s]: computer-based
// interlockings run a fixed input-process-output cycle of about 100-200 ms (issue 11);
// the slower end (docs/configuration.md).
inline constexpr double kDefaultInterlockingCycle_s = 0.2;

// The running surface of the beam top under the two running-wheel lines: ISO 8608
// roughness of each line and the coherence between them (the `running_surface` block
// of the line file; docs/equations.md, "Running surface"). The defaults are the
// reference line's (data/lines/reference_line.yaml), for hand-built lines in tests.
enum class SurfaceCoherence {
  isotropic,   // isotropic surface (Dodds and Robson 1973), w = 2: x K1(x), x = 2 pi n b
  one_profile, // coherence 1: one profile under both lines
  independent, // coherence 0: independent profiles
};

struct RunningSurfaceParams {
  double psd_at_n0_m3{16e-6};        // G_d(n0) at n0 = 0.1 cycle/m [m^3], > 0
  double n_min_cpm{0.011};           // lower band edge [cycle/m], > 0
  double n_max_cpm{2.83};            // upper band edge [cycle/m], > n_min
  std::size_t harmonics{512};        // cosines over the band per line [-], >= 1
  double wheel_line_spacing_m{0.46}; // lateral distance b of the two lines [m], >= 0
  SurfaceCoherence coherence{SurfaceCoherence::isotropic};
};

struct Line {
  std::string id;
  std::string name;
  std::string source_file;
  std::string main_track_id;
  double length_m{};               // main track length [m]
  double line_speed_limit_mps{};   // applies where no speed_limits entry does [m/s]
  std::vector<Station> stations;   // sorted by stopping_point_m
  std::vector<Curve> curves;       // sorted, non-overlapping
  std::vector<Gradient> gradients; // sorted, non-overlapping; level where none
  // Radius of the vertical curves (parabolic) at every change of grade: the grade
  // varies linearly over vertical_curve_radius_m * |slope change| centred on the
  // change point [m]. > 0 in every line file (the loader checks it); 0 in a hand-built
  // Line means no vertical curves (grade steps at the change points).
  double vertical_curve_radius_m{};
  std::vector<Tunnel> tunnels;
  std::vector<SpeedLimit> speed_limits; // sorted, non-overlapping
  std::vector<Switch> switches;
  std::vector<Track> tracks;                             // includes the main track
  const Track *track(const std::string &track_id) const; // null when there is none
  std::vector<Section> sections;
  std::vector<Route> routes; // empty: no interlocking (the switches never move)
  // A movement authority ends this far before a danger point (a switch not set and
  // locked for the vehicle, the end of a track) [m]; lines with routes.
  double authority_margin_m{};
  // The OC's interlocking cycle: it runs every interlocking_cycle_s on the step grid and
  // what it decides holds from its next cycle on (docs/design.md, "Time") [s]; a whole
  // multiple of the scenario's period_s (the scenario loader checks it).
  double interlocking_cycle_s{kDefaultInterlockingCycle_s};
  std::vector<StablingPoint> stabling_points; // file order
  // The stabling point `id`; null when the line has none of that id.
  const StablingPoint *stabling_point(const std::string &id) const;
  // Whether a stabling point lies on track `track_id`.
  bool has_stabling_points(const std::string &track_id) const;
  // Two-track lines (layout: two_track): UP, LOOP-D, DOWN, LOOP-A in order, covering
  // [0, length_m] of the main track; empty for a line without the layout key.
  std::vector<TrackPiece> pieces;
  RunningSurfaceParams running_surface; // the beam top under both wheel lines
};

// ------------------------------------------------------------------ vehicles

// The multibody vertical/lateral model of one vehicle type (Section 5.1, Eq. 27-28;
// the `multibody` block of the vehicle file). Heights are above the beam's running
// surface (top), positive up; lateral distances are half spacings from the beam's
// centreline. Stiffness and damping are per element.
struct MultibodyParams {
  double bogie_mass_kg{};                        // one bogie (the load is in the car body) [kg]
  double body_roll_gyration_radius_m{};          // I_body,x = m_body r^2 [m]
  double body_pitch_gyration_radius_m{};         // I_body,y = m_body r^2 [m]
  double bogie_roll_gyration_radius_m{};         // [m]
  double bogie_pitch_gyration_radius_m{};        // [m]
  double bogie_half_spacing_m{};                 // body centre to each bogie centre [m]
  double bogie_cg_height_m{};                    // bogie centre of gravity [m]
  double l_bz_m{};                               // bogie CG up to the secondary suspension [m]
  double l_fz_m{};                               // secondary suspension up to the body CG [m]
  double air_spring_half_spacing_m{};            // lateral, 2 air springs per bogie [m]
  double secondary_vertical_stiffness_N_per_m{}; // k_az, per air spring [N/m]
  double secondary_vertical_damping_Ns_per_m{};  // c_az, per air spring [N s/m]
  double secondary_lateral_stiffness_N_per_m{};  // k_ay, per air spring [N/m]
  double secondary_lateral_damping_Ns_per_m{};   // c_ay, per air spring [N s/m]
  double running_tyre_half_spacing_m{};          // lateral, left/right tyre of an axle [m]
  double running_tyre_stiffness_N_per_m{};       // vertical, per tyre [N/m]
  double running_tyre_damping_Ns_per_m{};        // vertical, per tyre [N s/m]
  double beam_half_width_m{};                    // guide/stabilizing wheels' contact [m]
  int guide_wheels_per_bogie_side{};             // per bogie and side; Eq. 13's n_s / 4 [-]
  double guide_wheel_height_m{};                 // contact height, < 0 (beam side) [m]
  double guide_wheel_stiffness_N_per_m{};        // radial, per wheel [N/m]
  double guide_wheel_damping_Ns_per_m{};         // radial, per wheel [N s/m]
  int stabilizing_wheels_per_bogie_side{};       // per bogie and side; Eq. 13's n_w / 4 [-]
  double stabilizing_wheel_height_m{};           // contact height, < guide wheel height [m]
  double stabilizing_wheel_stiffness_N_per_m{};  // radial, per wheel [N/m]
  double stabilizing_wheel_damping_Ns_per_m{};   // radial, per wheel [N s/m]
};

// Every vehicle has two bogies, each with a guide-wheel and a stabilizing-wheel row on
// either side of the beam (MultibodyParams counts the wheels per bogie side).
inline constexpr int kBogiesPerVehicle = 2;
inline constexpr int kSidesPerBogie = 2;

// Parameter set of one vehicle type. Every value is documented with its source in
// the data file it comes from (data/vehicles/*.yaml).
struct VehicleParams {
  std::string type_id;
  std::string source_file;
  double length_m{};
  double empty_mass_kg{};
  double max_payload_kg{};
  double rotating_mass_factor{}; // delta >= 1: effective mass = delta * M [-]
  double max_speed_mps{};        // design speed [m/s]
  double min_curve_radius_m{};   // tightest horizontal curve the vehicle may run [m]
  // resistance (Eq. 13-20)
  double rolling_coefficient{};         // f [-]
  double guide_wheel_preload_N{};       // F_spre, per guide wheel [N]
  double stabilizing_wheel_preload_N{}; // F_wpre, per stabilizing wheel [N]
  // (the number of guide and stabilizing wheels: multibody, per bogie side)
  double drag_coefficient{};                 // C_D [-]
  double frontal_area_m2{};                  // A [m^2]
  double cornering_stiffness_N_per_rad{};    // k_alpha, all running wheels [N/rad]
  double bogie_half_wheelbase_m{};           // alpha = half wheelbase / radius [m]
  double tunnel_resistance_N_per_kN_per_m{}; // 0.00013 in Eq. 20 [N/kN/m]
  // traction (force limit, then power limit)
  double max_traction_force_N{};
  double max_traction_power_W{};
  // brakes
  double service_brake_deceleration_mps2{};   // rate the service brake asks for [m/s^2]
  double emergency_brake_deceleration_mps2{}; // rate the emergency brake asks for [m/s^2]
  // Force limits of the brake equipment (none: no limit); with the tyres' adhesion they
  // cap the rates above, so a heavier vehicle decelerates less (common/braking.hpp).
  std::optional<double> service_brake_max_force_N;   // [N]
  std::optional<double> emergency_brake_max_force_N; // [N]
  // Rubber tyre on the concrete beam, braking: the largest tangential force per normal
  // force, dry and wet (none: not limited) [-].
  std::optional<double> tyre_adhesion_dry;
  std::optional<double> tyre_adhesion_wet;
  double service_brake_idle_time_s{};   // delay from request to force [s]
  double emergency_brake_idle_time_s{}; // t_free [s]
  // The vehicle's own brake control: with no command from its VOBC for this long, it
  // applies the emergency brake (docs/design.md, "Faults") [s].
  double command_deadline_s{};
  double max_regenerative_power_W{}; // electric brake power limit [W]
  // power system
  double battery_capacity_J{};
  double battery_initial_soc{};     // [-] 0..1
  double battery_voltage_V{};       // nominal [V]
  double motor_efficiency{};        // motor and inverter [-] (0, 1]
  double transmission_efficiency{}; // gearbox [-] (0, 1]
  double auxiliary_power_W{};       // hotel load [W]
  // sensors
  double radar_range_m{};
  double radar_noise_m{};      // 1-sigma range noise [m]
  double odometry_noise_mps{}; // 1-sigma speed noise [m/s]
  // multibody vertical/lateral model (wheel loads, overturning coefficient)
  MultibodyParams multibody;
};

// ------------------------------------------------------------------ control

// The law a formation follower drives by (vobc/core, follower_law.hpp).
enum class FollowerLaw {
  ifom_apf,   // Eq. 23 with feed-forward, reference gap above Eq. 9, closing caps, jerk limit
  paper_apf,  // the paper's Eq. 23-24 alone, bounded by Eq. 26 only
  ploeg_cacc, // Ploeg et al. (2011): constant-time-gap CACC, PD on the spacing error + u_{i-1}
};

// VOBC parameters (data/controllers/*.yaml).
struct ControllerParams {
  std::string source_file;
  FollowerLaw follower_law{FollowerLaw::ifom_apf};
  double max_acceleration_mps2{};      // a_tmax, comfort limit (Eq. 26) [m/s^2]
  double max_deceleration_mps2{};      // a_bmax, comfort limit (Eq. 26), > 0 [m/s^2]
  double max_jerk_mps3{};              // comfort jerk limit (Eq. 12) [m/s^3]
  double speed_gain_per_s{};           // speed error to acceleration gain [1/s]
  double limit_margin_mps{};           // ATO target stays this far below a limit [m/s]
  double overspeed_eb_margin_mps{};    // emergency brake above limit + margin [m/s]
  double stopping_deceleration_mps2{}; // deceleration of the station braking curve [m/s^2]
  double stop_hold_speed_mps{};        // below this near the stopping point: hold brake [m/s]
  // formation follower (Eq. 23-24)
  double apf_k1_mps2{};                  // position gain [m/s^2]
  double apf_k2_mps2{};                  // speed gain [m/s^2]
  double apf_feedforward_gain{};         // share of the front's acceleration added to Eq. 23 [-]
  double safe_gap_margin_m{};            // the follower keeps its gap this far above Eq. 9 [m]
  double spacing_preview_s{};            // the follower looks this far ahead for the grades [s]
  double leader_max_acceleration_mps2{}; // a formation leader's comfort limits, at most
  double leader_max_deceleration_mps2{}; // the ones above: followers keep authority [m/s^2]
  double standstill_distance_m{};        // d_stop [m]
  double time_gap_s{};                   // t_s [s]
  double safety_margin_m{};              // L_safe [m]
  double v2v_timeout_s{};                // V2V older than this: brake [s]
  int max_formation_size{8};             // n, most vehicles in one formation (Eq. 4-6) [-]
  // joining and splitting (the follower's reference gap moves, docs/equations.md)
  double manoeuvre_speed_difference_mps{}; // largest closing / opening speed [m/s]
  double manoeuvre_acceleration_mps2{};    // largest relative acceleration [m/s^2]
  double manoeuvre_jerk_mps3{};            // largest rate of the relative acceleration [m/s^3]
  // ploeg_cacc (Ploeg et al. 2011; r = standstill_distance_m, h = time_gap_s): required
  // with that law, unused by the others
  std::optional<double> cacc_kp_per_s2;      // k_p, on the spacing error [1/s^2]
  std::optional<double> cacc_kd_per_s;       // k_d, on its rate [1/s]
  std::optional<double> cacc_actuator_lag_s; // tau of the design model, for k_d > k_p tau [s]
};

// ------------------------------------------------------------------ scenario

// A speed curve v(t): piecewise linear between samples, t from the vehicle's
// departure. Loaded from a CSV file with columns time_s,speed_mps.
struct SpeedCurve {
  std::string source_file;
  std::vector<double> time_s;
  std::vector<double> speed_mps;
};

// A speed curve's value at one instant.
struct SpeedCurvePoint {
  double speed_mps{};  // [m/s]
  double slope_mps2{}; // dv/dt of the curve there [m/s^2]
};

// v(t) and its slope, linear between samples; before the first sample its speed, from
// the last sample on the last speed, with slope 0; {0, 0} for an empty curve.
SpeedCurvePoint speed_curve_at(const SpeedCurve &curve, double time_s);

enum class DrivingProfile { speed_curve, ato };

struct ScenarioVehicle {
  std::string id; // e.g. "V1"
  VehicleParams params;
  // Its VOBC's parameters when the vehicle entry names a `controller:` file of its own;
  // none: the scenario's (Scenario::controller_of).
  std::optional<ControllerParams> controller;
  double load_kg{};                // passengers and luggage [kg]
  std::string start_station;       // station id where it stands at t = 0; empty with start_m
  std::string destination_station; // station id where its run ends
  double departure_time_s{};       // [s]
  DrivingProfile profile{DrivingProfile::ato};
  SpeedCurve speed_curve; // used when profile == speed_curve
  // derived: the front at the start station's stopping point (or at start_m on the main
  // track); a formation follower stands standstill_distance_m (d_stop) behind the rear of
  // the member ahead [m]
  double initial_position_m{};
  // A driver's emergency stop: the VOBC applies the emergency brake at this simulated
  // time (latched to standstill, as any emergency brake) [s]; none: never.
  std::optional<double> emergency_stop_at_s;
  // In service until this simulated time: the ATS dispatches it (a formation through its
  // leader) station by station, lap after lap, and after it to the next terminal
  // platform (ats/core service.hpp) [s]; none: one leg to destination_station.
  std::optional<double> service_until_s;
  // Parked (INACTIVE) at the start, front at initial_position_m (parked_at_m on the main
  // track, or parked_at a stabling point), no journey of its own until the ATS
  // dispatches it.
  bool parked{false};
  // The track the vehicle stands on at t = 0: the stabling point's track for parked_at,
  // the main track for every other vehicle.
  std::string initial_track_id;
};

// A formation (IFOM) set in the scenario: members front to back, members[0] the
// leader. Followers share the leader's start station, destination, departure time and
// profile (the loader fills them in).
struct Formation {
  std::string id;                   // e.g. "F1"
  std::vector<std::string> members; // vehicle ids, front to back, 2..max_formation_size
};

// The state of the beam's running surface: which tyre adhesion applies.
enum class SurfaceCondition { dry, wet };

struct Environment {
  double gravity_mps2{9.81};
  double air_density_kgpm3{1.225};
  double wind_speed_mps{0.0}; // head wind positive [m/s]
  SurfaceCondition surface{SurfaceCondition::dry};
};

// How the vehicle plants integrate (the scenario's optional integration:, for the
// convergence checks of docs/evaluation.md; the defaults are the plant's).
struct IntegrationSettings {
  // Multiplies the longitudinal model's CVODE tolerances (relative and absolute,
  // vehicle_plant/core cvode_integrator.hpp): 0.1 is ten times tighter [-].
  double longitudinal_tolerance_scale{1.0};
  // Longest substep of the multibody model's exact discretisation [s].
  double multibody_max_substep_s{0.002};
};

// ATS mode-decision parameters (data/supervision/*.yaml, ats/README.md).
struct SupervisionParams {
  std::string source_file;
  double adjustment_coefficient{}; // Kq of Eq. 1 [-]
  double hold_s{};                 // minimum time between adjustments of a direction [s]
  double evaluation_interval_s{};  // the ATS judges each direction this often [s]
  double command_lead_s{};         // an order takes effect this long after its judgment [s]
  double reference_capacity_pph{}; // C_ref: capacity a coefficient of 1 stands for [passengers/h]
  double vehicle_capacity_pax{};   // passengers one vehicle carries [-]
  double cycle_time_s{};           // one round trip of a vehicle [s]
  // Route setting (ats/README.md): a vehicle's route at a switch is asked for when its
  // front is this close to the switch [m]; a refused request is repeated after [s].
  double route_request_distance_m{};
  double route_retry_s{};
  // The ATS's cycle: route requests, route answers and the orders' marker on this grid
  // (docs/design.md, "Time") [s]; period_s <= ats_cycle_s, a whole multiple of period_s,
  // and evaluation_interval_s a whole multiple of it (the scenario loader checks both).
  double ats_cycle_s{};

  // One vehicle's capacity per hour and direction: vehicle_capacity_pax x 3600 /
  // cycle_time_s [passengers/h].
  double vehicle_capacity_pph() const;
};

// ------------------------------------------------------------------ service plan

// The passengers' side of the vehicles in service and the plan's own constants (the
// top-level parameters of a service plan file, data/service/*.yaml, docs/configuration.md).
struct ServiceParams {
  std::string source_file;
  double day_start_s{};           // time of day at the run's t = 0 [s of day]
  double kc_window_s{};           // Kc from the service run counts the units of this window [s]
  int seated_pax{};               // seats per vehicle [passengers]
  int standing_pax{};             // standing load limit per vehicle [passengers]
  int doors_per_vehicle{};        // doors on the platform side of one vehicle [-]
  double door_flow_pax_per_s{};   // passengers through one door per second [1/s]
  double door_overhead_s{};       // doors opening and closing, added to the flow time [s]
  double mass_per_passenger_kg{}; // design mass of one passenger [kg]

  int capacity_pax() const { return seated_pax + standing_pax; } // per vehicle [passengers]
};

// One direction's service over the morning: the first and last departures from its first
// station and the fleet put in service at the start.
struct ServiceDirection {
  double first_departure_s{}; // [s of day]
  double last_departure_s{};  // >= first_departure_s [s of day]
  int fleet_at_start{};       // vehicles in service in the direction at the start [-]
};

// One direction in one time band: the target headway and the dwell bounds.
struct ServiceBandDirection {
  double headway_s{};   // target headway between units [s]
  double dwell_min_s{}; // shortest dwell at a station (also the hold of an early unit) [s]
  double dwell_max_s{}; // longest dwell, >= dwell_min_s [s]
};

// A time band [start_s, end_s) of the plan.
struct ServiceBand {
  std::string id;
  double start_s{}; // [s of day]
  double end_s{};   // > start_s [s of day]
  ServiceBandDirection up;
  ServiceBandDirection down;
};

// Where passengers come from and go to: a station of the line (its expanded id on a
// two-track line, e.g. "B-up") with the weight of its platform in its direction's arrivals
// and in the destination split of those on board.
struct StationWeights {
  std::string station_id;
  double arrival_weight{};   // share of the direction's arrivals, relative [-]
  double alighting_weight{}; // attraction as a destination, relative [-]
};

// A service plan (data/service/*.yaml): bands contiguous and in order, directions up and
// down, station weights for every station named (scenario key service_plan).
struct ServicePlan {
  std::string source_file;
  std::string description;
  ServiceParams params;
  ServiceDirection up;
  ServiceDirection down;
  std::vector<ServiceBand> bands;       // contiguous, in time order
  std::vector<StationWeights> stations; // file order

  // The band at time of day t_s (start_s <= t_s < end_s; the last band also at its end);
  // nullptr outside the bands.
  const ServiceBand *band_at(double t_s) const;
};

// The longest run a scenario may ask for: one operating day of simulated time [s].
// Longer is an input error (a duration in milliseconds, a number of steps); at 100 steps
// per second it is 8.64e6 steps (docs/configuration.md, "Outside inputs").
inline constexpr double kMaxDuration_s = 86400.0;
// An upper bound of what a run records per vehicle and step: the vehicle CSV's 40
// columns (ifom/common/vehicle_records.hpp) of at most 24 characters each (the
// shortest round-trip form of a double) and their separators; the logs and the
// operation files are written per event or judgment, not per step [bytes].
inline constexpr double kRecordedBytesPerVehicleStep = 1024.0;
// An upper bound of what the wayside's two journals (oc/README.md, "Restart") take per
// vehicle and interlocking cycle: a VehicleState's CDR in each (about 250 bytes per
// journal, measured in scenarios/fault_wayside_crash.yaml) [bytes].
inline constexpr double kJournalBytesPerVehicleCycle = 512.0;

// A fault the scenario injects (key `faults`, docs/design.md "Faults"): the process
// itself fails at the start of step `step`, before it writes that step's outputs, so a
// fault run records the same bytes run after run.
enum class FaultKind {
  crash, // dies abruptly (SIGKILL): its parent sees it
  hang,  // stops itself (SIGSTOP), alive and silent: the launcher sees it stopped
  stall, // its node's thread blocks for good, its middleware goes on (a deadlock): the
         // launcher sees it not waiting while every other node waits for it
};
struct InjectedFault {
  double at_s{};        // simulated time [s]
  std::uint32_t step{}; // at_s / period_s [-]
  std::string process;  // participant name: vobc.<vehicle id> or plant.<vehicle id>
  FaultKind kind{FaultKind::crash};
};

// The V2V channel of the scenario (key v2v_channel, docs/configuration.md): what the
// radio does to the V2V samples on their way from a sender's VOBC to a receiver's
// (vobc/core v2v_channel.hpp). Read by the parameter spec (v2v_channel_spec,
// v2v_link_spec).
struct V2VLinkParams {
  double loss_probability{}; // share of the samples lost, each drawn alone [-]
  double delay_s{};          // transport delay, a whole number of periods [s]
};
struct V2VLinkOverride {
  std::string from; // sender's vehicle id
  std::string to;   // receiver's vehicle id
  V2VLinkParams params;
};
struct V2VChannelParams {
  int seed{};         // of the loss draws [-]
  V2VLinkParams link; // every link's, unless links names it
  std::vector<V2VLinkOverride> links;
  // The parameters of link from -> to: its override if any, else `link`.
  const V2VLinkParams &link_of(const std::string &from, const std::string &to) const;
};

struct Scenario {
  std::string name;
  std::string source_file;
  std::string description;
  double period_s{};   // control period [s]
  double duration_s{}; // run length [s]
  std::uint32_t seed{};
  Environment environment;
  IntegrationSettings integration;
  Line line;
  // The scenario's controller file: every vehicle's that names none of its own, and the
  // fleet-wide values (max_formation_size, the ATS's d_stop and t_s in its orders, the
  // report's L_safe and formation parameters).
  ControllerParams controller;
  std::optional<SupervisionParams> supervision; // none: the ATS makes no mode decisions
  std::optional<ServicePlan> service_plan;      // none: no plan (the scenario's own journeys)
  // The day's forecasts (scenario key day_forecast: a schedule file of 15-minute slots,
  // ats/core forecast_schedule.hpp), the path as found; empty: none.
  std::string day_forecast_file;
  std::vector<ScenarioVehicle> vehicles;
  std::vector<Formation> formations;           // empty: every vehicle runs alone (SVOM)
  std::vector<InjectedFault> faults;           // injected faults, in time order; empty: none
  std::optional<V2VChannelParams> v2v_channel; // none: a perfect V2V link

  std::uint32_t final_step() const;               // number of periods in the run
  std::uint32_t interlocking_cycle_steps() const; // line.interlocking_cycle_s [steps]
  std::uint32_t ats_cycle_steps() const; // supervision->ats_cycle_s [steps]; 0 without supervision
  // kRecordedBytesPerVehicleStep x vehicles x (final_step() + 1), plus the OC's journal:
  // kJournalBytesPerVehicleCycle x vehicles x its cycles [bytes].
  double recording_estimate_bytes() const;
  const ScenarioVehicle &vehicle(const std::string &id) const; // throws if unknown
  // The controller of a vehicle: its own, else the scenario's.
  const ControllerParams &controller_of(const ScenarioVehicle &vehicle) const;
  // The formation the vehicle belongs to; nullptr if it runs alone.
  const Formation *formation_of(const std::string &vehicle_id) const;
  // How far behind its leader's stopping point a formation member's front stands at
  // d_stop from the member ahead: the lengths of the members ahead plus, for each member
  // behind them down to this one, its controller's standstill_distance_m; 0 for a leader
  // or a vehicle alone [m].
  double stop_offset_m(const std::string &vehicle_id) const;
};

} // namespace ifom::config
