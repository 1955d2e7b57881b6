add_executable(test_supervision test_ats_oc.cpp test_mode_decision.cpp)
target_link_libraries(test_supervision PRIVATE ifom_ats_core ifom_oc_core GTest::gtest_main
                                               ifom_warnings)
gtest_discover_tests(test_supervision PROPERTIES LABELS unit)
