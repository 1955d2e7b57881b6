#include "ifom/ats/mode_decision.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ifom::ats {

namespace {

void require(bool condition, const std::string &what) {
  if (!condition) {
    throw std::invalid_argument("ATS decision parameters: " + what);
  }
}

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string coefficients_text(double kp, double kc, double kq) {
  std::ostringstream out;
  out << "Kp " << kp << ", Kc " << kc << ", |Kp - Kc| " << std::abs(kp - kc) << ", Kq " << kq;
  return out.str();
}

} // namespace

const char *direction_name(Direction direction) {
  return direction == Direction::up ? "up" : "down";
}

std::optional<Direction> parse_direction(const std::string &text) {
  if (text == "up") {
    return Direction::up;
  }
  if (text == "down") {
    return Direction::down;
  }
  return std::nullopt;
}

void validate(const DecisionParams &params) {
  require(std::isfinite(params.adjustment_coefficient) && params.adjustment_coefficient > 0.0,
          "adjustment_coefficient (Kq) must be finite and > 0");
  require(std::isfinite(params.hold_s) && params.hold_s >= 0.0, "hold_s must be finite and >= 0");
  require(std::isfinite(params.reference_capacity_pph) && params.reference_capacity_pph > 0.0,
          "reference_capacity_pph must be finite and > 0");
  require(std::isfinite(params.vehicle_capacity_pph) && params.vehicle_capacity_pph > 0.0,
          "vehicle_capacity_pph must be finite and > 0");
  require(params.fleet_vehicles >= 1, "fleet_vehicles must be >= 1");
  require(std::isfinite(params.kc_settle_s) && params.kc_settle_s >= 0.0,
          "kc_settle_s must be finite and >= 0");
}

double capacity_coefficient(int vehicles_in_service, const DecisionParams &params) {
  return static_cast<double>(vehicles_in_service) * params.vehicle_capacity_pph /
         params.reference_capacity_pph;
}

int vehicles_towards_kp(double gap, double kq, double per_vehicle_kc, int within_kq) {
  const auto residual = [&](int k) { return std::abs(gap - k * per_vehicle_kc); };
  if (within_kq < 1 || residual(within_kq) <= kq) {
    return within_kq;
  }
  // Overshoot beyond Kq: the step is wider than 2 Kq. One vehicle fewer, unless
  // within_kq lands strictly nearer Kp; none if no change lands strictly nearer than now.
  const int k = residual(within_kq) < residual(within_kq - 1) ? within_kq : within_kq - 1;
  return residual(k) < gap ? k : 0;
}

ModeDecider::ModeDecider(const DecisionParams &params) : params_(params) {
  validate(params);
}

ModeDecision ModeDecider::decide(Direction direction, double kp, int vehicles_in_service,
                                 double now_s, std::optional<double> kc,
                                 std::optional<double> per_vehicle_kc) {
  // A count outside [0, fleet] (a bad fleet view) is taken as the nearest bound.
  const int in_service = std::clamp(vehicles_in_service, 0, params_.fleet_vehicles);
  ModeDecision d;
  d.kp = kp;
  d.kc = kc.value_or(capacity_coefficient(in_service, params_));
  const double kq = params_.adjustment_coefficient;
  const std::string numbers = coefficients_text(kp, d.kc, kq);
  if (!(std::abs(kp - d.kc) > kq)) {
    d.reason = std::string(direction_name(direction)) + ": capacity matches the forecast (" +
               numbers + "): keep";
    return d;
  }
  // Held within hold_s (with kc_settle_s, the longer of both) of the last adjustment.
  const auto last = last_adjustment_s_.find(direction);
  const double hold_s = std::max(params_.hold_s, params_.kc_settle_s);
  if (last != last_adjustment_s_.end() && now_s - last->second < hold_s) {
    d.adjustment = Adjustment::hold;
    std::ostringstream out;
    out << direction_name(direction) << ": " << numbers
        << " calls for an adjustment, held: the last one was " << now_s - last->second
        << " s ago (hold " << hold_s << " s"
        << (params_.kc_settle_s > params_.hold_s ? ", the measured Kc's window" : "") << ")";
    d.reason = out.str();
    return d;
  }
  // The smallest change k with |Kp - (Kc + k dK)| <= Kq, dK = one vehicle's share.
  const double per_vehicle =
      per_vehicle_kc.value_or(params_.vehicle_capacity_pph / params_.reference_capacity_pph);
  const bool short_of_capacity = kp > d.kc;
  const double excess = std::abs(kp - d.kc) - kq;
  const double wanted = std::ceil(excess / per_vehicle - 1e-12); // may be +inf
  // Bounded while still a double, so that no Kp can overflow the integer: at most the
  // whole fleet is added (the regrouper adds those it finds), at most those in service
  // are withdrawn.
  const int available = short_of_capacity ? params_.fleet_vehicles : in_service;
  const bool bounded = wanted > static_cast<double>(available);
  const int k =
      bounded ? available
              : vehicles_towards_kp(std::abs(kp - d.kc), kq, per_vehicle, static_cast<int>(wanted));
  if (k == 0 && !bounded) {
    std::ostringstream out;
    out << direction_name(direction) << ": " << numbers << " > Kq, but one vehicle's Kc "
        << per_vehicle << " would overshoot Kp by more than the gap: keep";
    d.reason = out.str();
    return d;
  }
  d.vehicle_change = short_of_capacity ? k : -k;
  d.adjustment = d.vehicle_change > 0   ? Adjustment::add_vehicles
                 : d.vehicle_change < 0 ? Adjustment::withdraw_vehicles
                                        : Adjustment::keep;
  std::ostringstream out;
  out << direction_name(direction) << ": " << numbers << " > Kq: capacity "
      << (short_of_capacity ? "short" : "in excess") << ", "
      << (short_of_capacity ? "add " : "withdraw ") << std::abs(d.vehicle_change) << " vehicle(s)";
  if (per_vehicle_kc) {
    out << " of Kc " << per_vehicle << " each";
  }
  if (bounded) {
    out << " (at most " << (short_of_capacity ? "the fleet of " : "those in service, ") << available
        << "; Eq. 1 asks for more)";
  }
  d.reason = out.str();
  if (d.adjustment != Adjustment::keep) {
    last_adjustment_s_[direction] = now_s;
  }
  return d;
}

