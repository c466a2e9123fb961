# Fuzz targets (the `fuzz` preset: clang, -fsanitize=fuzzer-no-link,address,undefined). Each runs as a ctest
# test for SEAREQ_FUZZ_SECONDS from its checked-in seed corpus (tests/fuzz/corpus/<target>); new inputs it
# finds go to a scratch corpus in the build tree. A crash leaves crash-* in the build directory: turn it into a
# regression test (tests/io/config_test.cpp, tests/apps/*_cli_test.cpp) and add it to the seed corpus.
set(SEAREQ_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz test runs")

add_executable(fuzz_config config_fuzz.cpp)
target_link_libraries(fuzz_config PRIVATE seareq::io)

file(GLOB fuzz_app_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/apps/*.cpp")
list(FILTER fuzz_app_sources EXCLUDE REGEX "/main\\.cpp$")
add_executable(fuzz_cli cli_fuzz.cpp ${fuzz_app_sources})
target_include_directories(fuzz_cli PRIVATE "${PROJECT_SOURCE_DIR}/apps")
target_link_libraries(fuzz_cli PRIVATE seareq::report CLI11::CLI11)
target_compile_definitions(fuzz_cli PRIVATE SEAREQ_VERSION="${PROJECT_VERSION}" SEAREQ_GIT_REVISION="fuzz")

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
