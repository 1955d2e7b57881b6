// Unit tier: the ATS core with a service plan (scenarios/morning_peak.yaml): the
// passengers' arrivals from the day's forecast, the stop of a unit at its order's
// destination (boarding, alighting, the dwell, the headway hold), the load in the next
// order, the platforms' records, Kc from the service run and the decisions carried out;
// hand-built vehicle states (the parked ones stand at their stabling points).
#include "ifom/ats/ats_core.hpp"
#include "ifom/common/line_geometry.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "scenarios.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using ifom::ats::AtsCore;
using ifom::ats::AtsStepOutput;
using ifom::ats::FleetVehicle;
using ifom::ats::OperationOrder;
using ifom::ats::StopRow;

using ifom::ats::test::scenario;

// morning_peak.yaml with only the stabling points its parked vehicles hold: no unit can
// leave service, so the early morning's excess (withdraw decisions) does not end the
// journeys these tests follow (carrying out a withdrawal: test_service_regrouping.cpp and
// the slice's system test).
ifom::config::Scenario morning_without_free_stabling_points() {
  ifom::config::Scenario s = scenario("morning_peak.yaml");
  auto &points = s.line.stabling_points;
  points.erase(std::remove_if(points.begin(), points.end(),
                              [&](const ifom::config::StablingPoint &p) {
                                return std::none_of(
                                    s.vehicles.begin(), s.vehicles.end(), [&](const auto &v) {
                                      return v.parked && v.initial_track_id == p.track_id &&
                                             v.initial_position_m == p.stopping_point_m;
                                    });
                              }),
               points.end());
  return s;
}

// Drives the core over hand-made motions: each vehicle stands at its start station until
// it is given a stop (station, step); between, it moves (at 5 m/s, 1 m past its start).
class SliceRun {
public:
  SliceRun() : s_(morning_without_free_stabling_points()), geometry_(s_.line), core_(s_) {
    for (const auto &v : s_.vehicles) {
      front_[v.id] = v.initial_position_m;
    }
  }
  // From `depart` on the vehicle moves; at `arrive` it stands at station_id.
  void plan(const std::string &id, std::uint32_t depart, std::uint32_t arrive,
            const std::string &station_id) {
    moves_[id].push_back({depart, arrive, geometry_.station(station_id)->stopping_point_m});
  }
  void run_to(std::uint32_t last) {
    for (; step_ <= last; step_ += core_.grid_steps()) {
      std::vector<FleetVehicle> fleet;
      for (const auto &v : s_.vehicles) {
        double front_m = front_.at(v.id);
        double speed_mps = 0.0;
        for (const Move &m : moves_[v.id]) {
          if (step_ >= m.depart && step_ < m.arrive) {
            front_m += 1.0;
            speed_mps = 5.0;
          } else if (step_ >= m.arrive) {
            front_m = m.at_m;
          }
        }
        fleet.push_back({v.id, v.initial_track_id, front_m, speed_mps, v.params.length_m});
      }
      AtsStepOutput out = core_.step(step_, fleet, {}, {});
      stops_.insert(stops_.end(), out.stops.begin(), out.stops.end());
      orders_.insert(orders_.end(), out.orders.begin(), out.orders.end());
      capacity_.insert(capacity_.end(), out.capacity.begin(), out.capacity.end());
      decisions_.insert(decisions_.end(), out.decisions.begin(), out.decisions.end());
    }
  }
  std::vector<StopRow> stops_of(const std::string &id) const {
    std::vector<StopRow> rows;
    std::copy_if(stops_.begin(), stops_.end(), std::back_inserter(rows),
                 [&](const StopRow &r) { return r.vehicle.vehicle_id == id; });
    return rows;
  }
  std::vector<OperationOrder> orders_of(const std::string &id) const {
    std::vector<OperationOrder> rows;
    std::copy_if(orders_.begin(), orders_.end(), std::back_inserter(rows),
                 [&](const OperationOrder &o) { return o.vehicle_id == id; });
    return rows;
  }

  ifom::config::Scenario s_;
  ifom::LineGeometry geometry_;
  AtsCore core_;
  std::vector<StopRow> stops_;
  std::vector<OperationOrder> orders_;
  std::vector<ifom::ats::CapacityRecord> capacity_;
  std::vector<ifom::ats::DecisionRow> decisions_;

private:
  struct Move {
    std::uint32_t depart;
    std::uint32_t arrive;
    double at_m;
  };
  std::map<std::string, double> front_;
  std::map<std::string, std::vector<Move>> moves_;
  std::uint32_t step_{0};
};

