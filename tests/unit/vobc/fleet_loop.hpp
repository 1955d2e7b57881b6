// A closed loop of several VOBCs and point-mass vehicles (point_mass_vehicle.hpp) on one
// track, with operation commands that change during the run, for the manoeuvre tests.
//
// Every step, as the node and the plant do it: each VOBC gets its own state, the latest
// operation command issued (the core applies it from its effective time), the V2V of the
// previous step of the vehicle ahead its command in force names (a follower's, or a
// single vehicle's vehicle_ahead_id) and of its formation's rear (a leader's), the
// radar's exact gap to the nearest vehicle ahead within kRadarRange_m, the end of
// movement authority of the car's schedule. It records, per pair of vehicles one behind
// the other on the track, D_v - D_vmin (Eq. 9, the shared formula of
// ifom/common/safe_distance.hpp, each vehicle's own speed, brake and grade), and per
// vehicle its accelerations, demand and protection.
#pragma once

#include "ifom/common/safe_distance.hpp"
#include "ifom/vobc/vobc.hpp"

#include "point_mass_vehicle.hpp"
#include "vobc_test_fixtures.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ifom::vobc::test {

inline constexpr double kRadarRange_m = 400.0;

struct Order {
  double issued_s{}; // when the node gets it [s]
  OperationCommand command;
};

struct CarSpec {
  std::string id;
  double load_kg{};
  double start_m{}; // front chainage at t = 0 [m]
  config::SpeedCurve curve;
  std::vector<Order> orders; // in issue order
  std::optional<double> emergency_stop_at_s;
  std::function<std::optional<double>(double time_s)> authority; // end of authority [m]
};

struct CarRecord {
  std::vector<double> acceleration_mps2; // of the vehicle, every period end
  double max_acceleration_mps2{};        // [m/s^2]
  double max_deceleration_mps2{};        // [m/s^2]
  double max_demand_jerk_mps3{};         // |d a_dem / dt| outside the emergency brake [m/s^3]
  bool emergency_brake{false};
  bool protection{false}; // any output from protection (service or emergency brake)
  std::optional<double> manoeuvre_began_s;
  std::optional<double> manoeuvre_ended_s;
  std::optional<double> separating_ended_s;
  double separation_end_gap_m{};      // radar gap when the leaver started driving alone [m]
  double separation_end_speed_mps{};  // its speed then [m/s]
  double min_manoeuvre_margin_m{1e9}; // D_v - D_vmin to the vehicle ahead while manoeuvring [m]
  double max_position_m{-1e9};        // [m]
};

struct FleetRun {
  double min_margin_m{1e9}; // min over pairs and time of D_v - D_vmin [m]
  double min_margin_time_s{};
  std::map<std::string, CarRecord> cars;
  std::map<std::string, MeasuredState> final_state;
  double max_filtered_jerk_mps3(const std::string &id) const {
    return test::max_filtered_jerk_mps3(cars.at(id).acceleration_mps2, kPeriod_s).value;
  }
};

class Fleet {
public:
  Fleet(const config::Line &line, const config::ControllerParams &controller,
        const config::VehicleParams &vehicle, std::vector<CarSpec> specs)
      : controller_(controller), vehicle_(vehicle), specs_(std::move(specs)) {
    const config::Environment environment{kGravity_mps2, 1.225, 0.0};
    for (const CarSpec &spec : specs_) {
      Car car;
      car.vobc =
          std::make_unique<Vobc>(controller, vehicle, spec.load_kg, line, spec.curve, environment);
      car.plant = std::make_unique<PointMassVehicle>(vehicle, spec.load_kg, environment,
                                                     car.vobc->geometry(), spec.start_m);
      cars_.push_back(std::move(car));
    }
  }

