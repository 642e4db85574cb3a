# sitewalk_runtime: the inspection runtime both programs run (Qt Core only): localization,
# navigation, the recorder, how inspections begin, the headless simulator mission.
add_library(sitewalk_runtime STATIC
  odometry_history.cpp
  localization.cpp
  navigation.cpp
  nav_motion_driver.cpp
  inspection_setup.cpp
  inspection_map.cpp
  frame_recorder.cpp
  headless_mission.cpp
)
target_include_directories(sitewalk_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sitewalk_runtime PUBLIC sitewalk_ai sitewalk_core sitewalk_robot_sim Qt6::Core
                      nlohmann_json::nlohmann_json)
sitewalk_target_options(sitewalk_runtime)
