# The libFuzzer build of rpd's file readers (configured and run by tests/fuzz/run_fuzz.sh; see
# tests/fuzz/README.md). A project of its own, compiled with clang-14: the readers under test are
# compiled once, instrumented (libFuzzer coverage, ASan, UBSan), into one object library that
# every target links; everything else comes uninstrumented from the release build's libraries,
# installed (find_package(rpd)), so that the build costs only these few files.
cmake_minimum_required(VERSION 3.25)
project(rpd_fuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(RPD_SOURCE_DIR "" CACHE PATH "rpd's source tree")
if(NOT EXISTS "${RPD_SOURCE_DIR}/tests/fuzz/fuzz_check.h")
  message(FATAL_ERROR "RPD_SOURCE_DIR must name rpd's source tree")
endif()
find_package(rpd REQUIRED CONFIG)

set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# every reader a target exercises, with what it calls inside its own format
set(readers
    framework/core/error.cc framework/core/yaml_archive.cc framework/core/distribution.cc
    framework/core/safe_path.cc
    framework/trace/trace.cc framework/trace/trace_io.cc framework/trace/bo_kind.cc
    framework/world/world_file.cc framework/world/scenario.cc
    framework/language/term.cc framework/language/condition.cc framework/language/symbolic_state.cc
    framework/language/operator.cc framework/language/text_format.cc
    framework/language/json_format.cc
    framework/analysis/segmenter.cc
    framework/robot/robot_model.cc
    framework/induction/knowledge_base.cc
    framework/experiment/experiment_config.cc
    oracles/scripted_oracle.cc)
list(TRANSFORM readers PREPEND "${RPD_SOURCE_DIR}/")
add_library(rpd_fuzz_readers OBJECT ${readers})
target_compile_options(rpd_fuzz_readers PRIVATE -O1 -g -fsanitize=fuzzer-no-link ${sanitize})
target_include_directories(rpd_fuzz_readers BEFORE PRIVATE "${RPD_SOURCE_DIR}")
target_link_libraries(rpd_fuzz_readers PRIVATE rpd::framework)

# one executable per reader: tests/fuzz/NAME_fuzz.cc
set(RPD_FUZZ_TARGETS plan_parser plan_json trace experiment_config scenario world_file
    oracle_answers kb_index segmenter_model urdf
    CACHE STRING "fuzz targets to build")
foreach(name IN LISTS RPD_FUZZ_TARGETS)
  add_executable(${name}_fuzz "${RPD_SOURCE_DIR}/tests/fuzz/${name}_fuzz.cc"
                              $<TARGET_OBJECTS:rpd_fuzz_readers>)
  target_compile_options(${name}_fuzz PRIVATE -O1 -g -fsanitize=fuzzer-no-link ${sanitize})
  target_include_directories(${name}_fuzz BEFORE PRIVATE "${RPD_SOURCE_DIR}")
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer ${sanitize})
  target_link_libraries(${name}_fuzz PRIVATE rpd::framework)
endforeach()
