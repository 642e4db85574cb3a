# sitewalk-bench as a user runs it: the list of benchmarks, their options and usage errors in
# English and Spanish, and two quick benchmarks' JSON figures.
sitewalk_add_gtest(sitewalk_bench_program_tests
  SOURCES bench_program_test.cpp
  LIBS Qt6::Core nlohmann_json::nlohmann_json
  TIMEOUT 120)
target_compile_definitions(sitewalk_bench_program_tests PRIVATE SITEWALK_BENCH="$<TARGET_FILE:sitewalk-bench>")
add_dependencies(sitewalk_bench_program_tests sitewalk-bench)

# The pool benchmark's kill-one run as a check of correctness, not speed: one of three fake
# servers is killed a third of the way in and every frame must still get its verdict (the
# bench exits 1 otherwise).
add_test(NAME sitewalk_bench_pipeline_kill_one
         COMMAND sitewalk-bench pipeline --json --in-flight none --scene none --servers none
                 --kill-one-servers 3 --server-frames 12 --call-ms 100)
set_tests_properties(sitewalk_bench_pipeline_kill_one PROPERTIES TIMEOUT 120 LABELS integration
                     ENVIRONMENT "SITEWALK_FAKE_OLLAMA=$<TARGET_FILE:fake-ollama>")
