// Per-vehicle indices computed only from the recorded series of a run and from the
// scenario (line, vehicle and controller parameters), never from controller
// internals. Each function is a plain computation on vectors, checkable by hand.
// Definitions and the jerk filter are written down in tools/report/README.md.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/constants.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/report/ride.hpp"
#include "ifom/report/time_series.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ifom::report {

// Standing still: below ifom::kStandstillSpeed_mps (ifom/common/constants.hpp).
// Comfort limit on |da/dt| (paper Eq. 12, "impact rate" of Chinese metro contracts) [m/s^3].
inline constexpr double kComfortJerkLimit_mps3 = 0.75;
// Width of the centred moving average applied to the acceleration before it is
// differentiated (README: "Jerk") [s].
inline constexpr double kDefaultJerkWindow_s = 0.1;
// Stopping accuracy asked of metro ATO in common practice; not given by the paper [m].
inline constexpr double kStoppingAccuracy_m = 0.5;

// The CSV columns the report reads (vehicles/<ID>.csv, header names).
namespace column {
inline constexpr const char *time = "time_s";
inline constexpr const char *position = "position_m";
inline constexpr const char *speed = "speed_mps";
inline constexpr const char *acceleration = "acceleration_mps2";
inline constexpr const char *emergency_brake = "emergency_brake";
inline constexpr const char *grade = "grade"; // under the vehicle, rise/run, + uphill
inline constexpr const char *battery_soc = "battery_soc";
inline constexpr const char *battery_energy = "battery_energy_J";
inline constexpr const char *regenerated_energy = "regenerated_energy_J";
inline constexpr const char *traction_energy = "traction_energy_J";
inline constexpr const char *lap = "lap"; // times the front passed a circuit's chainage 0
} // namespace column

// ------------------------------------------------------------------ building blocks

// The largest or smallest value of a series and the row it is first reached at.
struct Extreme {
  double value{};
  std::size_t index{};
};
Extreme max_of(const std::vector<double> &values); // throws std::invalid_argument if empty
Extreme min_of(const std::vector<double> &values); // throws std::invalid_argument if empty

// Departure: the first row with speed > threshold. Arrival: the first row after the
// departure from which the speed stays < threshold to the end of the record.
struct Travel {
  std::optional<std::size_t> departure_index;
  std::optional<std::size_t> arrival_index; // only with a departure
};
Travel find_travel(const std::vector<double> &speed_mps,
                   double threshold_mps = kStandstillSpeed_mps);

// Signed: positive beyond the stopping point (overrun), negative short of it [m].
double stopping_error_m(double front_position_m, double stopping_point_m);

// Permitted speed over the whole vehicle at each row, from the line alone:
// LineGeometry::speed_limit_over(x - length, x) with x the front position [m/s].
std::vector<double> permitted_speed_mps(const std::vector<double> &front_position_m,
                                        double vehicle_length_m, const LineGeometry &line);

// The smallest margin (permitted - speed) over the run; negative is overspeed.
struct SpeedMargin {
  double margin_mps{};
  std::size_t index{};
};
SpeedMargin smallest_speed_margin(const std::vector<double> &speed_mps,
                                  const std::vector<double> &permitted_mps);

// Centred moving average of width window_s: row i averages the rows j with
// |t_j - t_i| <= h_i, h_i = min(window_s / 2, t_i - t_0, t_last - t_i), so the
// window stays centred (and shrinks) at the ends and a linear series is unchanged.
std::vector<double> centred_moving_average(const std::vector<double> &time_s,
                                           const std::vector<double> &values, double window_s);

// Jerk on each interval between rows: (a_s[i+1] - a_s[i]) / (t[i+1] - t[i]) of the
// smoothed acceleration a_s, placed at the interval's mid time.
struct JerkSeries {
  std::vector<double> time_s;     // mid time of each interval [s]
  std::vector<double> interval_s; // t[i+1] - t[i] [s]
  std::vector<double> jerk_mps3;
};
JerkSeries jerk_series(const std::vector<double> &time_s,
                       const std::vector<double> &acceleration_mps2, double window_s);

