#include "ifom/ats/ats_core.hpp"

#include "ifom/common/csv.hpp"
#include "ifom/common/line_pieces.hpp"
#include "ifom/common/param_spec.hpp"
#include "ifom/common/scenario_loader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace ifom::ats {
namespace {

const char *adjustment_name(Adjustment adjustment) {
  switch (adjustment) {
  case Adjustment::keep:
    return "keep";
  case Adjustment::add_vehicles:
    return "add";
  case Adjustment::withdraw_vehicles:
    return "withdraw";
  case Adjustment::hold:
    return "hold";
  }
  return "keep";
}

std::string optional_number(const std::optional<double> &value) {
  return value ? std::to_string(*value) : std::string();
}

std::uint32_t steps_of(double seconds, double period_s) {
  return static_cast<std::uint32_t>(std::llround(seconds / period_s));
}

// The plan's band at time of day t_s; before the first band the first, after the last
// the last.
const config::ServiceBand &band_of(const config::ServicePlan &plan, double t_s) {
  if (const config::ServiceBand *band = plan.band_at(t_s)) {
    return *band;
  }
  return t_s < plan.bands.front().start_s ? plan.bands.front() : plan.bands.back();
}

const config::Station &station_of(const config::Line &line, const std::string &station_id) {
  const auto it =
      std::find_if(line.stations.begin(), line.stations.end(),
                   [&](const config::Station &station) { return station.id == station_id; });
  if (it == line.stations.end()) {
    throw std::invalid_argument("unknown station '" + station_id + "'");
  }
  return *it;
}

} // namespace

void check_startup(const config::Scenario &scenario) {
  if (scenario.supervision) {
    config::check_params(*scenario.supervision, config::Core::ats);
  }
  if (scenario.service_plan && !scenario.supervision) {
    throw config::ConfigError(scenario.source_file, "service_plan",
                              "a service plan needs supervision parameters (supervision: the "
                              "ATS dispatches the service and its C_ref scales the arrivals)");
  }
  (void)scenario_day_forecasts(scenario.day_forecast_file, scenario.source_file,
                               forecast_limits(scenario));
}

AtsCore::AtsCore(const config::Scenario &scenario)
    : scenario_((check_startup(scenario), scenario)), period_s_(scenario.period_s),
      describer_(scenario.line), forecasts_(forecast_limits(scenario)),
      orders_(initial_orders(scenario)), service_(scenario),
      grid_steps_(scenario.interlocking_cycle_steps()),
      day_(scenario_day_forecasts(scenario.day_forecast_file, scenario.source_file,
                                  forecast_limits(scenario))) {
  if (!scenario.supervision) {
    return;
  }
  const config::SupervisionParams &params = *scenario.supervision;
  // With a service plan Kc is measured over kc_window_s: no adjustment before it has
  // seen the start's fleet or the last adjustment (DecisionParams::kc_settle_s).
  planner_ = std::make_unique<CapacityPlanner>(
      params, static_cast<int>(scenario.vehicles.size()),
      scenario.service_plan ? scenario.service_plan->params.kc_window_s : 0.0);
  regrouper_ = std::make_unique<Regrouper>(scenario, scenario.controller.stopping_deceleration_mps2,
                                           kLeaverStopMargin_m);
  command_lead_steps_ = steps_of(params.command_lead_s, period_s_);
  evaluation_steps_ = steps_of(params.evaluation_interval_s, period_s_);
  cycle_steps_ = scenario.ats_cycle_steps();
  if (!scenario.line.routes.empty()) {
    routes_ = std::make_unique<RoutePlanner>(scenario.line, params.route_request_distance_m,
                                             params.route_retry_s);
  }
  if (scenario.service_plan) {
    passengers_ = std::make_unique<PassengerModel>(*scenario.service_plan, scenario.line,
                                                   params.reference_capacity_pph);
    service_capacity_ = std::make_unique<ServiceCapacityMeter>(
        ServiceCapacityParams{scenario.service_plan->params.kc_window_s,
                              static_cast<double>(scenario.service_plan->params.capacity_pax()),
                              params.reference_capacity_pph});
    for (const config::Station &station : scenario.line.stations) { // in line order
      reference_station_.try_emplace(direction_of(station.id), station.id);
    }
    const std::map<Direction, FleetCount> start = fleet_in_service(scenario, orders_);
    for (const Direction direction : {Direction::up, Direction::down}) {
      at_start_[direction] = vehicles_for_kc(start, direction);
    }
  }
}

