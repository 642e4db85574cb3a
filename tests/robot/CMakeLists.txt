# Tests of robot/: one subfolder per part, each adding its own GoogleTest executable.
add_subdirectory(sim)
add_subdirectory(go2)
add_subdirectory(nav_sim)
