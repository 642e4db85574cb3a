# The robot side: the RobotLink interface (link/), the simulated Go2 on simulated sites (sim/)
# and the real one over CycloneDDS (go2/). sim and go2 each depend on link only;
# sitewalk_robot gathers the three for the programs.
add_subdirectory(link)
add_subdirectory(sim)
add_subdirectory(go2)
add_library(sitewalk_robot INTERFACE)
target_link_libraries(sitewalk_robot INTERFACE sitewalk_robot_link sitewalk_robot_sim sitewalk_robot_go2)
