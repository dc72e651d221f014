# rpd::robot benchmarks: kinematics and IK in ns per call; simulated seconds per wall second of
# the free arm and of resolved-rate teleoperation per integrator, with tracking error against a
# tight-tolerance reference run (README.md in framework/robot quotes the results).
add_executable(bench_robot bench_robot.cc)
target_compile_options(bench_robot PRIVATE ${RPD_WARNING_FLAGS})
target_link_libraries(bench_robot PRIVATE rpd::robot benchmark::benchmark_main)
target_compile_definitions(bench_robot PRIVATE RPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
