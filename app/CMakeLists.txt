# The two programs: sitewalk-cli (headless) and sitewalk (the Qt Widgets console).
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.hpp @ONLY)
add_library(sitewalk_app_version INTERFACE)
target_include_directories(sitewalk_app_version INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_subdirectory(common)
add_subdirectory(cli)
if(SITEWALK_BUILD_GUI)
  add_subdirectory(gui)
endif()
