# Shared compile options for every SiteWalk target: call sitewalk_target_options(<target>).
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(SITEWALK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

function(sitewalk_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-deprecated-declarations)
  if(SITEWALK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Adds each listed sub-folder that has a CMakeLists.txt and links its library
# (<target>_<part>) into the gathering target with `scope` (PUBLIC or INTERFACE),
# e.g. sitewalk_core -> sitewalk_core_store.
function(sitewalk_add_parts target scope)
  foreach(part ${ARGN})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
      add_subdirectory(${part})
      target_link_libraries(${target} ${scope} ${target}_${part})
    endif()
  endforeach()
endfunction()

# Adds every sub-folder of the current folder that has a CMakeLists.txt (test trees).
function(sitewalk_add_all_subdirectories)
  file(GLOB _parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(part ${_parts})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
      add_subdirectory(${part})
    endif()
  endforeach()
endfunction()