TEST(AtsPassengers, AUnitAtItsDestinationBoardsAndItsNextOrderCarriesTheLoadAndTheDwell) {
  SliceRun run;
  ASSERT_TRUE(run.core_.carries_passengers());
  const auto &plan = *run.s_.service_plan;
  run.plan("V1", 100, 6000, "B-up");
  run.run_to(7000);

  const auto stops = run.stops_of("V1");
  ASSERT_EQ(stops.size(), 1u);
  const StopRow &stop = stops[0];
  EXPECT_EQ(stop.station_id, "B-up");
  EXPECT_EQ(stop.unit_id, "V1");
  EXPECT_EQ(stop.direction, ifom::ats::Direction::up);
  EXPECT_DOUBLE_EQ(stop.time_s, 60.0);
  EXPECT_EQ(stop.vehicle.alighted, 0);
  EXPECT_GT(stop.vehicle.boarded, 0);
  EXPECT_EQ(stop.vehicle.on_board, stop.vehicle.boarded);
  EXPECT_DOUBLE_EQ(stop.vehicle.load_kg,
                   static_cast<double>(stop.vehicle.on_board) * plan.params.mass_per_passenger_kg);
  const auto &bounds = plan.band_at(plan.params.day_start_s + stop.time_s)->up;
  EXPECT_GE(stop.dwell_s, bounds.dwell_min_s);
  EXPECT_LE(stop.dwell_s, bounds.dwell_max_s);
  EXPECT_DOUBLE_EQ(stop.held_s, 0.0); // the first unit at B-up
  EXPECT_EQ(stop.left_behind, 0);     // room for all

  // Its next order, issued at the ATS's next cycle step: the next station, the departure
  // after the dwell, the load.
  const auto orders = run.orders_of("V1");
  ASSERT_EQ(orders.size(), 1u);
  EXPECT_EQ(orders[0].destination_station, "C-up");
  EXPECT_DOUBLE_EQ(orders[0].departure_time_s, stop.time_s + stop.dwell_s);
  ASSERT_TRUE(orders[0].load_kg.has_value());
  EXPECT_DOUBLE_EQ(*orders[0].load_kg, stop.vehicle.load_kg);
  EXPECT_EQ(orders[0].effective_step, orders[0].issued_step + run.core_.command_lead_steps());
  // The others stood: no stop, no order.
  EXPECT_TRUE(run.stops_of("V2").empty());
  EXPECT_TRUE(run.orders_of("V2").empty());

  // Platforms: every passenger who came is either aboard or waiting; B-up's boarded are
  // all who had come by the stop.
  for (const std::string &row : run.core_.platform_rows()) {
    std::stringstream in(row);
    std::string station, direction, arrived, boarded, alighted, left_behind, waiting_end;
    std::getline(in, station, ',');
    std::getline(in, direction, ',');
    std::getline(in, arrived, ',');
    std::getline(in, boarded, ',');
    std::getline(in, alighted, ',');
    std::getline(in, left_behind, ',');
    std::getline(in, waiting_end, ',');
    EXPECT_EQ(std::stoll(arrived), std::stoll(boarded) + std::stoll(waiting_end)) << row;
    if (station == "B-up") {
      EXPECT_EQ(std::stoll(boarded), stop.vehicle.boarded);
      EXPECT_EQ(direction, "up");
    }
    if (station == "A-up" || station == "C-up") {
      EXPECT_GT(std::stoll(waiting_end), 0) << "passengers arrive from the day's forecast";
    }
  }
}

