add_library(sitewalk_ai_retrieval STATIC
  citation.cpp clause.cpp regulation_markdown.cpp corpus.cpp synonyms.cpp tokenizer.cpp
  bm25_index.cpp rank_fusion.cpp embedding_index.cpp retriever.cpp query_set.cpp)
target_link_libraries(sitewalk_ai_retrieval PUBLIC sitewalk_core_types sitewalk_core_store
                      PRIVATE nlohmann_json::nlohmann_json)
sitewalk_target_options(sitewalk_ai_retrieval)
