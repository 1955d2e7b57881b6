# VOBC core: braking curves, protection, driving function, manoeuvres (join, split,
# single-vehicle spacing, movement authority), and closed-loop runs against a
# point-mass vehicle written in the test.
add_executable(test_vobc
  test_braking_curve.cpp
  test_command_schedule.cpp
  test_protection.cpp
  test_driving.cpp
  test_follower.cpp
  test_follower_law.cpp
  test_closed_loop.cpp
  test_vobc_states.cpp
  test_manoeuvres.cpp
  test_ploeg_cacc.cpp
  test_v2v_channel.cpp
)
target_link_libraries(test_vobc PRIVATE ifom_vobc_core GTest::gtest_main ifom_warnings)
gtest_discover_tests(test_vobc PROPERTIES LABELS unit)
