add_executable(test_report
  test_formation.cpp
  test_metrics.cpp
  test_report_writer.cpp
  test_time_series.cpp)
target_link_libraries(test_report PRIVATE ifom_report_core GTest::gtest_main ifom_warnings)
gtest_discover_tests(test_report PROPERTIES LABELS unit)