int AtsCore::vehicles_for_kc(const std::map<Direction, FleetCount> &fleet,
                             Direction direction) const {
  // On a circuit every vehicle in service passes both directions' reference points.
  return is_circuit(scenario_.line) ? fleet.at(Direction::up).vehicles_in_service +
                                          fleet.at(Direction::down).vehicles_in_service
                                    : fleet.at(direction).vehicles_in_service;
}

Direction AtsCore::direction_of(const std::string &station_id) const {
  return station_direction(scenario_.line, station_of(scenario_.line, station_id)) > 0
             ? Direction::up
             : Direction::down;
}

StopOutcome AtsCore::stop_unit(const std::string &station_id, double arrived_s,
                               const std::vector<std::string> &unit, AtsStepOutput &out) {
  const config::ServicePlan &plan = *scenario_.service_plan;
  const Direction direction = direction_of(station_id);
  const config::ServiceBand &band = band_of(plan, plan.params.day_start_s + arrived_s);
  const config::ServiceBandDirection &bounds = direction == Direction::up ? band.up : band.down;
  // A unit chosen to leave service leaves at a withdrawal platform with a stabling point
  // in reach: every passenger off, none on.
  std::string withdraw_to;
  if (withdrawing_.count(unit.front()) != 0 &&
      withdrawal_platform(scenario_.line, service_, station_id)) {
    VehicleView standing = views_.at(unit.front());
    standing.speed_mps = 0.0;
    if (const config::StablingPoint *point =
            regrouper_->reachable_stabling_point(standing, orders_, views_)) {
      withdraw_to = point->id;
      withdrawing_.erase(unit.front());
    }
  }
  const StopResult result =
      passengers_->stop(station_id, arrived_s, unit, bounds, !withdraw_to.empty());
  // Early against the plan's headway: the departure the passengers allow is before the
  // last unit's departure from this platform plus the headway.
  const auto last = last_departure_s_.find(station_id);
  const double early_s = last == last_departure_s_.end()
                             ? 0.0
                             : last->second + bounds.headway_s - (arrived_s + result.dwell_s);
  const double dwell_s = held_dwell_s(result.dwell_s, early_s, bounds);
  last_departure_s_[station_id] = arrived_s + dwell_s;
  const auto leader = std::find_if(orders_.begin(), orders_.end(), [&](const OperationOrder &o) {
    return o.vehicle_id == unit.front();
  });
  const std::string unit_id = leader != orders_.end() && !leader->formation_id.empty()
                                  ? leader->formation_id
                                  : unit.front();
  StopOutcome outcome{dwell_s, {}, withdraw_to};
  std::ostringstream text;
  text << unit_id << " at " << station_id
       << (withdraw_to.empty() ? "" : " (leaves service to " + withdraw_to + ")") << ": dwell "
       << dwell_s << " s (held " << dwell_s - result.dwell_s << " s)";
  for (const VehicleAtStop &v : result.vehicles) {
    outcome.load_kg[v.vehicle_id] = v.load_kg;
    out.stops.push_back({arrived_s, unit_id, station_id, direction, v, dwell_s,
                         dwell_s - result.dwell_s, early_s, passengers_->waiting(station_id),
                         result.left_behind});
    text << "; " << v.vehicle_id << " " << v.alighted << " off, " << v.boarded << " on, "
         << v.on_board << " on board (" << v.load_kg << " kg)";
  }
  text << "; " << result.left_behind << " left behind";
  out.notices.push_back({Notice::Kind::log, Notice::Severity::info, unit.front(), text.str()});
  return outcome;
}

