# ifom_core: configuration structs and loaders, line geometry, the shared vehicle
# resistance model (Eq. 13-20), logging. Plain C++, no DDS header anywhere: every
# process core and every tool may link it.
add_library(ifom_core STATIC
  src/braking.cpp
  src/config.cpp
  src/line_geometry.cpp
  src/line_two_track.cpp
  src/load_controller.cpp
  src/load_line.cpp
  src/load_scenario.cpp
  src/load_speed_curve.cpp
  src/load_supervision.cpp
  src/load_vehicle.cpp
  src/loader_common.cpp
  src/log.cpp
  src/radar_neighbours.cpp
  src/resistance.cpp
  src/param_spec.cpp
  src/safe_distance.cpp
  src/track_following.cpp
  src/yaml_reader.cpp)
target_include_directories(ifom_core PUBLIC include PRIVATE src)
target_link_libraries(ifom_core PRIVATE yaml-cpp ifom_warnings)
set_target_properties(ifom_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
