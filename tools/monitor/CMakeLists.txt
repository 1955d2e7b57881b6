# ifom_monitor: the live operator view. Pure core (the fleet table from the latest
# samples, as text), thin DDS part (the monitor's participant and readers), small main.
add_library(ifom_monitor_core STATIC core/src/fleet_view.cpp)
target_include_directories(ifom_monitor_core PUBLIC core/include)
target_link_libraries(ifom_monitor_core PUBLIC ifom_core ifom_ats_core PRIVATE ifom_warnings)

add_library(ifom_monitor_bus STATIC node/monitor_bus.cpp)
target_include_directories(ifom_monitor_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ifom_monitor_bus PUBLIC ifom_monitor_core ifom_dds PRIVATE ifom_warnings)

add_executable(ifom_monitor main.cpp)
target_compile_definitions(ifom_monitor PRIVATE IFOM_QOS_PROFILES="${IFOM_QOS_PROFILES}")
target_link_libraries(ifom_monitor PRIVATE ifom_monitor_bus ifom_cli ifom_warnings)
