# The robot's DDS types, compiled from our IDL by idlc into C at build time.
idlc_generate(TARGET sitewalk_go2_idl_gen
  FILES go2_state.idl unitree_api.idl point_cloud2.idl
  DEFAULT_EXTENSIBILITY final)
add_library(sitewalk_robot_go2_idl STATIC)
target_link_libraries(sitewalk_robot_go2_idl PRIVATE sitewalk_go2_idl_gen PUBLIC CycloneDDS::ddsc)
# Consumers include "idl/go2_state.h" etc.
target_include_directories(sitewalk_robot_go2_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/..)
sitewalk_target_options(sitewalk_robot_go2_idl)
