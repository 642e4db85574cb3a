# sitewalk-bench as a user runs it: the list of benchmarks, their options and usage errors in
# English and Spanish, and two quick benchmarks' JSON figures.
sitewalk_add_gtest(sitewalk_bench_program_tests
  SOURCES bench_program_test.cpp
  LIBS Qt6::Core nlohmann_json::nlohmann_json
  TIMEOUT 120)
target_compile_definitions(sitewalk_bench_program_tests PRIVATE SITEWALK_BENCH="$<TARGET_FILE:sitewalk-bench>")
add_dependencies(sitewalk_bench_program_tests sitewalk-bench)
