# Three tiers: unit (cores, no DDS), component (one node over in-process DDS on its
# own domain), system (real processes started by the launch scripts).
add_subdirectory(support)

# Each test program of several files is compiled as a few unity translation units
# (IFOM_UNITY_BUILD, the top CMakeLists.txt): what several of its files need is defined
# once in a header beside them (tests/README.md).

# The test programs themselves compile at -O1 (the code under test is the libraries',
# compiled at the build type's level): 0.78-0.84 of the compile time of -O2 for the
# largest units, no measurable change in their run time (docs/performance.md, "Build
# time"). A Debug build keeps -O0.
add_compile_options($<$<NOT:$<CONFIG:Debug>>:-O1>)

add_subdirectory(unit)
add_subdirectory(component)
add_subdirectory(system)
