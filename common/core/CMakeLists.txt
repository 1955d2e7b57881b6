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
  src/load_service.cpp
  src/load_speed_curve.cpp
  src/load_supervision.cpp
  src/load_v2v_channel.cpp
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
target_link_libraries(ifom_core PRIVATE yaml-cpp ifom_csv ifom_warnings)
set_target_properties(ifom_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ifom_tap: the tap files of a recording (ifom/common/tap.hpp): written by the nodes'
# writers, merged by ifom_record. Plain C++, no DDS.
add_library(ifom_tap STATIC src/tap.cpp)
target_include_directories(ifom_tap PUBLIC include)
target_link_libraries(ifom_tap PRIVATE ifom_warnings)
set_target_properties(ifom_tap PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ifom_cli: the command line of every program on CLI11 (shared options, strict numbers,
# exit statuses). Plain C++, no DDS.
add_library(ifom_cli STATIC src/cli.cpp)
target_include_directories(ifom_cli PUBLIC include)
target_link_libraries(ifom_cli PUBLIC CLI11::CLI11 PRIVATE ifom_warnings)
target_compile_definitions(ifom_cli PRIVATE IFOM_VERSION="${PROJECT_VERSION}")

# ifom_json: JSON documents on nlohmann/json with fixed decimals and a chosen layout.
add_library(ifom_json STATIC src/json.cpp)
target_include_directories(ifom_json PUBLIC include)
target_link_libraries(ifom_json PUBLIC nlohmann_json::nlohmann_json PRIVATE ifom_warnings)

# ifom_csv: the CSV files written and read (quoting, header checks, line numbers), and
# the column names of the records (operation_records.hpp, vehicle_records.hpp).
add_library(ifom_csv STATIC src/csv.cpp)
target_include_directories(ifom_csv PUBLIC include)
target_link_libraries(ifom_csv PRIVATE ifom_warnings)
set_target_properties(ifom_csv PROPERTIES POSITION_INDEPENDENT_CODE ON)
