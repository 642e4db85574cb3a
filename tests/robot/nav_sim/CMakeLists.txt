# Navigation in the simulator: core/nav driving robot/sim's SimWorld, faster than real time.
sitewalk_add_gtest(sitewalk_robot_nav_sim_tests
  SOURCES nav_sim_harness.cpp nav_sim_test.cpp nav_driver_test.cpp nav_cli_test.cpp
  LIBS sitewalk_runtime sitewalk_core_nav sitewalk_core_slam sitewalk_robot_sim nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 600)
