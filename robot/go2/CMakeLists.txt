# sitewalk_robot_go2: the real Unitree Go2 over CycloneDDS (Go2DdsLink).
add_subdirectory(idl)

# The PointCloud2 decoder has no DDS in it, so the fuzzer can link it alone.
add_library(sitewalk_robot_go2_cloud STATIC point_cloud2_decoder.cpp)
target_link_libraries(sitewalk_robot_go2_cloud PUBLIC sitewalk_core_types)
sitewalk_target_options(sitewalk_robot_go2_cloud)

add_library(sitewalk_robot_go2 STATIC
  dds_config.cpp dds_participant.cpp go2_api.cpp go2_messages.cpp rpc_table.cpp
  motion_keeper.cpp go2_dds_link.cpp)
target_link_libraries(sitewalk_robot_go2
  PUBLIC sitewalk_robot_link sitewalk_robot_go2_cloud sitewalk_robot_go2_idl sitewalk_core_types CycloneDDS::ddsc
  PRIVATE Qt6::Core nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(sitewalk_robot_go2 PUBLIC ${PROJECT_SOURCE_DIR})
sitewalk_target_options(sitewalk_robot_go2)