  const Vobc &vobc(const std::string &id) const { return *cars_[index(id)].vobc; }
  MeasuredState state(const std::string &id) const { return cars_[index(id)].plant->state(); }
  // Gap from the rear of `ahead` to the front of `behind` [m].
  double gap_m(const std::string &ahead, const std::string &behind) const {
    return formation::gap_m(state(ahead).position_m, vehicle_.length_m, state(behind).position_m);
  }

  // Runs on until simulated time until_s; the record covers the whole run so far.
  const FleetRun &run_until(double until_s) {
    const int last = static_cast<int>(std::lround(until_s / kPeriod_s));
    for (; step_ < last; ++step_) {
      step(step_ * kPeriod_s, result_);
    }
    for (std::size_t i = 0; i < cars_.size(); ++i) {
      result_.final_state[specs_[i].id] = cars_[i].plant->state();
    }
    return result_;
  }

private:
  struct Car {
    std::unique_ptr<Vobc> vobc;
    std::unique_ptr<PointMassVehicle> plant;
    std::optional<FrontVehicle> v2v; // of the previous step
    double last_demand_mps2{};
  };

  std::size_t index(const std::string &id) const {
    for (std::size_t i = 0; i < specs_.size(); ++i) {
      if (specs_[i].id == id) {
        return i;
      }
    }
    return specs_.size(); // out of range: at() below throws
  }

  static std::optional<OperationCommand> latest(const CarSpec &spec, double time_s,
                                                bool effective_only) {
    std::optional<OperationCommand> out;
    for (const Order &order : spec.orders) {
      if (order.issued_s <= time_s + 1e-9 &&
          (!effective_only || order.command.effective_time_s <= time_s + 1e-9)) {
        out = order.command;
      }
    }
    return out;
  }

