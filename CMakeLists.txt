cmake_minimum_required(VERSION 3.25)
project(SiteWalk VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Autonomous construction-site safety inspection console for the Unitree Go2")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(SITEWALK_WERROR "Treat warnings as errors" OFF)
option(SITEWALK_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(SITEWALK_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SITEWALK_BUILD_GUI "Build the Qt Widgets console" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SitewalkOptions)
include(SitewalkDependencies)
include(GNUInstallDirs)

# Where the installed program finds its data (resources/, regulations/, translations/).
set(SITEWALK_DATA_SUBDIR "${CMAKE_INSTALL_DATADIR}/sitewalk")

execute_process(COMMAND git rev-parse --short=10 HEAD
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE SITEWALK_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT SITEWALK_GIT_HASH)
  set(SITEWALK_GIT_HASH "unknown")
endif()

enable_testing()

# The libraries (core; robot and ai on core), the programs (app/, bench/), their tests.
add_subdirectory(core)
add_subdirectory(robot)
add_subdirectory(ai)
add_subdirectory(runtime)
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(tests)
add_subdirectory(packaging)