struct JerkSummary {
  double max_abs_mps3{};      // max |da/dt| [m/s^3]
  double time_of_max_s{};     // mid time of the interval where it is reached [s]
  double integral_abs_mps2{}; // Eq. 12 as written: sum |da/dt| dt over the run [m/s^2]
};
// Zeros for an empty series. The integral of the piecewise-linear a_s(t) is exact:
// sum |a_s[i+1] - a_s[i]|, the total variation of the smoothed acceleration.
JerkSummary summarize_jerk(const JerkSeries &jerk);

// Applications of the emergency brake: rows where the flag turns on (from off, or on
// in the first row), and the time of the first.
struct EmergencyBrakes {
  int count{};
  std::optional<double> first_time_s;
};
EmergencyBrakes count_emergency_brakes(const std::vector<double> &time_s,
                                       const std::vector<double> &flag);

// Energy at the end of the record. The plant's energy columns are totals since the
// start of the run, so the last row's values are the run's totals.
struct EnergySummary {
  double battery_drawn_J{};                    // net drawn from the battery (< 0: net charged) [J]
  double regenerated_J{};                      // returned by the electric brake [J]
  double traction_J{};                         // mechanical at the wheel [J]
  double soc_start{};                          // first row [-]
  double soc_end{};                            // last row [-]
  double distance_m{};                         // last minus first front position [m]
  std::optional<double> battery_drawn_J_per_m; // none if the vehicle did not move [J/m]
};
EnergySummary summarize_energy(const TimeSeries &series);

// ------------------------------------------------------------------ one vehicle

struct VehicleMetrics {
  std::string vehicle_id;
  std::size_t rows{};
  double duration_s{}; // last minus first recorded time [s]

  std::optional<double> departure_time_s;
  std::optional<double> arrival_time_s;
  std::optional<double> travel_time_s;
  double final_position_m{};
  bool parked_at_start{false};     // its journey came from the ATS (parked at the start, or joined
                                   // to another formation): no stopping error judged
  std::string destination_station; // empty for a vehicle parked at the start
  double stopping_point_m{};       // where the front must stop (behind a formation's members) [m]
  double stop_offset_m{};          // behind the station's stopping point [m]
  std::optional<double> stopping_error_m; // only if the vehicle arrived

  double max_speed_mps{};
  double max_speed_time_s{};
  double max_speed_position_m{};
  double design_speed_mps{};

  double min_speed_margin_mps{}; // permitted - speed, smallest [m/s]
  double min_margin_time_s{};
  double min_margin_position_m{};
  double min_margin_speed_mps{};
  double min_margin_permitted_mps{};

  double max_acceleration_mps2{};
  double max_acceleration_time_s{};
  double max_deceleration_mps2{}; // as a positive number [m/s^2]
  double max_deceleration_time_s{};
  double comfort_acceleration_mps2{}; // a_tmax (Eq. 26) [m/s^2]
  double comfort_deceleration_mps2{}; // a_bmax (Eq. 26), positive [m/s^2]

  double jerk_window_s{};
  JerkSummary jerk;
  EmergencyBrakes emergency;
  EnergySummary energy;
  // From the multibody columns; none when the record has none (runs recorded before
  // the multibody model existed).
  std::optional<OverturningSummary> overturning;
  std::optional<RideComfort> ride;

  // For the pictures.
  std::vector<double> permitted_mps;
  JerkSeries jerk_curve;
};

// Throws InputError (naming the file and column) if a needed column is missing or
// not finite, if there are fewer than two rows or if time does not increase, and if
// the vehicle's destination station is not on the line.
// stop_offset_m: how far behind the destination's stopping point the vehicle's front
// must stop; for a formation follower the lengths of the members ahead plus d_stop for
// each of them (stop_offset_m in scenario_loader.hpp), 0 otherwise.
VehicleMetrics compute_vehicle_metrics(const TimeSeries &series,
                                       const config::ScenarioVehicle &vehicle,
                                       const config::ControllerParams &controller,
                                       const LineGeometry &line, double jerk_window_s,
                                       double stop_offset_m = 0.0);

} // namespace ifom::report
