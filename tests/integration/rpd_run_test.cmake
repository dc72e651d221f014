# rpd run end to end on a tiny experiment (the seed's example, one trial), its table asserted;
# the trial's world seed reproduces the worlds it scored on byte for byte (`rpd worlds`,
# `rpd world sample`); a rerun skips the stored trial; bad configs (bad sweep path, unknown key,
# wrong type, missing scenario file) exit 2 with a positional message and write nothing.
set(results "${WORK_DIR}/results")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${RPD}" run "${SOURCE_DIR}/tests/data/experiment/tiny_paper_case.yaml"
                        --results "${results}" --jobs 1 --save-worlds
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rpd run exited ${rc}:\n${out}\n${err}")
endif()
# the headline table (report.headline of the config): one trial of the full system, induced (a
# rate: Wilson interval of 1 of 1), OG3 dropped, OG2 a branch, two precondition disjuncts; every
# line fits 100 columns
if(NOT out MATCHES "\\| full \\| 1 \\| 1.00 \\[0.21, 1.00\\] \\| 1.000 \\| 1.000 \\| 2.000 \\|")
  message(FATAL_ERROR "unexpected table:\n${out}")
endif()
string(REPLACE "±" "+" narrow "${out}")
string(REGEX MATCH "[^\n]{101,}" long "${narrow}")
if(long)
  message(FATAL_ERROR "a line of the table is wider than 100 columns:\n${long}")
endif()
foreach(f results.sqlite table.md table.csv table.tex headline.md headline.tex report.html
          plots/induced.svg config.yaml cells/0.yaml)
  if(NOT EXISTS "${results}/tiny_paper_case/${f}")
    message(FATAL_ERROR "rpd run did not write ${f}")
  endif()
endforeach()
# the trial's world seed, from its row; `rpd worlds` with it writes the experiment's worlds
execute_process(COMMAND "${RPD}" table "${results}/tiny_paper_case" --trials --format csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE trials ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT trials MATCHES "cell,key,trial,seed,world_seed,status,error\n0,base,0,([0-9]+),([0-9]+),ok,\n")
  message(FATAL_ERROR "rpd table --trials exited ${rc}:\n${trials}\n${err}")
endif()
set(world_seed "${CMAKE_MATCH_2}")
execute_process(COMMAND "${RPD}" worlds --scenario paper_case --seed ${world_seed} --count 2
                        --out "${WORK_DIR}/worlds"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rpd worlds exited ${rc}:\n${out}\n${err}")
endif()
set(scored "${results}/tiny_paper_case/worlds/cell0/trial0")
file(GLOB scored_files RELATIVE "${scored}" "${scored}/*")
file(GLOB drawn_files RELATIVE "${WORK_DIR}/worlds" "${WORK_DIR}/worlds/*")
list(SORT scored_files)
list(SORT drawn_files)
if(NOT scored_files STREQUAL "labels.yaml;world0.yaml;world1.yaml" OR
   NOT drawn_files STREQUAL scored_files)
  message(FATAL_ERROR "worlds of the trial: '${scored_files}', of rpd worlds: '${drawn_files}'")
endif()
foreach(f ${scored_files})
  file(READ "${scored}/${f}" a HEX)
  file(READ "${WORK_DIR}/worlds/${f}" b HEX)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${f} of rpd worlds --seed ${world_seed} differs from the trial's")
  endif()
endforeach()
execute_process(COMMAND "${RPD}" world sample "${SOURCE_DIR}/datasets/scenarios/paper_case.yaml"
                        --seed ${world_seed} --index 1 --out "${WORK_DIR}/sample.yaml"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ "${WORK_DIR}/sample.yaml" a HEX)
file(READ "${scored}/world1.yaml" b HEX)
if(NOT rc EQUAL 0 OR NOT a STREQUAL b)
  message(FATAL_ERROR "rpd world sample --index 1 (exit ${rc}) differs from the trial's world1:\n${err}")
endif()
execute_process(COMMAND "${RPD}" run "${SOURCE_DIR}/tests/data/experiment/tiny_paper_case.yaml"
                        --results "${results}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "0 trials ran, 1 already stored")
  message(FATAL_ERROR "the rerun did not skip the stored trial (${rc}):\n${err}")
endif()
execute_process(COMMAND "${RPD}" run "${SOURCE_DIR}/tests/data/experiment/bad_sweep.yaml"
                        --results "${results}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "bad_sweep.yaml:3:3: sweep.oracle.eror_rate: unknown config path")
  message(FATAL_ERROR "bad config: exit ${rc}, message:\n${err}")
endif()
if(EXISTS "${results}/bad_sweep")
  message(FATAL_ERROR "a bad config wrote results")
endif()

# more bad configs, each written to a file: exit 2, file:line:col, nothing under results/
function(expect_bad_config name text expected)
  file(WRITE "${WORK_DIR}/${name}.yaml" "${text}")
  execute_process(COMMAND "${RPD}" run "${name}.yaml" --results "${results}"
                  WORKING_DIRECTORY "${WORK_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(FIND "${err}" "${expected}" at)
  if(NOT rc EQUAL 2 OR at EQUAL -1)
    message(FATAL_ERROR "${name}: exit ${rc}, expected '${expected}', message:\n${err}")
  endif()
  if(EXISTS "${results}/${name}")
    message(FATAL_ERROR "${name}: a bad config wrote results")
  endif()
endfunction()
expect_bad_config(unknown_key "name: unknown_key\ntrails: 3\n"
                  "unknown_key.yaml:2:1: trails: unknown key")
expect_bad_config(wrong_type "name: wrong_type\ntrials: three\n"
                  "wrong_type.yaml:2:9: trials: expected an integer; got 'three'")
expect_bad_config(missing_scenario
                  "name: missing_scenario\nscenario: datasets/scenarios/nowhere.yaml\n"
                  "missing_scenario.yaml:2:11: scenario: expected a scenario file")
