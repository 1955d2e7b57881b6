# Three tiers: unit (cores, no DDS), component (one node over in-process DDS on its
# own domain), system (real processes started by the launch scripts).
add_subdirectory(support)
add_subdirectory(unit)
add_subdirectory(component)
add_subdirectory(system)
