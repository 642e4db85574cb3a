add_library(sitewalk_ai_video STATIC frame_extractor.cpp frame_selector.cpp)
target_link_libraries(sitewalk_ai_video PUBLIC sitewalk_core_store sitewalk_core_types
                      PRIVATE ${OpenCV_LIBS})
sitewalk_target_options(sitewalk_ai_video)