void AtsCore::count_pass(const DescriberEvent &departure) {
  const Direction direction = direction_of(departure.station_id);
  if (reference_station_.at(direction) != departure.station_id) {
    return;
  }
  const auto order = std::find_if(orders_.begin(), orders_.end(), [&](const OperationOrder &o) {
    return o.vehicle_id == departure.vehicle_id;
  });
  if (order == orders_.end() || order->mode == Mode::inactive ||
      order->position_in_formation != 0) {
    return; // a formation passes once, with its leader
  }
  service_capacity_->record_pass(direction, time_s(departure.step), order->formation_size);
}

std::vector<std::string> AtsCore::platform_rows() const {
  std::vector<std::string> rows;
  if (!passengers_) {
    return rows;
  }
  for (const config::Station &station : scenario_.line.stations) {
    const PlatformRecord &r = passengers_->record(station.id);
    std::ostringstream row;
    row << station.id << ',' << direction_name(direction_of(station.id)) << ',' << r.arrived << ','
        << r.boarded << ',' << r.alighted << ',' << r.left_behind << ','
        << passengers_->waiting(station.id) << ',' << mean_wait_s(r.waits_s) << ','
        << percentile_95_wait_s(r.waits_s);
    rows.push_back(row.str());
  }
  return rows;
}

std::optional<std::uint32_t> AtsCore::route_answers_needed(std::uint32_t step) const {
  if (!routes_ || step % cycle_steps_ != 0 || step < grid_steps_) {
    return std::nullopt; // no OC output holds yet
  }
  // The OC's last cycle whose outputs hold by `step`: its step + one cycle <= step.
  const std::uint32_t before = step - grid_steps_;
  return before - before % grid_steps_;
}

AtsStepOutput AtsCore::step(std::uint32_t step, const std::vector<FleetVehicle> &states,
                            const std::vector<Forecast> &forecasts,
                            const std::vector<RouteAnswer> &answers) {
  AtsStepOutput out;
  pending_.insert(pending_.end(), forecasts.begin(), forecasts.end());
  if (step % cycle_steps_ == 0) {
    take_forecasts(step, out);
    if (planner_) {
      out.cycle_step = true;
      views_.clear();
      for (const FleetVehicle &state : states) {
        views_[state.id] = {state.front_m, state.speed_mps, state.length_m, state.track_id};
      }
      take_out_failed(step, states, out);
      if (step % evaluation_steps_ == 0) {
        judge_capacity(step, out);
      }
      std::vector<std::string> notes;
      StopHandler on_stop;
      if (passengers_) {
        const double now_s = time_s(step);
        if (step > 0) { // arrivals over the cycle up to now, at the Kp in force
          passengers_->arrive(now_s, static_cast<double>(cycle_steps_) * period_s_,
                              kp_in_force(day_, forecasts_, Direction::up, now_s),
                              kp_in_force(day_, forecasts_, Direction::down, now_s));
        }
        on_stop = [this, &out](const std::string &station_id, double arrived_s,
                               const std::vector<std::string> &unit) {
          return stop_unit(station_id, arrived_s, unit, out);
        };
      }
      const auto legs =
          service_.dispatch(step, step + command_lead_steps_, orders_, notes, on_stop);
      out.orders.insert(out.orders.end(), legs.begin(), legs.end());
      // Stabling points chosen at different stops: in the order the vehicles get there.
      const RegroupResult reordered =
          regrouper_->order_stabling(orders_, views_, step, step + command_lead_steps_);
      out.orders.insert(out.orders.end(), reordered.changed.begin(), reordered.changed.end());
      notes.insert(notes.end(), reordered.notes.begin(), reordered.notes.end());
      for (std::string &note : notes) {
        out.notices.push_back({Notice::Kind::log, Notice::Severity::info, "", std::move(note)});
      }
      if (routes_) {
        set_routes(step, states, answers, out);
      }
    }
  }
  describe(step, states, out);
  return out;
}

