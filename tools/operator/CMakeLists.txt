# ifom_forecast: an operator's passenger-flow forecast into a running simulation.
add_executable(ifom_forecast ifom_forecast.cpp)
target_compile_definitions(ifom_forecast PRIVATE IFOM_QOS_PROFILES="${IFOM_QOS_PROFILES}")
target_link_libraries(ifom_forecast PRIVATE ifom_ats_core ifom_dds ifom_cli ifom_warnings)
