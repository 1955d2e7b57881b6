# VOBC, vehicle on-board controller: one per vehicle.
#
# ifom_vobc_core is the pure core (no DDS): speed supervision (protection), the driving
# function (speed curve or ATO, precise station stop, dwell) and the state machine that
# owns them. The DDS node owns one Vobc and calls update() once per control period.

add_library(ifom_vobc_core STATIC
  core/src/braking_curve.cpp
  core/src/command_schedule.cpp
  core/src/driving.cpp
  core/src/follower.cpp
  core/src/follower_law.cpp
  core/src/protection.cpp
  core/src/v2v_channel.cpp
  core/src/vobc.cpp
)
target_include_directories(ifom_vobc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core/include)
target_link_libraries(ifom_vobc_core PUBLIC ifom_core PRIVATE ifom_warnings)
set_target_properties(ifom_vobc_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# DDS node and executable
include(${CMAKE_CURRENT_SOURCE_DIR}/node/node.cmake)