void AtsCore::take_out_failed(std::uint32_t step, const std::vector<FleetVehicle> &states,
                              AtsStepOutput &out) {
  for (const FleetVehicle &state : states) {
    if (!state.commands_lost) {
      continue;
    }
    FailureResult result =
        ifom::ats::take_out_failed(state.id, orders_, step, step + command_lead_steps_);
    out.orders.insert(out.orders.end(), result.changed.begin(), result.changed.end());
    for (std::string &note : result.notes) {
      out.notices.push_back(
          {Notice::Kind::log, Notice::Severity::warning, state.id, std::move(note)});
    }
  }
}

void AtsCore::take_forecasts(std::uint32_t step, AtsStepOutput &out) {
  const double now_s = time_s(step);
  for (const Forecast &sample : pending_) {
    const Arrival arrival = on_arrival(sample, now_s);
    const Forecast &forecast = arrival.forecast;
    std::ostringstream text;
    text << "forecast " << forecast.direction << " Kp " << forecast.kp << " from "
         << forecast.issuer << " (sequence " << forecast.sequence << ", valid "
         << forecast.valid_from_s << "-" << forecast.valid_until_s << " s)";
    const std::string problem = forecasts_.offer(forecast, now_s);
    Notice notice;
    if (problem.empty()) {
      text << " accepted";
      if (!arrival.clamped.empty()) {
        text << " (" << arrival.clamped << ")";
      }
    } else {
      text << " refused: " << problem << "; the last good one stays in force";
      notice.kind = Notice::Kind::forecast_rejected;
      notice.severity = Notice::Severity::warning;
    }
    notice.text = text.str();
    out.notices.push_back(std::move(notice));
  }
  pending_.clear();
}

void AtsCore::judge_capacity(std::uint32_t step, AtsStepOutput &out) {
  const std::map<Direction, FleetCount> fleet = fleet_in_service(scenario_, orders_);
  std::map<Direction, MeasuredKc> service_kc;
  if (service_capacity_) {
    const ServiceCapacityParams &p = service_capacity_->params();
    for (const Direction direction : {Direction::up, Direction::down}) {
      const double kc = kc_from_start(service_capacity_->at(direction, time_s(step)).kc,
                                      time_s(step), at_start_.at(direction), p);
      service_kc[direction] = {kc, per_vehicle_kc(kc, vehicles_for_kc(fleet, direction), p)};
    }
  }
  const auto judgment = planner_->update(time_s(step), forecasts_, fleet, &day_,
                                         service_capacity_ ? &service_kc : nullptr);
  out.capacity = judgment.capacity;
  const std::uint32_t effective_step = step + command_lead_steps_;
  for (const DecisionRecord &d : judgment.decisions) {
    DecisionRow row{d, {}, d.decision.reason};
    const bool adjustment = d.decision.adjustment == Adjustment::add_vehicles ||
                            d.decision.adjustment == Adjustment::withdraw_vehicles;
    if (adjustment && passengers_) {
      carry_out_in_service(d, step, effective_step, row, out);
    } else if (adjustment) {
      const RegroupResult r = regrouper_->regroup(d.decision.vehicle_change, orders_, views_, step,
                                                  effective_step, d.direction);
      out.orders.insert(out.orders.end(), r.changed.begin(), r.changed.end());
      row.carried_out = std::to_string(r.done);
      if (r.done == 0) {
        planner_->not_carried_out(d.direction);
      }
      for (const std::string &note : r.notes) {
        row.text += "; " + note;
      }
    }
    out.notices.push_back({Notice::Kind::mode_decision, Notice::Severity::info, "", row.text});
    out.decisions.push_back(std::move(row));
  }
  const RegroupResult parked = regrouper_->park(orders_, views_, step, effective_step);
  out.orders.insert(out.orders.end(), parked.changed.begin(), parked.changed.end());
  for (const std::string &note : parked.notes) {
    out.notices.push_back({Notice::Kind::log, Notice::Severity::info, "", note});
  }
}

