# The two programs: sitewalk-cli (headless) and sitewalk (the Qt Widgets console).
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.hpp @ONLY)
set(_git_hash_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/app/git_hash.cpp)
add_custom_target(sitewalk_git_hash
  BYPRODUCTS ${_git_hash_cpp}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${_git_hash_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteGitHash.cmake
  COMMENT "Reading the git commit for --version"
  VERBATIM)
add_library(sitewalk_app_version STATIC ${_git_hash_cpp})
add_dependencies(sitewalk_app_version sitewalk_git_hash)
target_include_directories(sitewalk_app_version PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
sitewalk_target_options(sitewalk_app_version)

add_subdirectory(common)
add_subdirectory(cli)
if(SITEWALK_BUILD_GUI)
  add_subdirectory(gui)
endif()
