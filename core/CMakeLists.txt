# sitewalk_core: one library per folder, gathered into one target for consumers.
add_subdirectory(types)
add_subdirectory(schedule)
add_subdirectory(store)
add_subdirectory(slam)
add_subdirectory(dataset)
add_subdirectory(nav)
add_subdirectory(review)
add_library(sitewalk_core INTERFACE)
target_link_libraries(sitewalk_core INTERFACE sitewalk_core_types sitewalk_core_schedule sitewalk_core_store sitewalk_core_slam sitewalk_core_dataset
                      sitewalk_core_nav sitewalk_core_review)
