# sitewalk-cli as a user runs it: its language, and the Spanish translation files.
sitewalk_add_gtest(sitewalk_cli_language_tests
  SOURCES cli_language_test.cpp
  LIBS Qt6::Core
  TIMEOUT 60)
target_compile_definitions(sitewalk_cli_language_tests PRIVATE SITEWALK_CLI="$<TARGET_FILE:sitewalk-cli>"
                           SITEWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sitewalk_cli_language_tests sitewalk-cli)

# Hostile option values (nan, inf, out of range) as a user would type them.
sitewalk_add_gtest(sitewalk_cli_options_tests
  SOURCES cli_options_test.cpp
  TIMEOUT 60)
target_compile_definitions(sitewalk_cli_options_tests PRIVATE SITEWALK_CLI="$<TARGET_FILE:sitewalk-cli>")
add_dependencies(sitewalk_cli_options_tests sitewalk-cli)

# `sitewalk-cli analyze` against the fake-ollama program: what it stores for the console.
sitewalk_add_gtest(sitewalk_cli_store_tests
  SOURCES cli_skips_test.cpp
  LIBS sitewalk_core_store Qt6::Core opencv_core opencv_imgproc opencv_videoio
  TIMEOUT 180)
target_include_directories(sitewalk_cli_store_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(sitewalk_cli_store_tests PRIVATE SITEWALK_CLI="$<TARGET_FILE:sitewalk-cli>"
                           SITEWALK_FAKE_OLLAMA="$<TARGET_FILE:fake-ollama>" SITEWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sitewalk_cli_store_tests sitewalk-cli fake-ollama)

# Hostile input files (a folder or a device to import, a store with invalid UTF-8) as a user
# would give them.
sitewalk_add_gtest(sitewalk_cli_input_tests
  SOURCES cli_input_test.cpp
  LIBS sitewalk_core_store SQLite::SQLite3
  TIMEOUT 120)
target_compile_definitions(sitewalk_cli_input_tests PRIVATE SITEWALK_CLI="$<TARGET_FILE:sitewalk-cli>")
add_dependencies(sitewalk_cli_input_tests sitewalk-cli)

# `sitewalk-cli eval` on inspections built by hand: every figure by its JSON name, warnings.
sitewalk_add_gtest(sitewalk_cli_eval_tests
  SOURCES cli_eval_test.cpp
  LIBS sitewalk_core_store Qt6::Core nlohmann_json::nlohmann_json
  TIMEOUT 120)
target_compile_definitions(sitewalk_cli_eval_tests PRIVATE SITEWALK_CLI="$<TARGET_FILE:sitewalk-cli>"
                           SITEWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sitewalk_cli_eval_tests sitewalk-cli)

# `sitewalk-cli webhook` against a receiver on 127.0.0.1 that checks the signatures; a send
# killed in the middle of an attempt.
sitewalk_add_gtest(sitewalk_cli_webhook_tests
  SOURCES cli_webhook_test.cpp
  LIBS sitewalk_core_store Qt6::Core nlohmann_json::nlohmann_json
  TIMEOUT 180)
target_compile_definitions(sitewalk_cli_webhook_tests PRIVATE SITEWALK_CLI="$<TARGET_FILE:sitewalk-cli>")
add_dependencies(sitewalk_cli_webhook_tests sitewalk-cli)

# `sitewalk-cli dataset` then `slam` on a short corridor walk: the same ATE as `sitewalk-bench
# slam --every-sweep`, a PCD folder with TUM poses, and bad sequences (missing files, wrong
# sizes, NaNs, paths out of the folder).
sitewalk_add_gtest(sitewalk_cli_dataset_tests
  SOURCES cli_dataset_test.cpp
  LIBS nlohmann_json::nlohmann_json
  TIMEOUT 180)
target_compile_definitions(sitewalk_cli_dataset_tests PRIVATE SITEWALK_CLI="$<TARGET_FILE:sitewalk-cli>"
                           SITEWALK_BENCH="$<TARGET_FILE:sitewalk-bench>")
add_dependencies(sitewalk_cli_dataset_tests sitewalk-cli sitewalk-bench)

# Three simulated visits of scene A at one site (base, day 2, day 3 overlays) against the
# fake-ollama program: the second visit in the first's frame, the hazard register against the
# overlays' truth, and the register, decisions and site commands as a user runs them.
sitewalk_add_gtest(sitewalk_cli_site_tests
  SOURCES cli_site_test.cpp
  LIBS sitewalk_core_store sitewalk_robot_sim Qt6::Core nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 900)
target_compile_definitions(sitewalk_cli_site_tests PRIVATE SITEWALK_CLI="$<TARGET_FILE:sitewalk-cli>"
                           SITEWALK_FAKE_OLLAMA="$<TARGET_FILE:fake-ollama>" SITEWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sitewalk_cli_site_tests sitewalk-cli fake-ollama)

# A patrol every 10 simulated minutes run three times from the CLI on the simulator, against the
# fake-ollama program: three visits, the register after each, busy and battery skips logged.
sitewalk_add_gtest(sitewalk_cli_patrol_tests
  SOURCES cli_patrol_test.cpp
  LIBS sitewalk_core_store Qt6::Core nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 600)
target_compile_definitions(sitewalk_cli_patrol_tests PRIVATE SITEWALK_CLI="$<TARGET_FILE:sitewalk-cli>"
                           SITEWALK_FAKE_OLLAMA="$<TARGET_FILE:fake-ollama>" SITEWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sitewalk_cli_patrol_tests sitewalk-cli fake-ollama)
