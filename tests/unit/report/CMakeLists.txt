add_executable(test_report
  test_campaign.cpp
  test_compare.cpp
  test_faults.cpp
  test_formation.cpp
  test_metrics.cpp
  test_operation.cpp
  test_report_writer.cpp
  test_ride.cpp
  test_service.cpp
  test_time_series.cpp)
target_link_libraries(test_report PRIVATE ifom_report_core ifom_test_support GTest::gtest_main ifom_warnings)
target_compile_definitions(test_report PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_report PROPERTIES LABELS unit)

# make_report on run folders it writes to the temporary directory, with the
# repository's scenarios.
add_executable(test_run_report test_run_report.cpp)
target_link_libraries(test_run_report PRIVATE ifom_report_core GTest::gtest_main ifom_warnings)
target_compile_definitions(test_run_report PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_run_report PROPERTIES LABELS unit)
