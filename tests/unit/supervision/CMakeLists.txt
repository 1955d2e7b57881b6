add_executable(test_supervision test_ats_core.cpp test_ats_oc.cpp test_ats_passengers.cpp test_capacity_planner.cpp
                                test_circulation_wayside.cpp test_day_forecast.cpp test_failures.cpp
                                test_forecast_schedule.cpp test_interlocking.cpp test_mode_decision.cpp
                                test_passengers.cpp test_regrouping.cpp test_route_planner.cpp
                                test_service.cpp test_service_capacity.cpp test_service_regrouping.cpp)
target_link_libraries(test_supervision PRIVATE ifom_ats_core ifom_oc_core ifom_test_support GTest::gtest_main
                                               ifom_warnings)
target_compile_definitions(test_supervision PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_supervision PROPERTIES LABELS unit)
