# Tests of app/: one subfolder per part, each adding its own GoogleTest executable.
add_subdirectory(cli)
if(SITEWALK_BUILD_GUI)
  add_subdirectory(gui)
  add_subdirectory(review)
endif()
