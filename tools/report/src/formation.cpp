#include "ifom/report/formation.hpp"

#include "ifom/common/braking.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ifom::report {

namespace {

void require_same_length(std::size_t a, std::size_t b, const char *what) {
  if (a != b) {
    throw std::invalid_argument(std::string(what) + " differ in length");
  }
}

// One member's columns at the formation's common instants.
struct AlignedRecord {
  std::vector<double> time_s;
  std::vector<double> position_m;
  std::vector<double> speed_mps;
  std::vector<double> acceleration_mps2;
  std::vector<double> grade;
};

std::vector<double> pick(const std::vector<double> &values, const std::vector<std::size_t> &rows) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const std::size_t r : rows) {
    out.push_back(values[r]);
  }
  return out;
}

PairExtreme extreme_at(double value, std::size_t k, const std::vector<double> &time_s,
                       const std::vector<double> &rear_position_m,
                       const std::vector<Phase> &phases) {
  return {value, time_s[k], rear_position_m[k], phases[k]};
}

} // namespace

// ------------------------------------------------------------------ phases

const char *phase_name(Phase phase) {
  switch (phase) {
  case Phase::starting:
    return "starting";
  case Phase::cruising:
    return "cruising";
  case Phase::braking:
    return "braking";
  case Phase::standstill:
    break;
  }
  return "standstill";
}

Phase classify_phase(double leader_speed_mps, double leader_acceleration_mps2) {
  if (leader_acceleration_mps2 > kPhaseAcceleration_mps2) {
    return Phase::starting;
  }
  if (leader_acceleration_mps2 < -kPhaseAcceleration_mps2) {
    return Phase::braking;
  }
  return leader_speed_mps < kStandstillSpeed_mps ? Phase::standstill : Phase::cruising;
}

std::vector<Phase> leader_phases(const std::vector<double> &speed_mps,
                                 const std::vector<double> &acceleration_mps2) {
  require_same_length(speed_mps.size(), acceleration_mps2.size(), "speed and acceleration");
  std::vector<Phase> out;
  out.reserve(speed_mps.size());
  for (std::size_t k = 0; k < speed_mps.size(); ++k) {
    out.push_back(classify_phase(speed_mps[k], acceleration_mps2[k]));
  }
  return out;
}

std::size_t final_braking_start(const std::vector<Phase> &phases) {
  std::size_t k = phases.size();
  while (k > 0 && phases[k - 1] != Phase::braking) {
    if (phases[k - 1] == Phase::starting) {
      return phases.size(); // accelerating again after the last braking
    }
    --k;
  }
  if (k == 0) {
    return phases.size(); // never braked
  }
  while (k > 0 && phases[k - 1] == Phase::braking) {
    --k;
  }
  return k;
}

// ------------------------------------------------------------------ Eq. 2-6

std::vector<double> speed_difference_mps(const std::vector<double> &front_speed_mps,
                                         const std::vector<double> &rear_speed_mps) {
  require_same_length(front_speed_mps.size(), rear_speed_mps.size(), "front and rear speeds");
  std::vector<double> out(front_speed_mps.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k] = rear_speed_mps[k] - front_speed_mps[k];
  }
  return out;
}

SpeedDifferenceLimits speed_difference_limits(double safety_margin_m, double rear_idle_time_s,
                                              double max_speed_mps, int max_formation_size) {
  if (!(rear_idle_time_s > 0.0)) {
    throw std::invalid_argument("the emergency brake idle time t_free must be > 0 s (Eq. 3)");
  }
  if (max_formation_size < 2) {
    throw std::invalid_argument("max_formation_size n must be >= 2 (Eq. 5)");
  }
  return {safety_margin_m / rear_idle_time_s,
          -max_speed_mps / static_cast<double>(max_formation_size - 1)};
}

// ------------------------------------------------------------------ Eq. 25

std::optional<std::size_t> convergence_index(const std::vector<double> &spacing_error_m,
                                             const std::vector<double> &speed_difference_mps,
                                             std::size_t begin, std::size_t end,
                                             double spacing_tolerance_m,
                                             double speed_tolerance_mps) {
  require_same_length(spacing_error_m.size(), speed_difference_mps.size(),
                      "spacing error and speed difference");
  end = std::min(end, spacing_error_m.size());
  std::optional<std::size_t> out;
  for (std::size_t k = end; k > begin; --k) {
    const bool within = std::abs(spacing_error_m[k - 1]) <= spacing_tolerance_m &&
                        std::abs(speed_difference_mps[k - 1]) <= speed_tolerance_mps;
    if (!within) {
      break;
    }
    out = k - 1;
  }
  return out;
}

