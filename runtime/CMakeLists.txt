# sitewalk_runtime: the inspection runtime both programs run (Qt Core; Qt Network for the
# webhook): localization, navigation, the recorder, how inspections begin, the headless
# simulator mission, the live inspection's worker threads (LiveRuntime and its workers) the
# console drives, and the webhook's delivery.
set(CMAKE_AUTOMOC ON)
add_library(sitewalk_runtime STATIC
  odometry_history.cpp
  localization.cpp
  navigation.cpp
  nav_motion_driver.cpp
  inspection_setup.cpp
  inspection_map.cpp
  frame_recorder.cpp
  headless_mission.cpp
  site_visit.cpp
  site_summary.cpp site_summary.hpp
  scene_route.cpp scene_route.hpp
  frame_source.hpp
  robot_camera_source.cpp robot_camera_source.hpp
  video_file_source.cpp video_file_source.hpp
  verdict.cpp verdict.hpp
  worker_threads.cpp worker_threads.hpp
  autonomy_worker.cpp autonomy_worker.hpp
  mission_worker.cpp mission_worker.hpp
  robot_worker.cpp robot_worker.hpp
  ai_worker.cpp ai_worker.hpp
  live_runtime.cpp live_runtime.hpp foxglove_slot.hpp
  webhook_config.cpp webhook_config.hpp
  webhook_sender.cpp webhook_sender.hpp
)
target_include_directories(sitewalk_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sitewalk_runtime PUBLIC sitewalk_ai sitewalk_core sitewalk_robot_sim Qt6::Core Qt6::Concurrent Qt6::Network
                      nlohmann_json::nlohmann_json)
sitewalk_target_options(sitewalk_runtime)
