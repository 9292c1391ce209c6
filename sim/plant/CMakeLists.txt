# The simulated car (docs/architecture.md): the plant interface, the kinematic and dynamic
# single-track plants, the steering actuator and the longitudinal dynamics. No SUMO.
add_library(clearance_plant STATIC
  actuator_dynamics.cpp
  longitudinal_dynamics.cpp
  kinematic_plant.cpp
  dynamic_bicycle.cpp
  plant_config.cpp
  curvature_step.cpp
)
target_include_directories(clearance_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clearance_plant PUBLIC clearance_controller clearance_common)