std::optional<double> error_ratio(double front_pair_max_abs_error_m,
                                  double rear_pair_max_abs_error_m) {
  if (!(front_pair_max_abs_error_m > 0.0)) {
    return std::nullopt;
  }
  return rear_pair_max_abs_error_m / front_pair_max_abs_error_m;
}

// ------------------------------------------------------------------ alignment

std::vector<std::vector<std::size_t>>
align_rows(const std::vector<const std::vector<double> *> &times_s, double tolerance_s) {
  std::vector<std::vector<std::size_t>> out(times_s.size());
  if (times_s.empty()) {
    return out;
  }
  std::vector<std::size_t> next(times_s.size(), 0); // first unmatched row of each record
  const std::vector<double> &first = *times_s.front();
  for (std::size_t r = 0; r < first.size(); ++r) {
    const double t = first[r];
    bool everywhere = true;
    std::vector<std::size_t> match(times_s.size(), r);
    for (std::size_t v = 1; v < times_s.size() && everywhere; ++v) {
      const std::vector<double> &times = *times_s[v];
      while (next[v] < times.size() && times[next[v]] < t - tolerance_s) {
        ++next[v];
      }
      everywhere = next[v] < times.size() && std::abs(times[next[v]] - t) < tolerance_s;
      match[v] = next[v];
    }
    if (everywhere) {
      for (std::size_t v = 0; v < times_s.size(); ++v) {
        out[v].push_back(match[v]);
      }
    }
  }
  return out;
}

// ------------------------------------------------------------------ a formation

