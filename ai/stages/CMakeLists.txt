# sitewalk_ai_stages: the four AI stages (B1-B4), their prompts, parsing and the analysis queue.
add_library(sitewalk_ai_stages STATIC
  prompt_template.cpp
  reply_parsing.cpp
  stage_settings.cpp
  stage_requests.cpp
  token_budget.cpp
  temporal_fusion.cpp
  hazard_instances.cpp
  observation_places.cpp
  report_renderer.cpp
  analysis_pipeline.cpp
  analysis_report.cpp
  analysis_session.cpp
  ollama_embedder.cpp
)
target_include_directories(sitewalk_ai_stages PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sitewalk_ai_stages PUBLIC sitewalk_ai_ollama sitewalk_ai_serving sitewalk_ai_retrieval sitewalk_ai_video
                      sitewalk_core_store sitewalk_core_types sitewalk_core_review sitewalk_core_slam
                      Qt6::Core nlohmann_json::nlohmann_json)
set_target_properties(sitewalk_ai_stages PROPERTIES AUTOMOC ON)
sitewalk_target_options(sitewalk_ai_stages)
