sitewalk_add_gtest(sitewalk_core_nav_tests
  SOURCES costmap_test.cpp planner_test.cpp controller_test.cpp mission_test.cpp executor_test.cpp
  LIBS sitewalk_core_nav
  TIMEOUT 120)
