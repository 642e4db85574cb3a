# One GoogleTest executable per library, named after it; tests named after behaviour.
include(GoogleTest)

# sitewalk_add_gtest(<name> SOURCES ... LIBS ... [LABELS ...] [TIMEOUT s])
function(sitewalk_add_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SITEWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SITEWALK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  sitewalk_target_options(${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}"
    # One variable per property: a ';' inside ENVIRONMENT would split the property list here.
    ENVIRONMENT "SITEWALK_DATA_DIR=${PROJECT_SOURCE_DIR}"
    ENVIRONMENT_MODIFICATION "SITEWALK_BINARY_DIR=set:${PROJECT_BINARY_DIR}")
endfunction()

add_subdirectory(core)
add_subdirectory(robot)
add_subdirectory(ai)
add_subdirectory(runtime)
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(packaging)
add_subdirectory(fuzz)

# No binary may load Qt 5 (Debian's VTK Qt module and PCL's visualisation pull it in).
set(_sitewalk_binaries $<TARGET_FILE:sitewalk-cli> $<TARGET_FILE:sitewalk-bench>)
if(SITEWALK_BUILD_GUI)
  list(APPEND _sitewalk_binaries $<TARGET_FILE:sitewalk>)
endif()
add_test(NAME no_binary_loads_qt5
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_no_qt5.sh ${_sitewalk_binaries})
set_tests_properties(no_binary_loads_qt5 PROPERTIES LABELS "unit;packaging")
