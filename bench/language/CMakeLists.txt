add_executable(bench_language unify_bench.cc text_format_bench.cc)
target_compile_options(bench_language PRIVATE ${RPD_WARNING_FLAGS})
target_link_libraries(bench_language PRIVATE rpd::language benchmark::benchmark_main)
target_compile_definitions(bench_language PRIVATE RPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
