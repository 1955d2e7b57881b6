# The thin DDS node and the small main of the VOBC.
add_library(ifom_vobc_node STATIC node/vobc_node.cpp)
target_include_directories(ifom_vobc_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ifom_vobc_node PUBLIC ifom_vobc_core ifom_dds PRIVATE ifom_oc_core ifom_warnings)

add_executable(vobc main.cpp)
target_link_libraries(vobc PRIVATE ifom_vobc_node ifom_warnings)
