# Three tiers: unit (cores, no DDS), component (one node over in-process DDS on its
# own domain), system (real processes started by the launch scripts).
add_subdirectory(support)
add_subdirectory(unit)
add_subdirectory(component)
add_subdirectory(system)

# Every test program that links GoogleTest parses <gtest/gtest.h> once, as a precompiled
# header of its own, instead of once per source file (docs/performance.md, "Build time").
# Programs added anywhere under tests/ get it without a line of their own. With ccache,
# set `sloppiness = pch_defines,time_macros` (CONTRIBUTING note in docs/performance.md).
function(ifom_precompile_gtest dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    get_target_property(libraries ${target} LINK_LIBRARIES)
    if(type STREQUAL "EXECUTABLE" AND libraries MATCHES "GTest::")
      target_precompile_headers(${target} PRIVATE <gtest/gtest.h>)
    endif()
  endforeach()
  get_property(subdirectories DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    ifom_precompile_gtest(${subdirectory})
  endforeach()
endfunction()
ifom_precompile_gtest(${CMAKE_CURRENT_SOURCE_DIR})
