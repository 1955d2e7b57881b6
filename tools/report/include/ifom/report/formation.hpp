// The formation evaluation indices of the paper's Section 3 (Eq. 2-10, 25) for every
// adjacent pair of a formation, computed only from the recorded series of the run
// (vehicles/<ID>.csv) and the scenario's parameters, never from the controllers'
// internals. Formulas, readings of the paper and sign conventions: docs/evaluation.md.
//
// Pair (i, j): i is the front vehicle, j the one right behind it. Positions are the
// recorded front chainages x; the gap is D_v = x_i - L_i - x_j.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/safe_distance.hpp"
#include "ifom/report/metrics.hpp"
#include "ifom/report/time_series.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ifom::report {

// The leader's recorded acceleration beyond +/- this marks its starting or braking
// phase (docs/evaluation.md, "Phases") [m/s^2].
inline constexpr double kPhaseAcceleration_mps2 = 0.05;
// Eq. 25 counts a pair as converged while |spacing error| and |v_i - v_j| stay within
// these [m], [m/s].
inline constexpr double kConvergenceSpacingTolerance_m = 0.5;
inline constexpr double kConvergenceSpeedTolerance_mps = 0.1;
// Rows of two vehicles' records belong to the same instant if their times differ by
// less than this [s].
inline constexpr double kAlignmentTolerance_s = 1e-6;

// ------------------------------------------------------------------ phases

// The formation's phase at one instant, from its leader (front vehicle): starting if
// the leader's acceleration a > +kPhaseAcceleration_mps2, braking if a < -it, else
// standstill if its speed v < kStandstillSpeed_mps, else cruising.
enum class Phase { standstill, starting, cruising, braking };
const char *phase_name(Phase phase);
Phase classify_phase(double leader_speed_mps, double leader_acceleration_mps2);
std::vector<Phase> leader_phases(const std::vector<double> &speed_mps,
                                 const std::vector<double> &acceleration_mps2);

// The row where the final braking phase begins: the first row of the last run of
// braking rows, if no starting row follows it; phases.size() if there is none (the
// record ends before the final braking).
std::size_t final_braking_start(const std::vector<Phase> &phases);

// ------------------------------------------------------------------ Eq. 2-6

// Eq. 2: K_vij = v_j - v_i, rear minus front; positive: the rear vehicle closes in.
std::vector<double> speed_difference_mps(const std::vector<double> &front_speed_mps,
                                         const std::vector<double> &rear_speed_mps);

struct SpeedDifferenceLimits {
  double positive_mps{}; // Eq. 3: K_vijmax+ < L_safe / t_free [m/s]
  double negative_mps{}; // Eq. 5-6: K_vijmax- > -v_max / (n - 1) [m/s]
};
// t_free is the rear vehicle's emergency brake idle time. Throws std::invalid_argument
// if t_free <= 0 or n < 2.
SpeedDifferenceLimits speed_difference_limits(double safety_margin_m, double rear_idle_time_s,
                                              double max_speed_mps, int max_formation_size);

// ------------------------------------------------------------------ Eq. 9-10

// Eq. 8-9 and the gap: the shared formulas of ifom/common/safe_distance.hpp.
using formation::BrakingState;
using formation::emergency_stopping_distance_m;
using formation::gap_m;
using formation::ground_acceleration_mps2;
using formation::minimum_safe_distance_m;

// ------------------------------------------------------------------ Eq. 24-25

// Eq. 24: d_ij = d_stop + v_j t_s (ifom/common/safe_distance.hpp).
using formation::desired_gap_m;

// Eq. 25: the first row k in [begin, end) from which every row up to end - 1 has
// |spacing error| <= spacing_tolerance_m and |speed difference| <= speed_tolerance_mps;
// none if there is no such row (or begin >= end).
std::optional<std::size_t> convergence_index(const std::vector<double> &spacing_error_m,
                                             const std::vector<double> &speed_difference_mps,
                                             std::size_t begin, std::size_t end,
                                             double spacing_tolerance_m,
                                             double speed_tolerance_mps);

