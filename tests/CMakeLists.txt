# Three tiers: unit (cores, no DDS), component (one node over in-process DDS on its
# own domain), system (real processes started by the launch scripts).
add_subdirectory(support)

# Each test program of several files is compiled as a few unity translation units (up to
# CMAKE_UNITY_BUILD_BATCH_SIZE files each): the headers (gtest, Eigen, Fast DDS) are
# parsed once per batch instead of once per file. The files of one program therefore
# share one anonymous namespace: what several of them need is defined once in a header
# beside them (tests/README.md). OFF builds every file alone (to find which file a unity
# error comes from).
option(IFOM_UNITY_TESTS "Compile the test programs as unity translation units" ON)
set(CMAKE_UNITY_BUILD ${IFOM_UNITY_TESTS})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

# The test programs themselves compile at -O1 (the code under test is the libraries',
# compiled at the build type's level): 0.78-0.84 of the compile time of -O2 for the
# largest units, no measurable change in their run time (docs/performance.md, "Build
# time"). A Debug build keeps -O0.
add_compile_options($<$<NOT:$<CONFIG:Debug>>:-O1>)

add_subdirectory(unit)
add_subdirectory(component)
add_subdirectory(system)
