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

# The fuzz build (preset "fuzz", clang): every library the fuzz targets link is instrumented
# for libFuzzer's coverage and checked by the sanitizers; tests/fuzz links the fuzzer itself.
if(SITEWALK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SITEWALK_FUZZ needs clang: use the fuzz preset (cmake --preset fuzz).")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

function(sitewalk_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-deprecated-declarations)
  if(SITEWALK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
