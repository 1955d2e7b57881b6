# Vehicle plant: the physics of one vehicle and what it senses.
#
# ifom_plant_core is the pure core (no DDS): longitudinal dynamics with the running
# resistance of Eq. 13-22 (the shared model of ifom_core, ifom/common/resistance.hpp),
# traction and brake characteristics, the power system, the CVODE integration and the
# sensors, and the 12-DOF multibody model (wheel loads, overturning coefficient) on the
# ISO 8608 running surface. The DDS node owns one VehiclePlant (both models).

add_library(ifom_plant_core STATIC
  core/src/traction.cpp
  core/src/brake.cpp
  core/src/power.cpp
  core/src/longitudinal_model.cpp
  core/src/cvode_integrator.cpp
  core/src/plant.cpp
  core/src/sensors.cpp
  core/src/roughness.cpp
  core/src/running_surface.cpp
  core/src/multibody_model.cpp
  core/src/multibody_excitation.cpp
  core/src/multibody_integrator.cpp
  core/src/multibody_stepper.cpp
  core/src/multibody_plant.cpp
)
target_include_directories(ifom_plant_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core/include)
target_link_libraries(ifom_plant_core
  PUBLIC ifom_core Eigen3::Eigen
  # Longitudinal: Adams with the fixed-point nonlinear solver (inside libsundials_cvode);
  # multibody: exact discretisation (Eigen); its reference for the tests, BDF with Newton
  # on the dense direct linear solver.
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense
          ifom_warnings)
set_target_properties(ifom_plant_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Built alone, not in a unity batch: its Impl holds a type of its anonymous namespace,
# which GCC flags (-Wsubobject-linkage) in any file but the compiled one.
set_source_files_properties(core/src/multibody_integrator.cpp PROPERTIES
                            SKIP_UNITY_BUILD_INCLUSION ON)

# The DDS node and the executable.
include(${CMAKE_CURRENT_SOURCE_DIR}/node/node.cmake)
