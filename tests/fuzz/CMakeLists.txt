# Fuzz targets (SEAREQ_FUZZ: clang, -fsanitize=fuzzer-no-link,address,undefined), built by the `asan` preset
# beside the test suite and by the `fuzz` preset alone. Each runs as a ctest test labelled `fuzz` for
# SEAREQ_FUZZ_SECONDS from its checked-in seed corpus (tests/fuzz/corpus/<target>); new inputs it finds go to a
# scratch corpus in the build tree. `ctest --preset fuzz` runs them (the asan test preset leaves them out;
# .ci/run's fuzz stage runs them in the asan build). A finding leaves crash-*, leak-* or timeout-* in the build
# directory: turn it into a regression test of the normal suite (a config: tests/io/config_test.cpp; a command
# line: tests/apps/) and add it to the seed corpus.
set(SEAREQ_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz test runs")

add_executable(fuzz_config config_fuzz.cpp)
target_link_libraries(fuzz_config PRIVATE seareq::io)

add_executable(fuzz_cli cli_fuzz.cpp)
target_link_libraries(fuzz_cli PRIVATE seareq_commands)  # apps/: the commands without main.cpp

foreach(target config cli)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set(scratch "${CMAKE_CURRENT_BINARY_DIR}/corpus-${target}")
  file(MAKE_DIRECTORY "${scratch}")
  add_test(NAME fuzz_${target}
           COMMAND fuzz_${target} -max_total_time=${SEAREQ_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 "${scratch}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(fuzz_${target} PROPERTIES TIMEOUT 600 LABELS fuzz)
endforeach()
