add_executable(bench_dialog review_bench.cc)
target_compile_options(bench_dialog PRIVATE ${RPD_WARNING_FLAGS})
target_link_libraries(bench_dialog PRIVATE rpd::dialog benchmark::benchmark_main)
