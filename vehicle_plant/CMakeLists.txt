# Vehicle plant: the physics of one vehicle and what it senses.
#
# ifom_plant_core is the pure core (no DDS): longitudinal dynamics with the running
# resistance of Eq. 13-22 (the shared model of ifom_core, ifom/common/resistance.hpp),
# traction and brake characteristics, the power system, the CVODE integration and the
# sensors. The DDS node owns one LongitudinalPlant.

add_library(ifom_plant_core STATIC
  core/src/traction.cpp
  core/src/brake.cpp
  core/src/power.cpp
  core/src/longitudinal_model.cpp
  core/src/cvode_integrator.cpp
  core/src/plant.cpp
  core/src/sensors.cpp
  core/src/roughness.cpp
)
target_include_directories(ifom_plant_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core/include)
target_link_libraries(ifom_plant_core
  PUBLIC ifom_core
  # Adams with the fixed-point nonlinear solver: the solver ships inside libsundials_cvode.
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial ifom_warnings)
set_target_properties(ifom_plant_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# DDS node and executable: added by the lead
include(${CMAKE_CURRENT_SOURCE_DIR}/node/node.cmake)
