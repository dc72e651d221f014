add_executable(bench_execution bench_execution.cc)
target_link_libraries(bench_execution PRIVATE rpd::execution rpd::oracles benchmark::benchmark_main)
target_compile_definitions(bench_execution PRIVATE RPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
