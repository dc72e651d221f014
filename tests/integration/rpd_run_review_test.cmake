# rpd run with segmenters and the segmentation review: the review's metrics are in the tables
# (edits, time, residue), the perfect review leaves nothing wrong, and the trained model is cached
# by the hash of its data and config: a rerun (even --fresh) reads it instead of training again.
set(results "${WORK_DIR}/results")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(config "${SOURCE_DIR}/tests/data/experiment/tiny_review.yaml")
execute_process(COMMAND "${RPD}" run "${config}" --results "${results}" --jobs 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rpd run exited ${rc}:\n${out}\n${err}")
endif()
# the headline's labels
foreach(label "review edits" "review time \\(s\\)" "residual edits" "clean after review")
  if(NOT out MATCHES "${label}")
    message(FATAL_ERROR "the headline table lacks '${label}':\n${out}")
  endif()
endforeach()
# the perfect review leaves no residue: clean 1 of 1 in both rows
string(REGEX MATCHALL "\\| 1\\.00 \\[0\\.21, 1\\.00\\] \\|" clean "${out}")
list(LENGTH clean n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "expected both segmenters clean after the perfect review:\n${out}")
endif()
execute_process(COMMAND "${RPD}" table "${results}/tiny_review" --all --format csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE csv ERROR_VARIABLE err)
foreach(m review_edits review_relabels review_inserts review_deletes review_moves review_time_s
          review_residual_edits review_clean)
  if(NOT csv MATCHES "${m}")
    message(FATAL_ERROR "rpd table --all lacks ${m}:\n${csv}\n${err}")
  endif()
endforeach()
# one cached model (rules is not trained), read again by a fresh rerun
file(GLOB models "${results}/tiny_review/models/*.json")
list(LENGTH models n)
if(NOT n EQUAL 1 OR NOT models MATCHES "tdnn_multiclass-[0-9a-f]+\\.json$")
  message(FATAL_ERROR "expected one cached tdnn_multiclass model; got '${models}'")
endif()
file(TIMESTAMP "${models}" before "%s" UTC)
file(READ "${models}" model_before)
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
execute_process(COMMAND "${RPD}" run "${config}" --results "${results}" --jobs 1 --fresh
                RESULT_VARIABLE rc OUTPUT_VARIABLE out2 ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rpd run --fresh exited ${rc}:\n${out2}\n${err}")
endif()
file(TIMESTAMP "${models}" after "%s" UTC)
file(READ "${models}" model_after)
if(NOT before STREQUAL after OR NOT model_before STREQUAL model_after)
  message(FATAL_ERROR "the rerun wrote the cached model again (${before} -> ${after})")
endif()
execute_process(COMMAND "${RPD}" table "${results}/tiny_review" --all --format csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE csv2 ERROR_VARIABLE err)
if(NOT csv2 STREQUAL csv)
  message(FATAL_ERROR "a rerun with the cached model differs:\n${csv}\n---\n${csv2}")
endif()
