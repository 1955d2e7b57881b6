# Fuzz targets (fuzz_target.hpp): the scenario loader and the forecast schedule parser.
# With IFOM_FUZZ=ON (clang, tools/fuzz/run_fuzz.sh) each is a libFuzzer program under
# AddressSanitizer and UndefinedBehaviorSanitizer; otherwise each is a replay program
# (replay_main.cpp) that the test suite runs on the committed corpus (corpus/<target>/).
# The forecast target compiles the two sources it needs, not the whole ATS core, so the
# fuzz build stays small.
set(IFOM_FUZZ_FORECAST_SOURCES fuzz_forecast_schedule.cpp
                               ${PROJECT_SOURCE_DIR}/ats/core/src/forecast_schedule.cpp
                               ${PROJECT_SOURCE_DIR}/ats/core/src/mode_decision.cpp)

function(ifom_fuzz_target name)
  if(IFOM_FUZZ)
    set(target ifom_fuzz_${name})
    add_executable(${target} ${ARGN})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target ifom_fuzz_${name}_replay)
    add_executable(${target} replay_main.cpp ${ARGN})
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/ats/core/include)
  target_link_libraries(${target} PRIVATE ifom_core ifom_csv ifom_warnings)
  target_compile_definitions(${target} PRIVATE IFOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

ifom_fuzz_target(scenario fuzz_scenario.cpp)
ifom_fuzz_target(forecast_schedule ${IFOM_FUZZ_FORECAST_SOURCES})
