# Benchmarks of rpd::demo: demonstrations per second (paper_case, novice, one thread) and the
# simulated-to-wall time ratio.
add_executable(bench_demo demonstrator_bench.cc)
target_link_libraries(bench_demo PRIVATE rpd::demo benchmark::benchmark_main)
target_compile_definitions(bench_demo PRIVATE RPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
