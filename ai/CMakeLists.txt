# sitewalk_ai: one sub-library per folder (ollama, retrieval, stages, eval, video),
# gathered into one target for consumers.
add_library(sitewalk_ai STATIC version.cpp)
target_link_libraries(sitewalk_ai PUBLIC sitewalk_core Qt6::Core Qt6::Network nlohmann_json::nlohmann_json)
sitewalk_target_options(sitewalk_ai)
sitewalk_add_parts(sitewalk_ai PUBLIC ollama retrieval stages eval video)
