// The ATS's mode decision of the seed paper's Section 2 (Eq. 1, Fig. 2), per direction
// of the line, and the validation of the passenger-flow forecasts it is fed. Pure core
// (no DDS).
//
// Coefficients (Eq. 1 says only that Kc and Kp are proportional to capacity and to
// passenger flow): with C_ref the one-way capacity [passengers/h] that a coefficient of
// 1 stands for,
//   Kc = (sum over the vehicles in service in the direction of their capacity per hour)
//        / C_ref,  a vehicle's capacity per hour = its passenger capacity x its trips
//        per hour;
//   Kp = the forecast one-way passenger flow for the next 15 minutes / C_ref, as the
//        operator's forecast gives it.
// Judgment (Fig. 2): adjust when |Kp - Kc| > Kq (strictly; at |Kp - Kc| = Kq the
// capacity is kept). Kp > Kc + Kq: capacity short, add vehicles (into formations, out of
// the depot or turnback); Kp < Kc - Kq: capacity in excess, withdraw vehicles (split
// formations, park). The change is the smallest number of vehicles that brings
// |Kp - Kc| within Kq; when one vehicle's share of Kc is wider than 2 Kq and that
// number would overshoot, the number that moves Kc nearest Kp, and none (keep) if no
// change brings Kc strictly nearer Kp (vehicles_towards_kp); bounded by the fleet: at most the
// scenario's number of vehicles is added (the regrouper adds those it finds), at most those in
// service are withdrawn (the bound is applied in floating point, before the count becomes an
// integer, so no Kp can overflow it). Against chattering, a direction is not adjusted again within
// hold_s of its last adjustment: the decision is then "hold" with that reason.
#pragma once

#include "ifom/common/config.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ifom::ats {

enum class Direction { up, down };
const char *direction_name(Direction direction);
// "up" / "down"; none for anything else.
std::optional<Direction> parse_direction(const std::string &text);

struct DecisionParams {
  double adjustment_coefficient{}; // Kq, > 0 [-]
  double hold_s{};                 // minimum time between adjustments, >= 0 [s]
  double reference_capacity_pph{}; // C_ref, > 0 [passengers/h]
  double vehicle_capacity_pph{};   // one vehicle's capacity per hour, > 0 [passengers/h]
  int fleet_vehicles{};            // vehicles of the scenario, in service or not, >= 1 [-]
  // With Kc from the service run: the time the measured Kc takes to see a change of the
  // fleet (the plan's kc_window_s). No adjustment within it of the direction's last
  // adjustment (the hold is the longer of hold_s and this); 0: hold_s alone, >= 0 [s].
  double kc_settle_s{};
};
// Throws std::invalid_argument naming the parameter if one is out of range or not finite.
void validate(const DecisionParams &params);

// Kc of `vehicles_in_service` vehicles [-].
double capacity_coefficient(int vehicles_in_service, const DecisionParams &params);

// The number of vehicles to add or withdraw for a gap |Kp - Kc| > Kq [-], given
// within_kq >= 1, the smallest count whose change brings the gap within Kq
// (ceil((gap - Kq) / per_vehicle_kc)). When one vehicle's share per_vehicle_kc is at
// most 2 Kq that count lands within Kq and is returned. When it is wider, that count
// may overshoot Kp by more than Kq (the fleet would then swing between two sizes, one
// adjustment undoing the other): of within_kq and within_kq - 1 the one whose residual
// |gap - k per_vehicle_kc| is smaller (a tie: the smaller count), and only if that
// residual is strictly smaller than the gap, i.e. |Kp - Kc_after| < |Kp - Kc_before|;
// else 0 (keep). After such a change the residual is at most per_vehicle_kc / 2, so the
// next judgment with the same Kp keeps (no swing).
int vehicles_towards_kp(double gap, double kq, double per_vehicle_kc, int within_kq);

enum class Adjustment { keep, add_vehicles, withdraw_vehicles, hold };

struct ModeDecision {
  Adjustment adjustment{Adjustment::keep};
  int vehicle_change{}; // + add, - withdraw, 0 keep or hold [-]
  double kp{};          // [-]
  double kc{};          // [-]
  std::string reason;   // what was decided and why, for the operator's event
};

