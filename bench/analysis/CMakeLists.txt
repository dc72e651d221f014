add_executable(bench_analysis analysis_bench.cc)
target_compile_options(bench_analysis PRIVATE ${RPD_WARNING_FLAGS})
target_link_libraries(bench_analysis PRIVATE rpd::analysis benchmark::benchmark)
