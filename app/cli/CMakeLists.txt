# Each subcommand is one file, listed in commands.cpp. The benchmarks are a program of their
# own (bench/, sitewalk-bench).
add_executable(sitewalk-cli
  main.cpp
  cli_text.cpp
  commands.cpp
  cmd_info.cpp
  cmd_paths.cpp
  cmd_export.cpp
  cmd_retrieve.cpp
  cmd_eval.cpp
  cmd_analyze.cpp
  analysis_options.cpp
  cmd_mission.cpp
  cmd_go2.cpp
  cmd_webhook.cpp
  cmd_servers.cpp
  cmd_dataset.cpp
  cmd_slam.cpp
  dataset_text.cpp
  cmd_site.cpp
  cmd_patrol.cpp
)
target_link_libraries(sitewalk-cli PRIVATE sitewalk_runtime sitewalk_ai sitewalk_robot sitewalk_core sitewalk_app_version sitewalk_app_common
                      Qt6::Core Qt6::Network nlohmann_json::nlohmann_json)
sitewalk_target_options(sitewalk-cli)

# The CLI's messages in Spanish (SITEWALK_LANG=es or a Spanish locale), compiled into the
# program's resources under :/i18n/. `update_translations` refreshes the .ts from the sources.
# lupdate looks only in our own headers: following Eigen's and PCL's takes it 15 minutes.
# The webhook's words come from the runtime (the console shows them too): lupdate reads them there;
# the report stage's from ai/stages/analysis_report.cpp.
get_target_property(sitewalk_cli_sources sitewalk-cli SOURCES)
qt_add_translations(sitewalk-cli
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/sitewalk_cli_es.ts
  SOURCES ${sitewalk_cli_sources} ${PROJECT_SOURCE_DIR}/runtime/webhook_config.cpp
          ${PROJECT_SOURCE_DIR}/runtime/webhook_sender.cpp ${PROJECT_SOURCE_DIR}/ai/stages/analysis_report.cpp ${PROJECT_SOURCE_DIR}/runtime/site_summary.cpp
          ${PROJECT_SOURCE_DIR}/ai/serving/server_list.cpp
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  LUPDATE_OPTIONS -no-obsolete -locations none)
install(TARGETS sitewalk-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
