# The thin DDS node and the small main of the vehicle plant.
add_library(ifom_plant_node STATIC node/plant_node.cpp node/recorder.cpp)
target_include_directories(ifom_plant_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                  ${CMAKE_CURRENT_SOURCE_DIR}/node)
target_link_libraries(ifom_plant_node PUBLIC ifom_plant_core ifom_dds PRIVATE ifom_csv ifom_warnings)

add_executable(vehicle_plant main.cpp)
target_link_libraries(vehicle_plant PRIVATE ifom_plant_node ifom_warnings)
