# sitewalk_core_nav: costmaps, global planner, path follower, missions. Plain classes, no threads.
add_library(sitewalk_core_nav STATIC
  costmap.cpp
  inflation.cpp
  global_costmap.cpp
  local_costmap.cpp
  footprint.cpp
  grid_planner.cpp
  path_smoother.cpp
  controller.cpp
  mission.cpp
  mission_json.cpp
  route_recorder.cpp
  recovery.cpp
  mission_executor.cpp
  click_goal.cpp
  frontier.cpp
  occupancy_transform.cpp
)
target_link_libraries(sitewalk_core_nav PUBLIC sitewalk_core_types Eigen3::Eigen
                      PRIVATE nlohmann_json::nlohmann_json)
sitewalk_target_options(sitewalk_core_nav)