void AtsCore::carry_out_in_service(const DecisionRecord &d, std::uint32_t step,
                                   std::uint32_t effective_step, DecisionRow &row,
                                   AtsStepOutput &out) {
  const int change = d.decision.vehicle_change;
  int done = 0;
  if (change > 0) {
    // In service until the plan's last departure, as the fleet at the start.
    const config::ServicePlan &plan = *scenario_.service_plan;
    const double until_s =
        std::max(plan.up.last_departure_s, plan.down.last_departure_s) - plan.params.day_start_s;
    for (const std::string &id :
         depot_vehicles_to_add(scenario_, orders_, views_, d.direction, change)) {
      OperationOrder &order =
          *std::find_if(orders_.begin(), orders_.end(),
                        [&](const OperationOrder &o) { return o.vehicle_id == id; });
      const config::Station *first = service_.station_ahead(views_.at(id).front_m);
      if (first == nullptr) {
        row.text += "; " + id + " has no station ahead: not added";
        continue;
      }
      order.mode = Mode::svom;
      order.destination_station = first->id;
      order.departure_time_s = time_s(effective_step);
      order.revision += 1;
      order.issued_step = step;
      order.effective_step = effective_step;
      service_.enter_service(id, until_s);
      out.orders.push_back(order);
      row.text += "; " + id + " enters service from the depot to " + first->id;
      ++done;
    }
    if (done < change) {
      row.text += "; " + std::to_string(change - done) +
                  " not added: no parked vehicle left in a depot (joining into formations "
                  "is not used in a service plan's day)";
    }
  } else {
    const std::vector<std::string> leaving =
        units_to_withdraw(scenario_, service_, orders_, views_, d.direction, -change, withdrawing_);
    for (const std::string &id : leaving) {
      withdrawing_.insert(id);
      row.text += "; " + id + " leaves service at its next withdrawal platform";
      --done;
    }
    if (done > change) {
      row.text += "; " + std::to_string(done - change) +
                  " not withdrawn: the last unit in service stays (or none runs that way)";
    }
  }
  row.carried_out = std::to_string(done);
  if (done == 0) {
    planner_->not_carried_out(d.direction);
  }
}

void AtsCore::set_routes(std::uint32_t step, const std::vector<FleetVehicle> &states,
                         const std::vector<RouteAnswer> &answers, AtsStepOutput &out) {
  for (const RouteAnswer &answer : answers) {
    // The OC's step, not the arrival: the retry times do not depend on the delivery.
    routes_->on_status(answer.route_id, answer.vehicle_id, answer.state, time_s(answer.step));
  }
  std::vector<PlannedVehicle> vehicles;
  for (const FleetVehicle &state : states) {
    const auto order = std::find_if(orders_.begin(), orders_.end(), [&](const OperationOrder &o) {
      return o.vehicle_id == state.id;
    });
    PlannedVehicle v;
    v.id = state.id;
    v.track_id = state.track_id;
    v.front_m = state.front_m;
    v.speed_mps = state.speed_mps;
    v.moving_on = order != orders_.end() && order->mode != Mode::inactive;
    if (v.moving_on) {
      const config::StablingPoint *point =
          scenario_.line.stabling_point(order->destination_station);
      v.destination_track = point != nullptr ? point->track_id : scenario_.line.main_track_id;
      v.destination_m = destination_stopping_point_m(scenario_.line, order->destination_station)
                            .value_or(scenario_.line.length_m);
    }
    vehicles.push_back(v);
  }
  out.route_requests = routes_->step(time_s(step), vehicles);
  for (const std::string &note : routes_->notes()) {
    out.notices.push_back({Notice::Kind::log, Notice::Severity::warning, "", note});
  }
}

