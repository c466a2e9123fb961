file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
if(bench_sources)
  add_executable(seareq_bench ${bench_sources})
  target_link_libraries(seareq_bench PRIVATE seareq::report benchmark::benchmark_main)
  # design_bench.cpp runs examples/leg-design.toml as shipped.
  target_compile_definitions(seareq_bench PRIVATE SEAREQ_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  seareq_warnings(seareq_bench)
endif()

# The accuracy study that chose the production tolerances (bench/README.md); a plain program, not a benchmark.
add_executable(seareq_accuracy accuracy_study.cpp)
target_link_libraries(seareq_accuracy PRIVATE seareq::study)
seareq_warnings(seareq_accuracy)
