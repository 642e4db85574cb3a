# sitewalk_robot_link: the one interface to a robot (RobotLink) and its shared helpers
# (clampToLimits, toString), which SimLink and Go2DdsLink implement.
add_library(sitewalk_robot_link STATIC robot_link.cpp)
target_include_directories(sitewalk_robot_link PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sitewalk_robot_link PUBLIC sitewalk_core_types Eigen3::Eigen)
sitewalk_target_options(sitewalk_robot_link)