// Decides for one direction at `now_s` (simulated time).
class ModeDecider {
public:
  explicit ModeDecider(const DecisionParams &params); // validates
  // kc: the Kc to judge with (the service actually run, service_capacity.hpp); none:
  // capacity_coefficient of the vehicles in service. per_vehicle_kc: one vehicle's share
  // of that Kc, the number of vehicles to add or withdraw is counted in it (with kc:
  // per_vehicle_kc of service_capacity.hpp); none: one vehicle's share of
  // capacity_coefficient (vehicle_capacity_pph / C_ref).
  ModeDecision decide(Direction direction, double kp, int vehicles_in_service, double now_s,
                      std::optional<double> kc = std::nullopt,
                      std::optional<double> per_vehicle_kc = std::nullopt);
  // The last adjustment of the direction could not be carried out (no vehicle to add or
  // withdraw): it does not start the hold time.
  void not_carried_out(Direction direction);

private:
  DecisionParams params_;
  std::map<Direction, double> last_adjustment_s_;
};

// A passenger-flow forecast as the ATS receives it (mirrors ifom::msg::PassengerFlowForecast).
struct Forecast {
  std::string direction;    // "up" or "down"
  std::uint32_t sequence{}; // issuer's sequence number, increasing per direction [-]
  double kp{};              // >= 0, finite [-]
  double issued_time_s{};   // [s]
  double valid_from_s{};    // >= issued_time_s [s]
  double valid_until_s{};   // > valid_from_s [s]
  std::string issuer;
};

// Plausibility bounds of a forecast from outside (the operator tool, or any DDS writer
// of ifom/ats/forecast); the table of docs/configuration.md, "Outside inputs", gives them
// with what happens to a value outside. The defaults are the absolute bounds the
// operator tool checks without knowing the run; the ATS tightens them to its scenario
// (forecast_limits, capacity_planner.hpp).
//
// Kp is a one-way flow over C_ref, the reference capacity of a direction (a few
// vehicles' worth in data/supervision/ats_default.yaml). Even heavy metro lines carry
// well under 100,000 passengers/h per direction, Kp 100 at C_ref 1000: a larger Kp is
// beyond any line and is an input error (a flow in passengers/h given as Kp, 1e308), not
// a demand.
inline constexpr double kMaxForecastKp = 100.0;
// A forecast covers the next 15 minutes (the paper's Section 2); one valid for longer
// than the longest run, one operating day, cannot be meant [s].
inline constexpr double kMaxForecastValidity_s = config::kMaxDuration_s;

struct ForecastLimits {
  double max_kp{kMaxForecastKp};                 // [-]
  double max_time_s{config::kMaxDuration_s};     // latest issue and valid_from time [s]
  double max_validity_s{kMaxForecastValidity_s}; // longest valid_until_s - valid_from_s [s]
};

// Why the forecast on its own is invalid (direction, Kp, times, each against `limits`);
// empty if it is not. An issue time < 0 stands for "now" (the ATS stamps it on
// arrival, ats/README.md): then only the validity's length is checked.
std::string forecast_problem(const Forecast &forecast, const ForecastLimits &limits = {});

// What the ATS does with a forecast arriving at simulated time now_s, before it is
// checked: one issued "now" (issue time < 0) is stamped with now_s and valid for its
// validity's length from now_s; one valid from a time already past, with its validity
// not yet over, is clamped to start at now_s (its end kept) and `clamped` says so. A
// validity already over at now_s is left alone: ForecastBook::offer refuses it.
struct Arrival {
  Forecast forecast;
  std::string clamped; // empty: not clamped
};
Arrival on_arrival(const Forecast &sample, double now_s);

// Checks forecasts in arrival order and keeps, per direction, the good ones; a bad
// forecast is refused with its reason and leaves the good ones in force. A forecast may
// arrive before it is valid (a schedule replayed ahead of the run's time): it comes
// into force at its valid_from_s.
class ForecastBook {
public:
  explicit ForecastBook(const ForecastLimits &limits = {}) : limits_(limits) {}
  // Empty when accepted; otherwise why it is refused (forecast_problem against the
  // book's limits; a validity over at now_s; the order of sequences and issue times).
  // The forecast has been through on_arrival.
  std::string offer(const Forecast &forecast, double now_s);
  // The forecast in force for the direction at now_s: of the accepted ones whose
  // validity covers now_s, the last accepted; none if no validity covers now_s.
  std::optional<Forecast> in_force(Direction direction, double now_s) const;

private:
  ForecastLimits limits_;
  std::map<Direction, std::vector<Forecast>> accepted_; // in order of acceptance
};

} // namespace ifom::ats
