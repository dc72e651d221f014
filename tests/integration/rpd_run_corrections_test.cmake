# rpd run with corrections.retrain_every (learning from corrections) on a minimal setting: the
# learning curve's points exist (0, 1, 2 reviewed demonstrations in the training set), the review's
# edits are non-negative, the figures are drawn, the cells share their models (three models for the
# three points: the 2-demonstration cell retrains nothing the others trained), a --fresh rerun reads
# them, and one job without a cache gives the same tables as two jobs with it.
set(results "${WORK_DIR}/results")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(config "${SOURCE_DIR}/tests/data/experiment/tiny_corrections.yaml")
execute_process(COMMAND "${RPD}" run "${config}" --results "${results}" --jobs 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rpd run exited ${rc}:\n${out}\n${err}")
endif()
# one row per point of the curve: reviewed demonstrations 0, 1, 2, non-negative edits
foreach(k 0 1 2)
  if(NOT out MATCHES "\\| ${k} \\| full \\| 1 \\| [0-9]+\\.[0-9]+ \\| 0\\.[0-9]+ \\| ${k}\\.000 \\|")
    message(FATAL_ERROR "no curve point with ${k} reviewed demonstrations (non-negative edits, "
                        "a frame accuracy):\n${out}")
  endif()
endforeach()
foreach(plot review_edits segmentation_frame_accuracy)
  if(NOT EXISTS "${results}/tiny_corrections/plots/${plot}.png"
     OR NOT EXISTS "${results}/tiny_corrections/plots/${plot}.svg")
    message(FATAL_ERROR "no figure plots/${plot}.png|svg")
  endif()
endforeach()
execute_process(COMMAND "${RPD}" table "${results}/tiny_corrections" --all --format csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE csv ERROR_VARIABLE err)
foreach(m corrections_reviewed corrections_retrained corrections_training corrections_edits_spent
          corrections_review_time_s)
  if(NOT csv MATCHES "${m}_mean")
    message(FATAL_ERROR "rpd table --all lacks ${m}:\n${csv}\n${err}")
  endif()
endforeach()
# the models after 0, 1 and 2 reviewed demonstrations, shared by the three cells
file(GLOB models "${results}/tiny_corrections/models/*.json")
list(LENGTH models n)
if(NOT n EQUAL 3)
  message(FATAL_ERROR "expected 3 cached models (0, 1, 2 reviewed demonstrations); got '${models}'")
endif()
set(stamps "")
foreach(m ${models})
  file(TIMESTAMP "${m}" t "%s" UTC)
  list(APPEND stamps "${t}")
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
execute_process(COMMAND "${RPD}" run "${config}" --results "${results}" --jobs 1 --fresh
                RESULT_VARIABLE rc OUTPUT_VARIABLE out2 ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rpd run --fresh exited ${rc}:\n${out2}\n${err}")
endif()
set(stamps2 "")
foreach(m ${models})
  file(TIMESTAMP "${m}" t "%s" UTC)
  list(APPEND stamps2 "${t}")
endforeach()
file(GLOB models2 "${results}/tiny_corrections/models/*.json")
if(NOT stamps STREQUAL stamps2 OR NOT models STREQUAL models2)
  message(FATAL_ERROR "the rerun trained again (${stamps} -> ${stamps2}; ${models2})")
endif()
execute_process(COMMAND "${RPD}" table "${results}/tiny_corrections" --all --format csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE csv2 ERROR_VARIABLE err)
if(NOT csv2 STREQUAL csv)
  message(FATAL_ERROR "a rerun with the cached models differs:\n${csv}\n---\n${csv2}")
endif()
# a fresh results folder (no cache), one job: the same results
execute_process(COMMAND "${RPD}" run "${config}" --results "${WORK_DIR}/uncached" --jobs 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out3 ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rpd run (uncached) exited ${rc}:\n${out3}\n${err}")
endif()
execute_process(COMMAND "${RPD}" table "${WORK_DIR}/uncached/tiny_corrections" --all --format csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE csv3 ERROR_VARIABLE err)
if(NOT csv3 STREQUAL csv)
  message(FATAL_ERROR "one job without a cache differs from two with it:\n${csv}\n---\n${csv3}")
endif()
