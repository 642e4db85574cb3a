# sitewalk_robot: the RobotLink interface, the simulated Go2 (sim/) and the real one (go2/).
add_library(sitewalk_robot STATIC link/robot_link.cpp)
target_link_libraries(sitewalk_robot PUBLIC sitewalk_core)
sitewalk_target_options(sitewalk_robot)
sitewalk_add_parts(sitewalk_robot PUBLIC sim go2)
