# The planner: from the road model, the route and the observed objects, the MPC's stages.
add_library(clearance_planner STATIC
  polyline.cpp
  lane_change.cpp
  lane_chain.cpp
  overtake.cpp
  random_route.cpp
  route_path.cpp
  prediction.cpp
  path_extent.cpp
  reference_shift.cpp
  safety_speed.cpp
  lateral_reach.cpp
  speed_profile.cpp
  traffic_light.cpp
  crossing_yield.cpp
  stage_builder.cpp
  planner.cpp
)
target_include_directories(clearance_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clearance_planner PUBLIC clearance_controller clearance_common)
