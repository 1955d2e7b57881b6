# Unit tests of ifom_core: loaders and validation, line geometry, logger, and the
# ifom_validate tool's exit codes.
add_executable(test_config
  test_braking.cpp
  test_circulation.cpp
  test_cycle_grid.cpp
  test_line_geometry.cpp
  test_loader_bad.cpp
  test_loader_edits.cpp
  loader_edit.cpp
  test_param_spec.cpp
  test_loader_good.cpp
  test_log.cpp
  test_radar_neighbours.cpp
  test_scale_series.cpp
  test_service_plan.cpp
  test_start_spacing.cpp
  test_two_track.cpp
  test_track_following.cpp
  test_v2v_channel_config.cpp
  test_validate_tool.cpp)
target_link_libraries(test_config PRIVATE ifom_core ifom_vobc_core yaml-cpp ifom_warnings ifom_test_support GTest::gtest_main)
target_compile_definitions(test_config PRIVATE
  IFOM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IFOM_VALIDATE_EXE="$<TARGET_FILE:ifom_validate>")
add_dependencies(test_config ifom_validate)
gtest_discover_tests(test_config PROPERTIES LABELS unit)
