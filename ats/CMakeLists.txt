# ATS: pure core, thin DDS node, small main.
add_library(ifom_ats_core STATIC core/src/ats_core.cpp core/src/capacity_planner.cpp core/src/forecast_schedule.cpp
                                 core/src/mode_decision.cpp core/src/passengers.cpp
                                 core/src/failures.cpp core/src/regrouping.cpp core/src/route_planner.cpp
                                 core/src/service.cpp core/src/service_capacity.cpp
                                 core/src/service_regrouping.cpp
                                 core/src/supervision.cpp)
target_include_directories(ifom_ats_core PUBLIC core/include)
target_link_libraries(ifom_ats_core PUBLIC ifom_core PRIVATE ifom_csv ifom_warnings)

add_library(ifom_ats_node STATIC node/ats_node.cpp)
target_include_directories(ifom_ats_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ifom_ats_node PUBLIC ifom_ats_core ifom_dds PRIVATE ifom_csv ifom_warnings)

add_executable(ats main.cpp)
target_link_libraries(ats PRIVATE ifom_ats_node ifom_warnings)