FormationMetrics compute_formation_metrics(const std::vector<FormationMember> &members,
                                           const config::ControllerParams &controller,
                                           const config::Environment &environment) {
  if (members.size() < 2) {
    throw std::invalid_argument("a formation needs at least two vehicles");
  }
  FormationMetrics f;
  f.max_formation_size = controller.max_formation_size;
  f.safety_margin_m = controller.safety_margin_m;
  f.standstill_distance_m = controller.standstill_distance_m;
  f.time_gap_s = controller.time_gap_s;
  f.gravity_mps2 = environment.gravity_mps2;
  std::vector<const std::vector<double> *> times;
  for (const auto &m : members) {
    f.order.push_back(m.vehicle->id);
    f.max_speed_mps = std::max(f.max_speed_mps, m.vehicle->params.max_speed_mps);
    times.push_back(&m.series->finite_column(column::time));
  }

  const auto rows = align_rows(times);
  f.common_rows = rows.front().size();
  for (const auto *t : times) {
    f.rows_not_common += t->size() - f.common_rows;
  }
  if (f.common_rows < 2) {
    throw InputError(members.front().series->source(),
                     "the formation's records share fewer than two instants (time_s)");
  }
  std::vector<AlignedRecord> records;
  for (std::size_t v = 0; v < members.size(); ++v) {
    const TimeSeries &s = *members[v].series;
    records.push_back({pick(s.finite_column(column::time), rows[v]),
                       pick(s.finite_column(column::position), rows[v]),
                       pick(s.finite_column(column::speed), rows[v]),
                       pick(s.finite_column(column::acceleration), rows[v]),
                       pick(s.finite_column(column::grade), rows[v])});
  }
  const std::vector<double> &time_s = records.front().time_s;
  f.first_time_s = time_s.front();
  f.last_time_s = time_s.back();

  const AlignedRecord &leader = records.front();
  const std::vector<Phase> phases = leader_phases(leader.speed_mps, leader.acceleration_mps2);
  const Travel leader_travel = find_travel(leader.speed_mps);
  const std::size_t braking_start = final_braking_start(phases);
  if (leader_travel.departure_index) {
    f.leader_departure_s = time_s[*leader_travel.departure_index];
  }
  if (braking_start < time_s.size()) {
    f.braking_start_s = time_s[braking_start];
  }
  // Spacing errors count from the leader's departure (standing before it is set-up).
  const std::size_t from = leader_travel.departure_index.value_or(0);

  for (std::size_t v = 0; v + 1 < members.size(); ++v) {
    // Each vehicle's brakes at its load (the emergency deceleration of Eq. 9).
    const auto loaded = [&environment](const config::ScenarioVehicle &member) {
      return ifom::vehicle::at_mass(member.params, member.params.empty_mass_kg + member.load_kg,
                                    environment);
    };
    const config::VehicleParams front_params = loaded(*members[v].vehicle);
    const config::VehicleParams rear_params = loaded(*members[v + 1].vehicle);
    const AlignedRecord &front = records[v];
    const AlignedRecord &rear = records[v + 1];
    // The rear's d_ij is its own controller's (a vehicle may name its own file).
    const config::ControllerParams &rear_controller =
        members[v + 1].vehicle->controller ? *members[v + 1].vehicle->controller : controller;
    PairMetrics p;
    p.front_id = members[v].vehicle->id;
    p.rear_id = members[v + 1].vehicle->id;
    p.front_number = v + 1;
    p.rear_number = v + 2;
    try {
      p.limits = speed_difference_limits(controller.safety_margin_m,
                                         rear_params.emergency_brake_idle_time_s, f.max_speed_mps,
                                         controller.max_formation_size);
    } catch (const std::invalid_argument &e) {
      throw InputError(controller.max_formation_size < 2 ? controller.source_file
                                                         : rear_params.source_file,
                       e.what());
    }
    p.time_s = time_s;
    p.speed_difference_mps = speed_difference_mps(front.speed_mps, rear.speed_mps);
    const std::size_t n = time_s.size();
    p.gap_m.resize(n);
    p.minimum_safe_gap_m.resize(n);
    p.desired_gap_m.resize(n);
    p.spacing_error_m.resize(n);
    std::vector<double> margin_m(n);
    for (std::size_t k = 0; k < n; ++k) {
      p.gap_m[k] = gap_m(front.position_m[k], front_params.length_m, rear.position_m[k]);
      const BrakingState front_state{front.speed_mps[k], front_params.emergency_brake_idle_time_s,
                                     front_params.emergency_brake_deceleration_mps2,
                                     front.grade[k]};
      const BrakingState rear_state{rear.speed_mps[k], rear_params.emergency_brake_idle_time_s,
                                    rear_params.emergency_brake_deceleration_mps2, rear.grade[k]};
      try {
        p.minimum_safe_gap_m[k] = minimum_safe_distance_m(
            front_state, rear_state, controller.safety_margin_m, environment.gravity_mps2);
      } catch (const std::domain_error &e) {
        throw InputError(members[v + 1].series->source(),
                         "Eq. 9 undefined for the pair " + p.front_id + "-" + p.rear_id +
                             " at time_s " + std::to_string(time_s[k]) + ": " + e.what());
      }
      margin_m[k] = p.gap_m[k] - p.minimum_safe_gap_m[k];
      p.desired_gap_m[k] = desired_gap_m(rear_controller.standstill_distance_m,
                                         rear_controller.time_gap_s, rear.speed_mps[k]);
      p.spacing_error_m[k] = p.gap_m[k] - p.desired_gap_m[k];
    }

    const Extreme k_max = max_of(p.speed_difference_mps);
    const Extreme k_min = min_of(p.speed_difference_mps);
    p.speed_difference_max = extreme_at(k_max.value, k_max.index, time_s, rear.position_m, phases);
    p.speed_difference_min = extreme_at(k_min.value, k_min.index, time_s, rear.position_m, phases);

    const Extreme margin = min_of(margin_m);
    p.smallest_margin = extreme_at(margin.value, margin.index, time_s, rear.position_m, phases);
    p.gap_at_smallest_margin_m = p.gap_m[margin.index];
    p.minimum_safe_at_smallest_margin_m = p.minimum_safe_gap_m[margin.index];
    const Extreme widest = max_of(p.gap_m);
    const Extreme closest = min_of(p.gap_m);
    p.gap_max = extreme_at(widest.value, widest.index, time_s, rear.position_m, phases);
    p.gap_min = extreme_at(closest.value, closest.index, time_s, rear.position_m, phases);

    if (leader_travel.departure_index) {
      const auto k_conv =
          convergence_index(p.spacing_error_m, p.speed_difference_mps, from, braking_start,
                            kConvergenceSpacingTolerance_m, kConvergenceSpeedTolerance_mps);
      if (k_conv) {
        p.convergence_time_s = time_s[*k_conv];
        p.convergence_after_departure_s = time_s[*k_conv] - *f.leader_departure_s;
      }
    }
    std::size_t worst = from;
    for (std::size_t k = from; k < n; ++k) {
      if (std::abs(p.spacing_error_m[k]) > std::abs(p.spacing_error_m[worst])) {
        worst = k;
      }
    }
    p.max_abs_spacing_error =
        extreme_at(std::abs(p.spacing_error_m[worst]), worst, time_s, rear.position_m, phases);
    if (!f.pairs.empty()) {
      p.error_ratio_to_front_pair =
          error_ratio(f.pairs.back().max_abs_spacing_error.value, p.max_abs_spacing_error.value);
    }
    f.pairs.push_back(std::move(p));
  }
  return f;
}

} // namespace ifom::report
