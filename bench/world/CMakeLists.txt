# rpd::world benchmarks: relation extraction and space queries on the seed's world and on a
# 12-slot pallet world with 12 cubes.
add_executable(bench_world bench_world.cc)
target_compile_options(bench_world PRIVATE ${RPD_WARNING_FLAGS})
target_link_libraries(bench_world PRIVATE rpd::world benchmark::benchmark_main)
target_compile_definitions(bench_world PRIVATE RPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
