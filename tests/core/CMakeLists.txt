sitewalk_add_gtest(sitewalk_core_types_tests SOURCES types/pose_test.cpp types/camera_model_test.cpp types/secret_file_test.cpp LIBS sitewalk_core_types)
sitewalk_add_gtest(sitewalk_core_store_tests
  SOURCES store/inspection_store_test.cpp store/inspection_store_upgrade_test.cpp store/crash_test.cpp store/bad_input_test.cpp store/vocabulary_test.cpp store/inside_folder_test.cpp store/wal_test.cpp store/site_store_test.cpp
  LIBS sitewalk_core_store sitewalk_core_review SQLite::SQLite3)
add_subdirectory(schedule)
add_subdirectory(slam)
add_subdirectory(nav)
add_subdirectory(review)
