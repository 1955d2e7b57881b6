# OC: pure core, thin DDS node, small main.
add_library(ifom_oc_core STATIC core/src/occupancy.cpp core/src/interlocking.cpp
                                core/src/startup.cpp)
target_include_directories(ifom_oc_core PUBLIC core/include)
target_link_libraries(ifom_oc_core PUBLIC ifom_core PRIVATE ifom_warnings)

add_library(ifom_oc_node STATIC node/oc_node.cpp)
target_include_directories(ifom_oc_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ifom_oc_node PUBLIC ifom_oc_core ifom_dds PRIVATE ifom_warnings)

add_executable(oc main.cpp)
target_link_libraries(oc PRIVATE ifom_oc_node ifom_warnings)
