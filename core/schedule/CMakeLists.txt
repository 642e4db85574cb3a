# Patrol schedules: plain C++ (the process's time zone through the C library), no Qt.
add_library(sitewalk_core_schedule STATIC patrol_schedule.cpp)
target_include_directories(sitewalk_core_schedule PUBLIC ${PROJECT_SOURCE_DIR})
sitewalk_target_options(sitewalk_core_schedule)
