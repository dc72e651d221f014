# rpd run end to end on a tiny experiment (the seed's example, one trial), its table asserted;
# a rerun skips the stored trial; a bad config exits 2 and writes nothing.
set(results "${WORK_DIR}/results")
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${RPD}" run "${SOURCE_DIR}/tests/data/experiment/tiny_paper_case.yaml"
                        --results "${results}" --jobs 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rpd run exited ${rc}:\n${out}\n${err}")
endif()
# one trial of the full system: induced, OG3 dropped, OG2 a branch, two precondition disjuncts
if(NOT out MATCHES "\\| full \\| 1 \\| 0 \\| [0-9]+ \\| 1.000 \\| 1.000 \\| 1.000 \\| 2.000 \\|")
  message(FATAL_ERROR "unexpected table:\n${out}")
endif()
foreach(f results.sqlite table.md table.csv table.tex config.yaml cells/0.yaml)
  if(NOT EXISTS "${results}/tiny_paper_case/${f}")
    message(FATAL_ERROR "rpd run did not write ${f}")
  endif()
endforeach()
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
