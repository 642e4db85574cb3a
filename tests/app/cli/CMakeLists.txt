# sitewalk-cli as a user runs it: its language, and the Spanish translation files.
sitewalk_add_gtest(sitewalk_cli_language_tests
  SOURCES cli_language_test.cpp
  LIBS Qt6::Core
  TIMEOUT 60)
target_compile_definitions(sitewalk_cli_language_tests PRIVATE SITEWALK_CLI="$<TARGET_FILE:sitewalk-cli>"
                           SITEWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sitewalk_cli_language_tests sitewalk-cli)
