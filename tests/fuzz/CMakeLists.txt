# Every fuzz target as a CTest test in the normal build: its seed corpus (seeds.txt,
# corpus/TARGET/) and its regression inputs (regressions/TARGET/) replayed through the target's
# checks by fuzz_replay.cc. The libFuzzer build itself is tests/fuzz/clang (run_fuzz.sh).
set(_targets plan_parser=rpd::language plan_json=rpd::language trace=rpd::trace
    experiment_config=rpd::experiment scenario=rpd::world world_file=rpd::world
    oracle_answers=rpd::oracles kb_index=rpd::induction segmenter_model=rpd::analysis
    urdf=rpd::robot)
file(STRINGS seeds.txt _seed_lines REGEX "^[a-z_]+ ")
foreach(entry IN LISTS _targets)
  string(REPLACE "=" ";" entry "${entry}")
  list(GET entry 0 name)
  list(GET entry 1 library)
  if(NOT TARGET ${library})
    continue()
  endif()
  set(inputs "")
  foreach(line IN LISTS _seed_lines)
    string(REGEX MATCH "^([a-z_]+) (.*)$" _ "${line}")
    if(CMAKE_MATCH_1 STREQUAL name)
      file(GLOB _found CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/${CMAKE_MATCH_2}")
      list(APPEND inputs ${_found})
    endif()
  endforeach()
  foreach(dir corpus regressions)
    if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${name}")
      list(APPEND inputs "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${name}")
    endif()
  endforeach()
  add_executable(fuzz_replay_${name} ${name}_fuzz.cc fuzz_replay.cc)
  target_compile_options(fuzz_replay_${name} PRIVATE ${RPD_WARNING_FLAGS})
  target_include_directories(fuzz_replay_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_replay_${name} PRIVATE ${library})
  add_test(NAME fuzz_replay_${name} COMMAND fuzz_replay_${name} ${inputs}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 120
                       ENVIRONMENT "RPD_DATA_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
