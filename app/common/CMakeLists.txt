# sitewalk_app_common: what the programs share: where user data lives, the command-line
# programs' language; header only: the load average and the thread CPU clock.
add_library(sitewalk_app_common STATIC user_paths.cpp program_language.cpp)
target_include_directories(sitewalk_app_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sitewalk_app_common PUBLIC Qt6::Core)
sitewalk_target_options(sitewalk_app_common)
