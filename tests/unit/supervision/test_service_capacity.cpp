// Kc from the service run (service_capacity.hpp): the units of a sliding window times
// their vehicles' capacity over C_ref, a formation counting all its vehicles on one path.
#include "ifom/ats/service_capacity.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace ifom::ats {
namespace {

// The shipped values: kc_window_s 900 (data/service/two_track_morning.yaml), 114
// passengers per vehicle (12 seated + 102 standing there), C_ref 1000 passengers/h.
constexpr ServiceCapacityParams shipped{900.0, 114.0, 1000.0};

TEST(ServiceCapacity, AFrontPassesAPointOnceWhenItCrossesIt) {
  EXPECT_TRUE(passes(99.9, 100.1, 100.0));
  EXPECT_TRUE(passes(99.9, 100.0, 100.0));   // reaching it counts
  EXPECT_FALSE(passes(100.0, 100.1, 100.0)); // already counted
  EXPECT_FALSE(passes(99.0, 99.9, 100.0));
  EXPECT_FALSE(passes(100.0, 100.0, 100.0)); // standing on it
}

TEST(ServiceCapacity, KcIsTheWindowsVehiclesTimesTheirCapacityOverCref) {
  ServiceCapacityMeter meter(shipped);
  EXPECT_DOUBLE_EQ(meter.at(Direction::up, 0.0).kc, 0.0);
  meter.record_pass(Direction::up, 100.0, 1);
  meter.record_pass(Direction::up, 280.0, 3); // a formation of three on one path
  const ServiceCapacity up = meter.at(Direction::up, 300.0);
  EXPECT_EQ(up.units, 2);
  EXPECT_EQ(up.vehicles, 4);
  // 4 vehicles x 114 passengers in 900 s = 1824 passengers/h, Kc 1.824.
  EXPECT_DOUBLE_EQ(up.capacity_pph, 4 * 114.0 * 3600.0 / 900.0);
  EXPECT_DOUBLE_EQ(up.kc, up.capacity_pph / 1000.0);
  EXPECT_EQ(meter.at(Direction::down, 300.0).units, 0); // per direction
}

TEST(ServiceCapacity, TheWindowSlides) {
  ServiceCapacityMeter meter(shipped);
  meter.record_pass(Direction::down, 100.0, 2);
  meter.record_pass(Direction::down, 400.0, 1);
  EXPECT_EQ(meter.at(Direction::down, 99.0).vehicles, 0);  // not yet
  EXPECT_EQ(meter.at(Direction::down, 100.0).vehicles, 2); // (now - 900, now]
  EXPECT_EQ(meter.at(Direction::down, 999.0).vehicles, 3);
  EXPECT_EQ(meter.at(Direction::down, 1000.0).vehicles, 1); // 100 s has left the window
  EXPECT_EQ(meter.at(Direction::down, 1300.0).vehicles, 0);
}

TEST(ServiceCapacity, RefusesWhatIsNotAService) {
  EXPECT_THROW(ServiceCapacityMeter({0.0, 114.0, 1000.0}), std::invalid_argument);
  EXPECT_THROW(ServiceCapacityMeter({900.0, -1.0, 1000.0}), std::invalid_argument);
  EXPECT_THROW(ServiceCapacityMeter({900.0, 114.0, std::numeric_limits<double>::infinity()}),
               std::invalid_argument);
  ServiceCapacityMeter meter(shipped);
  EXPECT_THROW(meter.record_pass(Direction::up, 10.0, 0), std::invalid_argument);
  meter.record_pass(Direction::up, 10.0, 1);
  EXPECT_THROW(meter.record_pass(Direction::up, 9.0, 1), std::invalid_argument);
  EXPECT_NO_THROW(meter.record_pass(Direction::down, 9.0, 1)); // another direction
}

TEST(ServiceCapacity, OneVehiclesShareIsTheMeasuredKcPerVehicleInService) {
  // 5 vehicles in service made Kc 1.824: each 0.3648, not the cycle_time_s share.
  EXPECT_DOUBLE_EQ(per_vehicle_kc(1.824, 5, shipped), 1.824 / 5);
  // Nothing run yet (Kc 0, or no vehicle in service): one pass per window,
  // 114 x 3600 / 900 / 1000 = 0.456.
  EXPECT_DOUBLE_EQ(per_vehicle_kc(0.0, 5, shipped), 0.456);
  EXPECT_DOUBLE_EQ(per_vehicle_kc(0.9, 0, shipped), 0.456);
}

TEST(ServiceCapacity, BeforeOneWindowKcIsAtLeastTheStartFleetsEstimate) {
  // Two vehicles at the start: 2 x 0.456 until the window is full, whatever passed.
  EXPECT_DOUBLE_EQ(kc_from_start(0.0, 0.0, 2, shipped), 0.912);
  EXPECT_DOUBLE_EQ(kc_from_start(0.456, 10.0, 2, shipped), 0.912);  // one early pass
  EXPECT_DOUBLE_EQ(kc_from_start(1.368, 600.0, 2, shipped), 1.368); // more passed
  // From one window on, the measured Kc alone (a withdrawal shows).
  EXPECT_DOUBLE_EQ(kc_from_start(0.456, 900.0, 2, shipped), 0.456);
  EXPECT_DOUBLE_EQ(kc_from_start(0.0, 0.0, 0, shipped), 0.0); // no fleet, nothing
}

} // namespace
} // namespace ifom::ats
