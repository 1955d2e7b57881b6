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
// |Kp - Kc| within Kq. Against chattering, a direction is not adjusted again within
// hold_s of its last adjustment: the decision is then "hold" with that reason.
#pragma once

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
};
// Throws std::invalid_argument naming the parameter if one is out of range or not finite.
void validate(const DecisionParams &params);

// Kc of `vehicles_in_service` vehicles [-].
double capacity_coefficient(int vehicles_in_service, const DecisionParams &params);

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
  ModeDecision decide(Direction direction, double kp, int vehicles_in_service, double now_s);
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

// Why the forecast on its own is invalid (direction, Kp, times); empty if it is not.
std::string forecast_problem(const Forecast &forecast);

// Checks forecasts in arrival order and keeps, per direction, the good ones; a bad
// forecast is refused with its reason and leaves the good ones in force. A forecast may
// arrive before it is valid (a schedule replayed ahead of the run's time): it comes
// into force at its valid_from_s.
class ForecastBook {
public:
  // Empty when accepted; otherwise why it is refused.
  std::string offer(const Forecast &forecast);
  // The forecast in force for the direction at now_s: of the accepted ones whose
  // validity covers now_s, the last accepted; none if no validity covers now_s.
  std::optional<Forecast> in_force(Direction direction, double now_s) const;

private:
  std::map<Direction, std::vector<Forecast>> accepted_; // in order of acceptance
};

} // namespace ifom::ats
