# The shared command line (CLI11), JSON writer (nlohmann/json) and CSV module.
add_executable(test_formats test_cli.cpp test_csv.cpp test_json.cpp)
target_link_libraries(test_formats PRIVATE ifom_cli ifom_csv ifom_json GTest::gtest_main
                                           ifom_warnings)
gtest_discover_tests(test_formats PROPERTIES LABELS unit)
