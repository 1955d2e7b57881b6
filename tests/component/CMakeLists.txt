# Component tier: one node over in-process DDS, each test on its own domain id.
add_executable(test_components test_nodes.cpp)
target_link_libraries(test_components PRIVATE ifom_plant_node ifom_vobc_node GTest::gtest_main
                                              ifom_warnings)
target_compile_definitions(test_components PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_components PROPERTIES LABELS component TIMEOUT 300)

# The OC node alone: routes, switches and movement authorities over in-process DDS.
add_executable(test_oc_node test_oc_node.cpp)
target_link_libraries(test_oc_node PRIVATE ifom_oc_node GTest::gtest_main ifom_warnings)
target_compile_definitions(test_oc_node PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_oc_node PROPERTIES LABELS component TIMEOUT 300)

# The ATS node alone: orders, capacity and markers over in-process DDS.
add_executable(test_ats_node test_ats_node.cpp)
target_link_libraries(test_ats_node PRIVATE ifom_ats_node GTest::gtest_main ifom_warnings)
target_compile_definitions(test_ats_node PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_ats_node PROPERTIES LABELS component TIMEOUT 300)

# The generated IDL types alone (no participant).
add_executable(test_idl_types test_idl_types.cpp)
target_link_libraries(test_idl_types PRIVATE ifom_idl GTest::gtest_main ifom_warnings)
gtest_discover_tests(test_idl_types PROPERTIES LABELS component TIMEOUT 120)

# The lock-step skeleton's waits and fault (ifom/dds/step_loop.hpp).
add_executable(test_step_loop test_step_loop.cpp)
target_link_libraries(test_step_loop PRIVATE ifom_dds GTest::gtest_main ifom_warnings)
target_compile_definitions(test_step_loop PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_step_loop PROPERTIES LABELS component TIMEOUT 120)

# The monitor's DDS part alone: its table from a test node's samples (tools/monitor).
add_executable(test_monitor_bus test_monitor.cpp)
target_link_libraries(test_monitor_bus PRIVATE ifom_monitor_bus GTest::gtest_main ifom_warnings)
target_compile_definitions(test_monitor_bus PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_monitor_bus PROPERTIES LABELS component TIMEOUT 120)

# The recorder and the replay alone (tools/record): a test node's samples into a file and
# back onto a second domain.
add_executable(test_record_bus test_record.cpp)
target_link_libraries(test_record_bus PRIVATE ifom_record_bus GTest::gtest_main ifom_warnings)
target_compile_definitions(test_record_bus PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   IFOM_BUILD_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(test_record_bus PROPERTIES LABELS component TIMEOUT 120)

# DDS Security alone: identities of launch_scripts/make_security.sh (openssl), made into a
# folder of each test's own; who may write what, and no data for a participant without one.
add_executable(test_security test_security.cpp)
target_link_libraries(test_security PRIVATE ifom_dds GTest::gtest_main ifom_warnings)
target_compile_definitions(test_security PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_security PROPERTIES LABELS component TIMEOUT 120)

add_subdirectory(interop)
