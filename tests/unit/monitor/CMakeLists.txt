# The monitor's core (tools/monitor/core): the fleet table, no DDS.
add_executable(test_monitor test_fleet_view.cpp)
target_link_libraries(test_monitor PRIVATE ifom_monitor_core GTest::gtest_main ifom_warnings)
target_compile_definitions(test_monitor PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_monitor PROPERTIES LABELS unit)