// String stability: max|e| of a pair over max|e| of the pair in front of it; < 1 the
// spacing errors shrink towards the rear, > 1 they grow. None if the front pair's is 0.
std::optional<double> error_ratio(double front_pair_max_abs_error_m,
                                  double rear_pair_max_abs_error_m);

// ------------------------------------------------------------------ alignment

// The rows of several records that hold the same instants: for each row of the first
// record whose time every other record also holds (within tolerance_s), the row index
// in each record. out[v][k] is record v's row for common instant k. Times increase.
std::vector<std::vector<std::size_t>>
align_rows(const std::vector<const std::vector<double> *> &times_s,
           double tolerance_s = kAlignmentTolerance_s);

// ------------------------------------------------------------------ a formation

struct FormationMember {
  const config::ScenarioVehicle *vehicle{};
  const TimeSeries *series{};
};

// An extreme of a pair's series with where it happens.
struct PairExtreme {
  double value{};
  double time_s{};
  double rear_position_m{}; // front chainage of the rear vehicle there [m]
  Phase phase{Phase::standstill};
};

struct PairMetrics {
  std::string front_id;
  std::string rear_id;
  std::size_t front_number{}; // 1-based place in the formation (1 = leader)
  std::size_t rear_number{};

  // Eq. 2-6
  SpeedDifferenceLimits limits;
  PairExtreme speed_difference_max; // K_vijmax+ (the largest K, whatever its sign)
  PairExtreme speed_difference_min; // K_vijmax- (the smallest K)

  // Eq. 9-10
  PairExtreme smallest_margin; // min (D_v - D_vmin)
  double gap_at_smallest_margin_m{};
  double minimum_safe_at_smallest_margin_m{};
  PairExtreme gap_max; // D_v max
  PairExtreme gap_min; // D_v min; <= 0 is a collision

  // Eq. 25 and string stability
  std::optional<double> convergence_time_s;            // absolute time t_k [s]
  std::optional<double> convergence_after_departure_s; // t_k - leader departure [s]
  PairExtreme max_abs_spacing_error;                   // max |e_ij| from the leader's departure
  std::optional<double> error_ratio_to_front_pair;     // none for the first pair

  // For the pictures, one value per common row.
  std::vector<double> time_s;
  std::vector<double> speed_difference_mps;
  std::vector<double> gap_m;
  std::vector<double> minimum_safe_gap_m;
  std::vector<double> desired_gap_m;
  std::vector<double> spacing_error_m;
};

struct FormationMetrics {
  std::vector<std::string> order; // front to back
  double max_speed_mps{};         // v_max of Eq. 5: max design speed over the members
  int max_formation_size{};       // n
  double safety_margin_m{};       // L_safe
  double standstill_distance_m{}; // d_stop
  double time_gap_s{};            // t_s
  double gravity_mps2{};
  std::size_t common_rows{};     // instants held by every member's record
  std::size_t rows_not_common{}; // rows of the members' records left out, in total
  double first_time_s{};
  double last_time_s{};
  std::optional<double> leader_departure_s;
  std::optional<double> braking_start_s; // start of the final braking phase
  std::vector<PairMetrics> pairs;
};

// Throws InputError (naming the file) if a member's record lacks a needed column
// (time_s, position_m, speed_mps, acceleration_mps2, grade) or holds a value that is
// not finite, if the records share fewer than two instants, if Eq. 9 is undefined
// (a_e + a_ground <= 0 somewhere), and (naming the parameter file) if t_free <= 0 or
// n < 2. Throws std::invalid_argument for fewer than two members.
FormationMetrics compute_formation_metrics(const std::vector<FormationMember> &members,
                                           const config::ControllerParams &controller,
                                           const config::Environment &environment);

} // namespace ifom::report