void AtsCore::describe(std::uint32_t step, const std::vector<FleetVehicle> &states,
                       AtsStepOutput &out) {
  for (const FleetVehicle &state : states) {
    for (const auto &seen : describer_.update(state.id, step, state.front_m, state.speed_mps)) {
      std::ostringstream text;
      const bool arrival = seen.kind == DescriberEvent::Kind::arrival;
      if (arrival) {
        service_.on_arrival(seen.vehicle_id, seen.station_id, step);
      } else if (service_capacity_) {
        count_pass(seen);
      }
      text << seen.vehicle_id << (arrival ? " arrived at " : " departed from ") << seen.station_id;
      if (arrival) {
        text << " (front " << seen.stopping_error_m << " m from the stopping point)";
      }
      out.notices.push_back({arrival ? Notice::Kind::arrival : Notice::Kind::departure,
                             Notice::Severity::info, seen.vehicle_id, text.str()});
    }
  }
}

const char *mode_name(Mode mode) {
  switch (mode) {
  case Mode::ifom:
    return "ifom";
  case Mode::svom:
    return "svom";
  case Mode::inactive:
    return "inactive";
  }
  return "inactive";
}

std::string describe(const OperationOrder &order) {
  const std::string mode = order.mode == Mode::ifom
                               ? "IFOM in " + order.formation_id + " (place " +
                                     std::to_string(order.position_in_formation) + " of " +
                                     std::to_string(order.formation_size) + ")"
                           : order.mode == Mode::inactive ? "INACTIVE"
                                                          : "SVOM";
  return "operation command for " + order.vehicle_id + ": revision " +
         std::to_string(order.revision) + ", " + mode + " to " + order.destination_station +
         ", departure " + std::to_string(order.departure_time_s) + " s";
}

std::string capacity_row(const CapacityRecord &r) {
  std::ostringstream row;
  row << r.time_s << ',' << direction_name(r.direction) << ',' << optional_number(r.kp) << ','
      << r.kc << ',' << r.kq << ',' << r.fleet.vehicles_in_service << ',' << r.fleet.formations
      << ',' << r.capacity_pph << ',' << optional_number(r.demand_pph);
  return row.str();
}

std::string decision_row(const DecisionRow &d) {
  const DecisionRecord &r = d.record;
  std::ostringstream row;
  row << r.time_s << ',' << direction_name(r.direction) << ','
      << (r.has_forecast ? adjustment_name(r.decision.adjustment) : "no_forecast") << ','
      << r.decision.vehicle_change << ','
      << (r.has_forecast ? std::to_string(r.decision.kp) : std::string()) << ',' << r.decision.kc
      << ',' << d.carried_out << ',' << csv::quoted(d.text);
  return row.str();
}

std::string stop_row(const StopRow &r) {
  std::ostringstream row;
  row << r.time_s << ',' << r.vehicle.vehicle_id << ',' << r.unit_id << ',' << r.station_id << ','
      << direction_name(r.direction) << ',' << r.vehicle.alighted << ',' << r.vehicle.boarded << ','
      << r.vehicle.on_board << ',' << r.vehicle.load_kg << ',' << r.dwell_s << ',' << r.held_s
      << ',' << r.early_s << ',' << r.waiting_after << ',' << r.left_behind;
  return row.str();
}

std::string order_row(const OperationOrder &order, double period_s) {
  std::ostringstream row;
  row << static_cast<double>(order.effective_step) * period_s << ',' << order.vehicle_id << ','
      << order.revision << ',' << mode_name(order.mode) << ',' << order.formation_id << ','
      << static_cast<int>(order.position_in_formation) << ',' << order.vehicle_ahead_id << ','
      << order.destination_station;
  return row.str();
}

} // namespace ifom::ats
