# The observers' cores, no DDS: the recording file (tools/record/core), the nodes' tap
# files (common/core, ifom/common/tap.hpp) and the statistics table (tools/stats/core).
add_executable(test_observe_cores test_recording.cpp test_stats_table.cpp test_tap.cpp)
target_link_libraries(test_observe_cores PRIVATE ifom_record_core ifom_stats_core ifom_tap
                                                 GTest::gtest_main ifom_warnings)
target_compile_definitions(test_observe_cores PRIVATE IFOM_BUILD_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(test_observe_cores PROPERTIES LABELS unit)
