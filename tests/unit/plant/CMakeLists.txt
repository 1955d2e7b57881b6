# Unit tests of the vehicle plant core (no DDS).
add_executable(test_plant
  test_resistance.cpp
  test_traction_brake_power.cpp
  test_plant_dynamics.cpp
  test_independent_integration.cpp
  test_sensors.cpp
  test_roughness.cpp
  test_multibody.cpp
)
target_link_libraries(test_plant PRIVATE ifom_plant_core ifom_test_support GTest::gtest_main ifom_warnings)
# test_multibody reads the reference vehicle, line and leader speed curve.
target_compile_definitions(test_plant PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_plant PROPERTIES LABELS unit)
