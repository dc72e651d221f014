add_executable(bench_induction bench_induction.cc)
target_compile_options(bench_induction PRIVATE ${RPD_WARNING_FLAGS})
target_link_libraries(bench_induction PRIVATE rpd::induction rpd::oracles benchmark::benchmark_main)
target_compile_definitions(bench_induction PRIVATE RPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
