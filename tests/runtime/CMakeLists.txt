# Tests of runtime/: localization, navigation and the recorder as both programs run them.
sitewalk_add_gtest(sitewalk_runtime_tests
  SOURCES odometry_history_test.cpp autonomy_test.cpp frame_recorder_test.cpp
  LIBS sitewalk_runtime)

# Scene A walked headless as the CLI does it (needs X for the simulated camera: xvfb-run).
sitewalk_add_gtest(sitewalk_runtime_mission_tests
  SOURCES headless_mission_test.cpp
  LIBS sitewalk_runtime
  LABELS integration
  TIMEOUT 600)
