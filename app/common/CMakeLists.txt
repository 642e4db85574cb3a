add_library(sitewalk_app_common STATIC user_paths.cpp)
target_include_directories(sitewalk_app_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sitewalk_app_common PUBLIC Qt6::Core)
sitewalk_target_options(sitewalk_app_common)
