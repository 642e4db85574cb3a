# Run at build time (not configure time), so `--version` names the commit that was built.
# Usage: cmake -DSOURCE_DIR=<repo> -DOUTPUT=<file.cpp> -P WriteGitHash.cmake
# The output is rewritten only when the hash changes, so an unchanged tree rebuilds nothing.
execute_process(COMMAND git rev-parse --short=10 HEAD
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE hash OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0 OR NOT hash)
  set(hash "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD --
                  WORKING_DIRECTORY ${SOURCE_DIR}
                  RESULT_VARIABLE dirty ERROR_QUIET)
  if(NOT dirty EQUAL 0)
    string(APPEND hash "-modified")
  endif()
endif()
set(content "// Written by cmake/WriteGitHash.cmake at build time. Do not edit.
#include \"app/version.hpp\"
namespace sitewalk::app {
const char* const kGitHash = \"${hash}\";
}  // namespace sitewalk::app
")
set(old "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL content)
  file(WRITE ${OUTPUT} "${content}")
endif()
