sitewalk_add_gtest(sitewalk_ai_stages_tests
  SOURCES reply_parsing_test.cpp prompt_template_test.cpp temporal_fusion_test.cpp report_renderer_test.cpp
  LIBS sitewalk_ai_stages
  TIMEOUT 60)

sitewalk_add_gtest(sitewalk_ai_pipeline_tests
  SOURCES pipeline_fixture.cpp pipeline_test.cpp pipeline_failure_test.cpp
  LIBS sitewalk_ai_stages sitewalk_ai_retrieval sitewalk_test_fake_ollama opencv_core opencv_imgcodecs
  TIMEOUT 120)
target_include_directories(sitewalk_ai_pipeline_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
