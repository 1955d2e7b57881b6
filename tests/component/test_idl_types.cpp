// The generated IDL types: constructing a sample is cheap (the TypeObjects of the IDL
// are registered once per process, idl/register_types_once.cmake) and the TypeObjects
// are still registered for dynamic monitoring tools.
#include "ifom/msg/ifom.h"
#include "ifom/msg/ifomTypeObject.h"

#include <fastrtps/types/TypeObjectFactory.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

namespace {

volatile std::uint32_t sink = 0;

// Median over batches, so one descheduled batch on a loaded machine does not decide.
double median_construction_us(int batches, int per_batch) {
  std::vector<double> per_sample_us;
  for (int b = 0; b < batches; ++b) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < per_batch; ++i) {
      ifom::msg::VehicleState state;
      ifom::msg::TractionBrakeCommand command;
      ifom::msg::VehicleState copy(state);
      sink = sink + copy.step() + command.step();
    }
    const std::chrono::duration<double, std::micro> wall = std::chrono::steady_clock::now() - start;
    per_sample_us.push_back(wall.count() / (3.0 * per_batch));
  }
  std::nth_element(per_sample_us.begin(), per_sample_us.begin() + batches / 2, per_sample_us.end());
  return per_sample_us[static_cast<std::size_t>(batches / 2)];
}

TEST(IdlTypes, ConstructingASampleCostsMicrosecondsNotHundreds) {
  // Before the registration ran once, every constructor re-registered the TypeObjects of
  // every type of the IDL: about 50 us per sample here, more with more types registered.
  const double us = median_construction_us(21, 200);
  EXPECT_LT(us, 5.0) << "constructing an IDL sample costs " << us << " us";
}

TEST(IdlTypes, TypeObjectsAreRegisteredForDynamicTools) {
  ifom::msg::VehicleState state; // the first construction registers the types
  auto *factory = eprosima::fastrtps::types::TypeObjectFactory::get_instance();
  EXPECT_NE(factory->get_type_object("ifom::msg::VehicleState", true), nullptr);
  EXPECT_NE(factory->get_type_object("ifom::msg::VehicleState", false), nullptr);
  EXPECT_NE(factory->get_type_identifier("ifom::msg::OperationCommand", true), nullptr);
}

} // namespace
