# Tests of the real Go2 link: units (decoder, keeper, RPC table, config, IDL identity) and
# loopback DDS tests against the robot twin, in-process and as a separate program.
add_library(sitewalk_go2_twin STATIC go2_twin.cpp)
target_link_libraries(sitewalk_go2_twin PUBLIC sitewalk_robot_go2 PRIVATE opencv_core opencv_imgcodecs)
target_include_directories(sitewalk_go2_twin PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
sitewalk_target_options(sitewalk_go2_twin)

# The twin program: `go2_twin --interface lo --domain 1` plays a Go2 for the console.
add_executable(go2_twin go2_twin_main.cpp)
target_link_libraries(go2_twin PRIVATE sitewalk_go2_twin)
sitewalk_target_options(go2_twin)

sitewalk_add_gtest(sitewalk_robot_go2_tests
  SOURCES point_cloud2_decoder_test.cpp motion_keeper_test.cpp rpc_table_test.cpp
          dds_config_test.cpp idl_type_identity_test.cpp
  LIBS sitewalk_robot_go2
  TIMEOUT 60)

sitewalk_add_gtest(sitewalk_robot_go2_link_tests
  SOURCES go2_dds_link_test.cpp go2_twin_process_test.cpp
  LIBS sitewalk_go2_twin
  LABELS integration
  TIMEOUT 60)
target_compile_definitions(sitewalk_robot_go2_link_tests PRIVATE GO2_TWIN_PATH="$<TARGET_FILE:go2_twin>")
add_dependencies(sitewalk_robot_go2_link_tests go2_twin)