TEST(AtsPassengers, AnEarlyUnitIsHeldAndPassengersAlightAhead) {
  SliceRun run;
  const auto &plan = *run.s_.service_plan;
  run.plan("V2", 100, 5000, "C-up");  // V2 leaves C-up first
  run.plan("V1", 100, 30000, "B-up"); // 5 minutes of B-up's passengers at 06:00's Kp
  run.run_to(32000);
  const auto first = run.orders_of("V1");
  ASSERT_EQ(first.size(), 1u);
  const auto depart = static_cast<std::uint32_t>(first[0].departure_time_s / run.s_.period_s);
  run.plan("V1", depart, depart + 7000, "C-up");
  run.run_to(depart + 8000);

  const auto v1 = run.stops_of("V1");
  ASSERT_EQ(v1.size(), 2u);
  const StopRow &at_c = v1[1];
  EXPECT_EQ(at_c.station_id, "C-up");
  EXPECT_GT(at_c.vehicle.alighted, 0); // C-up's share of those on board
  EXPECT_EQ(at_c.vehicle.on_board,
            v1[0].vehicle.on_board - at_c.vehicle.alighted + at_c.vehicle.boarded);
  // V2 left C-up far less than a headway before: V1 is early and held to the bound.
  const auto &bounds = plan.band_at(plan.params.day_start_s + at_c.time_s)->up;
  EXPECT_GT(at_c.early_s, 0.0);
  EXPECT_GT(at_c.held_s, 0.0);
  EXPECT_DOUBLE_EQ(at_c.dwell_s, bounds.dwell_max_s);
  const auto orders = run.orders_of("V1");
  ASSERT_EQ(orders.size(), 2u);
  EXPECT_DOUBLE_EQ(orders[1].departure_time_s, at_c.time_s + bounds.dwell_max_s);
  EXPECT_DOUBLE_EQ(*orders[1].load_kg, at_c.vehicle.load_kg);
}

TEST(AtsPassengers, KcCountsTheUnitsThatLeftTheDirectionsFirstPlatform) {
  SliceRun run;
  const auto &plan = *run.s_.service_plan;
  const auto &supervision = *run.s_.supervision;
  const double one_unit = plan.params.capacity_pax() * 3600.0 / plan.params.kc_window_s /
                          supervision.reference_capacity_pph;
  run.plan("V1", 10000, 16000, "B-up"); // leaves A-up, the up direction's first platform
  run.plan("V2", 10000, 15000, "C-up"); // leaves B-up: not a reference point
  run.run_to(0);
  // At the start, before anything passed: the estimate of the six vehicles in service,
  // one pass each per window, on both directions of the circuit.
  ASSERT_EQ(run.capacity_.size(), 2u);
  EXPECT_DOUBLE_EQ(run.capacity_[0].kc, 6 * one_unit);
  EXPECT_DOUBLE_EQ(run.capacity_[1].kc, 6 * one_unit);
  // Against Kp 0.30 up (the day's file at 06:00): withdraw (2.736 - 0.30 - 0.15) / 0.456
  // -> 5, at most the 3 running up; chosen, to leave at their withdrawal platforms.
  ASSERT_FALSE(run.decisions_.empty());
  const auto &up = run.decisions_.front();
  EXPECT_EQ(up.record.decision.adjustment, ifom::ats::Adjustment::withdraw_vehicles);
  EXPECT_EQ(up.record.decision.vehicle_change, -3);
  EXPECT_EQ(up.carried_out, "-3");
  EXPECT_NE(up.text.find("leaves service at its next withdrawal platform"), std::string::npos)
      << up.text;
  // After one window, the measured Kc alone: V1's pass at 100 s.
  run.run_to(95000);
  const auto &last_up = run.capacity_[run.capacity_.size() - 2];
  const auto &last_down = run.capacity_.back();
  ASSERT_EQ(last_up.direction, ifom::ats::Direction::up);
  EXPECT_DOUBLE_EQ(last_up.kc, one_unit);
  EXPECT_DOUBLE_EQ(last_down.kc, 0.0);
  ASSERT_TRUE(last_up.kp.has_value());
  EXPECT_GT(*last_up.kp, 0.0);
}

TEST(AtsPassengers, WithoutAServicePlanOrdersCarryNoLoad) {
  const auto s = scenario("circulation.yaml");
  AtsCore core(s);
  EXPECT_FALSE(core.carries_passengers());
  EXPECT_TRUE(core.platform_rows().empty());
  for (const auto &order : core.orders()) {
    EXPECT_FALSE(order.load_kg.has_value()) << order.vehicle_id;
  }
}

TEST(AtsPassengers, AServicePlanNeedsSupervision) {
  auto s = scenario("morning_peak_slice.yaml");
  s.supervision.reset();
  EXPECT_THROW(ifom::ats::check_startup(s), ifom::config::ConfigError);
}

} // namespace
