# Each subcommand is one file, listed in commands.cpp.
add_executable(sitewalk-cli
  main.cpp
  commands.cpp
  cmd_info.cpp
  bench.cpp
  cmd_paths.cpp
  cmd_export.cpp
  bench_export.cpp
  cmd_retrieve.cpp
  cmd_eval.cpp
  bench_retrieval.cpp
  bench_selection.cpp
  bench_plan.cpp
  nav_motion_driver.cpp
  bench_slam.cpp
  bench_slam_backend.cpp
  cmd_analyze.cpp
  analysis_options.cpp
  bench_pipeline.cpp
  cmd_mission.cpp
  bench_sim.cpp
  cmd_go2.cpp
  bench_go2.cpp
)
target_link_libraries(sitewalk-cli PRIVATE sitewalk_ai sitewalk_robot sitewalk_core sitewalk_app_version sitewalk_app_common
                      Qt6::Core Qt6::Network nlohmann_json::nlohmann_json)
target_link_libraries(sitewalk-cli PRIVATE sitewalk::pcl_registration sitewalk::pcl_filters sitewalk::pcl_search
                      sitewalk::pcl_kdtree sitewalk::pcl_common)
target_link_libraries(sitewalk-cli PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)  # bench pipeline frames
sitewalk_target_options(sitewalk-cli)
install(TARGETS sitewalk-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
