sitewalk_add_gtest(sitewalk_ai_stages_tests
  SOURCES reply_parsing_test.cpp prompt_template_test.cpp temporal_fusion_test.cpp report_renderer_test.cpp
          hazard_instances_test.cpp token_budget_test.cpp schema_order_test.cpp report_requests_test.cpp
  LIBS sitewalk_ai_stages
  TIMEOUT 60)

sitewalk_add_gtest(sitewalk_ai_pipeline_tests
  SOURCES pipeline_fixture.cpp pipeline_test.cpp pipeline_failure_test.cpp pipeline_budget_test.cpp ollama_embedder_test.cpp
          analysis_session_test.cpp pipeline_pool_test.cpp
  LIBS sitewalk_ai_stages sitewalk_test_fake_ollama opencv_core opencv_imgcodecs
  TIMEOUT 120)
target_include_directories(sitewalk_ai_pipeline_tests PRIVATE ${OpenCV_INCLUDE_DIRS})

# sitewalk-cli analyze against the fake-ollama program (both as processes).
sitewalk_add_gtest(sitewalk_ai_cli_tests
  SOURCES cli_analyze_test.cpp cli_mission_test.cpp cli_record_test.cpp
  LIBS sitewalk_core_store sitewalk_core_review Qt6::Core opencv_core opencv_imgproc opencv_videoio
  LABELS integration
  TIMEOUT 900)
target_include_directories(sitewalk_ai_cli_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
add_dependencies(sitewalk_ai_cli_tests sitewalk-cli fake-ollama)

# sitewalk-cli mission --servers FILE on a pool of both protocols, with an API key (issue #25).
sitewalk_add_gtest(sitewalk_ai_cli_pool_tests
  SOURCES cli_pool_test.cpp
  LIBS sitewalk_core_store Qt6::Core nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 180)
add_dependencies(sitewalk_ai_cli_pool_tests sitewalk-cli fake-ollama)
