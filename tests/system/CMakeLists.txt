# System tier: the launch scripts start real processes; the test observes over DDS.
add_executable(test_system test_station_to_station.cpp test_formation.cpp test_operator.cpp
                           test_observe.cpp test_secure.cpp)
target_link_libraries(test_system PRIVATE ifom_test_support ifom_dds ifom_core ifom_csv GTest::gtest_main
                                          ifom_warnings)
target_compile_definitions(test_system PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               IFOM_BUILD_DIR="${PROJECT_BINARY_DIR}")
# The programs the launcher starts must be built first.
add_dependencies(test_system ats oc vobc vehicle_plant ifom_validate ifom_report ifom_forecast
                 ifom_monitor ifom_record ifom_replay ifom_stats)
gtest_discover_tests(test_system PROPERTIES LABELS system TIMEOUT 900 COST 1000)

# Faults (docs/design.md, "Faults"): a VOBC's death in cruise, injected and from outside.
add_executable(test_system_faults test_faults.cpp)
target_link_libraries(test_system_faults PRIVATE ifom_test_support ifom_dds ifom_core ifom_csv
                                                 GTest::gtest_main ifom_warnings)
target_compile_definitions(test_system_faults PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      IFOM_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_system_faults ats oc vobc vehicle_plant ifom_validate ifom_report ifom_fault)
gtest_discover_tests(test_system_faults PROPERTIES LABELS system TIMEOUT 900 COST 1000)

# The operators' days (10 and 16 processes, about 1.5 and 2 x 2.5 minutes of wall time
# next to other tests): one at a time (the resource lock), each next to the lighter tests
# under ctest -j2, started first (COST; a fresh build has no timing history for ctest to
# order by); the two-track day's test runs the day twice (its second run must record the
# same bytes).
add_executable(test_system_day test_circulation.cpp test_regrouping.cpp test_two_track_day.cpp)
target_link_libraries(test_system_day PRIVATE ifom_test_support ifom_dds ifom_core ifom_json
                                              GTest::gtest_main ifom_warnings)
target_compile_definitions(test_system_day PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   IFOM_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_system_day ats oc vobc vehicle_plant ifom_validate ifom_report ifom_forecast)
gtest_discover_tests(test_system_day PROPERTIES LABELS system TIMEOUT 3600 RESOURCE_LOCK
                                                operating_day COST 10000)

# A slice of the operating day (scenarios/morning_peak_slice.yaml: two units in service,
# three in the depots, 300 s of simulated time, about 100 s of wall time on the shared
# machine): decisions carried out, passengers and masses from the run folder.
add_executable(test_system_morning test_morning_peak.cpp)
target_link_libraries(test_system_morning PRIVATE ifom_test_support ifom_report_core ifom_core
                                                  ifom_csv GTest::gtest_main ifom_warnings)
target_compile_definitions(test_system_morning PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       IFOM_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_system_morning ats oc vobc vehicle_plant ifom_validate ifom_report)
gtest_discover_tests(test_system_morning PROPERTIES LABELS system TIMEOUT 900 COST 1000)

# Across hosts (docs/deployment.md): the wayside and the vehicles in two network
# namespaces joined by a veth pair (or through lossy_link: 2 ms, 5 % loss), one launcher
# each (--only); needs root.
add_executable(test_system_hosts test_hosts.cpp)
target_link_libraries(test_system_hosts PRIVATE ifom_test_support ifom_dds GTest::gtest_main
                                                ifom_warnings)
target_compile_definitions(test_system_hosts PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     IFOM_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_system_hosts ats oc vobc vehicle_plant ifom_validate ifom_report ifom_fault
                 lossy_link)
gtest_discover_tests(test_system_hosts PROPERTIES LABELS system TIMEOUT 900 COST 1000)
