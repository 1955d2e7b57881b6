# The benchmark program (docs/performance.md): not a test, run by hand.
add_executable(ifom_bench ifom_bench.cpp)
target_link_libraries(ifom_bench PRIVATE ifom_dds ifom_plant_core ifom_cli ifom_csv ifom_warnings)
target_compile_definitions(ifom_bench PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              IFOM_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(ifom_bench ifom_pingpong ats oc vobc vehicle_plant ifom_validate)
