# sitewalk_ai_serving: several model servers behind one call, with routing and fail-over.
add_library(sitewalk_ai_serving STATIC
  endpoint_pool.cpp
  server_list.cpp
  stage_pools.cpp
)
target_include_directories(sitewalk_ai_serving PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sitewalk_ai_serving PUBLIC sitewalk_ai_ollama sitewalk_core_types sitewalk_core_store Qt6::Core nlohmann_json::nlohmann_json)
set_target_properties(sitewalk_ai_serving PROPERTIES AUTOMOC ON)
sitewalk_target_options(sitewalk_ai_serving)
