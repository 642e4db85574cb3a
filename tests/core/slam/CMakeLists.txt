sitewalk_add_gtest(sitewalk_core_slam_tests
  SOURCES synthetic_scene.cpp odometry_test.cpp
  LIBS sitewalk_core_slam
  TIMEOUT 120)
