#include "ifom/ats/capacity_planner.hpp"

#include "ifom/ats/forecast_schedule.hpp"
#include "ifom/ats/regrouping.hpp"
#include "ifom/ats/supervision.hpp"
#include "ifom/common/line_geometry.hpp"

#include <algorithm>
#include <array>
#include <set>

namespace ifom::ats {

DecisionParams decision_params(const config::SupervisionParams &params, int fleet_vehicles) {
  DecisionParams d;
  d.adjustment_coefficient = params.adjustment_coefficient;
  d.hold_s = params.hold_s;
  d.reference_capacity_pph = params.reference_capacity_pph;
  d.vehicle_capacity_pph = params.vehicle_capacity_pph();
  d.fleet_vehicles = fleet_vehicles;
  return d;
}

ForecastLimits forecast_limits(const config::Scenario &scenario) {
  ForecastLimits limits;
  limits.max_time_s = scenario.duration_s;
  if (scenario.supervision) {
    const DecisionParams d =
        decision_params(*scenario.supervision, static_cast<int>(scenario.vehicles.size()));
    limits.max_kp = std::min(kMaxForecastKp, kMaxDemandOverFleetCapacity *
                                                 capacity_coefficient(d.fleet_vehicles, d));
  }
  return limits;
}

std::map<Direction, FleetCount> fleet_in_service(const config::Scenario &scenario,
                                                 const std::vector<OperationOrder> &orders) {
  std::map<Direction, FleetCount> fleet{{Direction::up, {}}, {Direction::down, {}}};
  std::map<Direction, std::set<std::string>> formations;
  for (const OperationOrder &order : orders) {
    if (order.mode == Mode::inactive || order.park_when_stopped) {
      continue;
    }
    const Direction direction = journey_direction(scenario, order);
    ++fleet[direction].vehicles_in_service;
    if (order.mode == Mode::ifom) {
      formations[direction].insert(order.formation_id);
    }
  }
  for (const auto &[direction, ids] : formations) {
    fleet[direction].formations = static_cast<int>(ids.size());
  }
  return fleet;
}

namespace {
DecisionParams settled(DecisionParams params, double kc_settle_s) {
  params.kc_settle_s = kc_settle_s;
  return params;
}
} // namespace

CapacityPlanner::CapacityPlanner(const config::SupervisionParams &params, int fleet_vehicles,
                                 double kc_settle_s)
    : params_(params),
      decision_params_(settled(decision_params(params, fleet_vehicles), kc_settle_s)),
      decider_(decision_params_) {}

CapacityPlanner::Judgment
CapacityPlanner::update(double now_s, const ForecastBook &forecasts,
                        const std::map<Direction, FleetCount> &fleet, const ForecastBook *day,
                        const std::map<Direction, MeasuredKc> *service_kc) {
  constexpr std::array<Direction, 2> directions{Direction::up, Direction::down};
  const DecisionParams &dp = decision_params_;
  Judgment judgment;
  for (const Direction direction : directions) {
    const auto found = fleet.find(direction);
    const FleetCount count = found == fleet.end() ? FleetCount{} : found->second;
    const ForecastBook none;
    const std::optional<double> kp = kp_in_force(day ? *day : none, forecasts, direction, now_s);
    std::optional<double> measured_kc;
    std::optional<double> per_vehicle_kc;
    if (service_kc != nullptr && service_kc->count(direction) != 0) {
      measured_kc = service_kc->at(direction).kc;
      per_vehicle_kc = service_kc->at(direction).per_vehicle;
    }
    Outcome &seen = seen_[direction];

    CapacityRecord record;
    record.direction = direction;
    record.time_s = now_s;
    record.kc = measured_kc.value_or(capacity_coefficient(count.vehicles_in_service, dp));
    record.kq = dp.adjustment_coefficient;
    record.fleet = count;
    record.capacity_pph = record.kc * dp.reference_capacity_pph;
    if (!kp) {
      judgment.capacity.push_back(record);
      if (seen != Outcome::no_forecast) {
        seen = Outcome::no_forecast;
        DecisionRecord d{direction, now_s, {}, false};
        d.decision.kc = record.kc;
        d.decision.reason = std::string(direction_name(direction)) +
                            ": no forecast in force, capacity kept (Kc " +
                            std::to_string(record.kc) + ")";
        judgment.decisions.push_back(d);
      }
      continue;
    }
    record.kp = kp;
    record.demand_pph = *kp * dp.reference_capacity_pph;
    judgment.capacity.push_back(record);

    const ModeDecision decision = decider_.decide(direction, *kp, count.vehicles_in_service, now_s,
                                                  measured_kc, per_vehicle_kc);
    const Outcome outcome = decision.adjustment == Adjustment::add_vehicles ? Outcome::add
                            : decision.adjustment == Adjustment::withdraw_vehicles
                                ? Outcome::withdraw
                            : decision.adjustment == Adjustment::hold ? Outcome::hold
                                                                      : Outcome::keep;
    const bool adjustment = outcome == Outcome::add || outcome == Outcome::withdraw;
    if (adjustment || outcome != seen) {
      judgment.decisions.push_back({direction, now_s, decision, true});
    }
    seen = outcome;
  }
  return judgment;
}

} // namespace ifom::ats
