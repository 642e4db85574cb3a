sitewalk_add_gtest(sitewalk_core_slam_tests
  SOURCES synthetic_scene.cpp odometry_test.cpp registration_test.cpp slam_system_test.cpp
          place_and_graph_test.cpp slam_robustness_test.cpp occupancy_grid_test.cpp localization_test.cpp back_end_test.cpp
          trajectory_error_test.cpp hazard_placement_test.cpp
  LIBS sitewalk_core_slam
  TIMEOUT 120)

# LiDAR-alone odometry on the simulator's scene C (in-place turns), and on the Go2's own L1
sitewalk_add_gtest(sitewalk_core_slam_sim_tests
  SOURCES lidar_only_turn_test.cpp lidar_l1_test.cpp
  LIBS sitewalk_core_slam sitewalk_robot_sim
  LABELS integration
  TIMEOUT 180)
