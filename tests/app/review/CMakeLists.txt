# The findings editor (ReviewPanel) driven like an inspector would, offscreen.
sitewalk_add_gtest(sitewalk_review_panel_tests
  SOURCES review_panel_test.cpp ${PROJECT_SOURCE_DIR}/tests/core/review/review_fixture.cpp
  LIBS sitewalk_gui sitewalk_core_review Qt6::Test opencv_core opencv_imgcodecs
  TIMEOUT 120)
target_include_directories(sitewalk_review_panel_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core/review)

# sitewalk-cli export / import as a user runs them.
sitewalk_add_gtest(sitewalk_cli_export_tests
  SOURCES cli_export_test.cpp ${PROJECT_SOURCE_DIR}/tests/core/review/review_fixture.cpp
  LIBS sitewalk_core_review opencv_core opencv_imgcodecs
  LABELS integration
  TIMEOUT 120)
target_include_directories(sitewalk_cli_export_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core/review)
target_compile_definitions(sitewalk_cli_export_tests PRIVATE SITEWALK_CLI="$<TARGET_FILE:sitewalk-cli>")
add_dependencies(sitewalk_cli_export_tests sitewalk-cli)
