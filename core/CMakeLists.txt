# sitewalk_core: one sub-library per folder, gathered into one target for consumers.
add_library(sitewalk_core INTERFACE)
foreach(part types store slam nav review)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
    target_link_libraries(sitewalk_core INTERFACE sitewalk_core_${part})
  endif()
endforeach()