  void step(double time_s, FleetRun &result) {
    std::vector<VobcOutput> outs;
    std::vector<std::optional<FrontVehicle>> sent(cars_.size());
    for (std::size_t i = 0; i < cars_.size(); ++i) {
      Car &car = cars_[i];
      const CarSpec &spec = specs_[i];
      const MeasuredState own = car.plant->state();
      VobcInputs in;
      in.sim_time_s = time_s;
      in.own = own;
      in.own_grade = car.plant->grade();
      in.command = latest(spec, time_s, false);
      // The V2V connections follow the command in force (the node switches them at the
      // effective step).
      const std::optional<OperationCommand> in_force = latest(spec, time_s, true);
      if (in_force && !in_force->vehicle_ahead_id.empty()) {
        in.front = cars_.at(index(in_force->vehicle_ahead_id)).v2v;
      }
      if (in_force && in_force->position_in_formation == 0 &&
          !in_force->formation_rear_id.empty()) {
        const auto &rear = cars_.at(index(in_force->formation_rear_id)).v2v;
        if (rear) {
          in.formation_rear_m =
              rear->position_m + rear->speed_mps * (time_s - rear->sim_time_s) - rear->length_m;
        }
      }
      in.radar = radar(i);
      in.emergency_stop_request = spec.emergency_stop_at_s &&
                                  std::abs(time_s - *spec.emergency_stop_at_s) < 0.5 * kPeriod_s;
      if (spec.authority) {
        in.end_of_authority_m = spec.authority(time_s);
      }
      const VobcOutput out = car.vobc->update(in, kPeriod_s);
      CarRecord &record = result.cars[spec.id];
      record.emergency_brake |= out.emergency_brake;
      record.protection |= out.source == ControlSource::protection;
      if (!out.emergency_brake) {
        record.max_demand_jerk_mps3 =
            std::max(record.max_demand_jerk_mps3,
                     std::abs(out.demanded_acceleration_mps2 - car.last_demand_mps2) / kPeriod_s);
      }
      car.last_demand_mps2 = out.demanded_acceleration_mps2;
      if (car.vobc->manoeuvre() && !record.manoeuvre_began_s) {
        record.manoeuvre_began_s = time_s;
      }
      if (!car.vobc->manoeuvre() && record.manoeuvre_began_s && !record.manoeuvre_ended_s &&
          !car.vobc->separating()) {
        record.manoeuvre_ended_s = time_s;
      }
      if (car.vobc->separating()) {
        was_separating_[spec.id] = true;
      } else if (was_separating_[spec.id] && !record.separating_ended_s) {
        record.separating_ended_s = time_s;
        record.separation_end_gap_m = in.radar.gap_m;
        record.separation_end_speed_mps = own.speed_mps;
      }
      sent[i] = FrontVehicle{time_s,
                             own.position_m,
                             own.speed_mps,
                             own.acceleration_mps2,
                             out.demanded_acceleration_mps2,
                             vehicle_.length_m,
                             vehicle_.emergency_brake_idle_time_s,
                             vehicle_.emergency_brake_deceleration_mps2,
                             car.plant->grade(),
                             out.emergency_brake};
      outs.push_back(out);
    }
    for (std::size_t i = 0; i < cars_.size(); ++i) {
      cars_[i].plant->step(outs[i], kPeriod_s);
      cars_[i].v2v = sent[i];
      const MeasuredState s = cars_[i].plant->state();
      CarRecord &record = result.cars[specs_[i].id];
      record.acceleration_mps2.push_back(s.acceleration_mps2);
      record.max_acceleration_mps2 = std::max(record.max_acceleration_mps2, s.acceleration_mps2);
      record.max_deceleration_mps2 = std::max(record.max_deceleration_mps2, -s.acceleration_mps2);
      record.max_position_m = std::max(record.max_position_m, s.position_m);
    }
    // Eq. 10 for every vehicle and the one just ahead of it on the track.
    std::vector<std::size_t> order(cars_.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      order[i] = i;
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return cars_[a].plant->state().position_m > cars_[b].plant->state().position_m;
    });
    for (std::size_t n = 1; n < order.size(); ++n) {
      const Car &front = cars_[order[n - 1]];
      const Car &rear = cars_[order[n]];
      const MeasuredState f = front.plant->state();
      const MeasuredState r = rear.plant->state();
      const double dvmin_m = formation::minimum_safe_distance_m(
          {f.speed_mps, vehicle_.emergency_brake_idle_time_s,
           vehicle_.emergency_brake_deceleration_mps2, front.plant->grade()},
          {r.speed_mps, vehicle_.emergency_brake_idle_time_s,
           vehicle_.emergency_brake_deceleration_mps2, rear.plant->grade()},
          controller_.safety_margin_m, kGravity_mps2);
      const double margin_m =
          formation::gap_m(f.position_m, vehicle_.length_m, r.position_m) - dvmin_m;
      const Vobc &rear_vobc = *rear.vobc;
      if (rear_vobc.manoeuvre() || rear_vobc.separating()) {
        double &least_m = result.cars[specs_[order[n]].id].min_manoeuvre_margin_m;
        least_m = std::min(least_m, margin_m);
      }
      if (margin_m < result.min_margin_m) {
        result.min_margin_m = margin_m;
        result.min_margin_time_s = time_s + kPeriod_s;
      }
    }
  }

  RadarReading radar(std::size_t i) const {
    const MeasuredState own = cars_[i].plant->state();
    RadarReading reading;
    for (std::size_t j = 0; j < cars_.size(); ++j) {
      const MeasuredState other = cars_[j].plant->state();
      if (j == i || other.position_m <= own.position_m) {
        continue;
      }
      const double gap_m = formation::gap_m(other.position_m, vehicle_.length_m, own.position_m);
      if (gap_m <= kRadarRange_m && (!reading.target || gap_m < reading.gap_m)) {
        reading = {true, gap_m, own.speed_mps - other.speed_mps};
      }
    }
    return reading;
  }

  config::ControllerParams controller_;
  config::VehicleParams vehicle_;
  std::vector<CarSpec> specs_;
  std::vector<Car> cars_;
  std::map<std::string, bool> was_separating_;
  FleetRun result_;
  int step_{0};
};

} // namespace ifom::vobc::test