std::string forecast_problem(const Forecast &forecast, const ForecastLimits &limits) {
  if (!parse_direction(forecast.direction)) {
    return "unknown direction '" + forecast.direction + "' (up or down)";
  }
  if (!std::isfinite(forecast.kp)) {
    return "kp is not a finite number";
  }
  if (forecast.kp < 0.0) {
    return "kp must be >= 0";
  }
  if (forecast.kp > limits.max_kp) {
    return "kp " + number_text(forecast.kp) + " is above the bound " + number_text(limits.max_kp) +
           " (at most 100, and at most ten times what the whole fleet carries): an input error, "
           "not a demand";
  }
  if (!std::isfinite(forecast.issued_time_s) || !std::isfinite(forecast.valid_from_s) ||
      !std::isfinite(forecast.valid_until_s)) {
    return "issue and validity times must be finite";
  }
  const bool now = forecast.issued_time_s < 0.0; // stamped by the ATS on arrival
  if (!now && forecast.issued_time_s > limits.max_time_s) {
    return "issued_time_s " + number_text(forecast.issued_time_s) + " s is after " +
           number_text(limits.max_time_s) + " s, the end of the run";
  }
  if (!now && forecast.valid_from_s < forecast.issued_time_s) {
    return "valid_from_s is before issued_time_s";
  }
  if (!now && forecast.valid_from_s > limits.max_time_s) {
    return "valid_from_s " + number_text(forecast.valid_from_s) + " s is after " +
           number_text(limits.max_time_s) + " s, the end of the run";
  }
  const double validity_s = forecast.valid_until_s - forecast.valid_from_s;
  if (!(validity_s > 0.0)) {
    return "valid_until_s must be after valid_from_s";
  }
  if (validity_s > limits.max_validity_s) {
    return "validity " + number_text(validity_s) + " s is longer than " +
           number_text(limits.max_validity_s) + " s, the longest run";
  }
  return {};
}

Arrival on_arrival(const Forecast &sample, double now_s) {
  Arrival arrival{sample, {}};
  Forecast &f = arrival.forecast;
  if (f.issued_time_s < 0.0) {
    const double validity_s = f.valid_until_s - f.valid_from_s;
    f.issued_time_s = now_s;
    f.valid_from_s = now_s;
    f.valid_until_s = now_s + validity_s;
  } else if (f.valid_from_s < now_s && now_s < f.valid_until_s) {
    arrival.clamped = "valid from " + number_text(f.valid_from_s) + " s, already past at " +
                      number_text(now_s) + " s: clamped to start now";
    f.valid_from_s = now_s;
  }
  return arrival;
}

std::string ForecastBook::offer(const Forecast &forecast, double now_s) {
  if (std::string problem = forecast_problem(forecast, limits_); !problem.empty()) {
    return problem;
  }
  if (!(forecast.valid_until_s > now_s)) {
    return "valid until " + number_text(forecast.valid_until_s) + " s, already over at " +
           number_text(now_s) + " s";
  }
  const Direction direction = *parse_direction(forecast.direction);
  std::vector<Forecast> &accepted = accepted_[direction];
  if (!accepted.empty()) {
    const Forecast &last = accepted.back();
    if (forecast.sequence <= last.sequence) {
      return "sequence " + std::to_string(forecast.sequence) + " is not after the last accepted " +
             std::to_string(last.sequence);
    }
    if (forecast.issued_time_s < last.issued_time_s) {
      return "issued before the last accepted forecast";
    }
  }
  accepted.push_back(forecast);
  return {};
}

std::optional<Forecast> ForecastBook::in_force(Direction direction, double now_s) const {
  const auto found = accepted_.find(direction);
  if (found == accepted_.end()) {
    return std::nullopt;
  }
  for (auto it = found->second.rbegin(); it != found->second.rend(); ++it) {
    if (now_s >= it->valid_from_s && now_s < it->valid_until_s) {
      return *it;
    }
  }
  return std::nullopt;
}

void ModeDecider::not_carried_out(Direction direction) {
  last_adjustment_s_.erase(direction);
}

} // namespace ifom::ats
