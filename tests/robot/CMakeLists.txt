# Tests of robot/: one subfolder per part, each adding its own GoogleTest executable.
sitewalk_add_all_subdirectories()
