# Names and output paths stay inside their folders (issue 19, item 1): an experiment named
# `../../etc` run with `--results r4`, an absolute name, a results folder that is a symbolic link
# out of the results root, a merged database linked outside, `rpd worlds --out` and a scenario
# whose name would put `rpd generate`'s traces outside --out: each refused with exit 2 and a
# message naming the value, and nothing written anywhere (the whole work folder is compared).
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/a/b" "${WORK_DIR}/outside")

function(snapshot var)
  file(GLOB_RECURSE files LIST_DIRECTORIES true "${WORK_DIR}/*")
  list(SORT files)
  set(${var} "${files}" PARENT_SCOPE)
endfunction()

# runs rpd in WORK_DIR/a/b; expects exit 2, `expected` in stderr and no new file anywhere
function(expect_refused expected)
  snapshot(before)
  execute_process(COMMAND "${RPD}" ${ARGN} WORKING_DIRECTORY "${WORK_DIR}/a/b"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(FIND "${err}" "${expected}" at)
  if(NOT rc EQUAL 2 OR at EQUAL -1)
    message(FATAL_ERROR "rpd ${ARGN}: exit ${rc}, expected '${expected}', got:\n${out}\n${err}")
  endif()
  snapshot(after)
  if(NOT before STREQUAL after)
    message(FATAL_ERROR "rpd ${ARGN} wrote files:\nbefore: ${before}\nafter: ${after}")
  endif()
endfunction()

# the traversal of the issue: results/../../etc would be WORK_DIR/a/etc
file(WRITE "${WORK_DIR}/a/b/traversal.yaml"
     "name: ../../etc\nscenario: paper_case\nevaluation: {worlds: 1, simulate: false}\n")
set(plain "expected a plain name (letters, digits, _, - and ., not starting with .)")
expect_refused("traversal.yaml:1:7: name: ${plain}; got '../../etc'" run traversal.yaml --results r4)
file(WRITE "${WORK_DIR}/a/b/absolute.yaml" "name: ${WORK_DIR}/outside/x\nscenario: paper_case\n")
expect_refused("absolute.yaml:1:7: name: expected a plain name" run absolute.yaml --results r4)
file(WRITE "${WORK_DIR}/a/b/hidden.yaml" "name: .hidden\n")
expect_refused("hidden.yaml:1:7: name: expected a plain name" run hidden.yaml --results r4)

# a results folder that is a symbolic link out of the results root
file(MAKE_DIRECTORY "${WORK_DIR}/a/b/r5")
file(CREATE_LINK "${WORK_DIR}/outside" "${WORK_DIR}/a/b/r5/tiny_paper_case" SYMBOLIC)
expect_refused("name: 'tiny_paper_case' resolves to ${WORK_DIR}/outside through a symbolic link"
               run "${SOURCE_DIR}/tests/data/experiment/tiny_paper_case.yaml" --results r5)

# rpd merge: the merged database may not be a link out of the results folder
file(MAKE_DIRECTORY "${WORK_DIR}/a/b/r6/x")
file(WRITE "${WORK_DIR}/a/b/r6/x/shard-0-of-2.sqlite" "")
file(CREATE_LINK "${WORK_DIR}/outside/merged.sqlite" "${WORK_DIR}/a/b/r6/x/results.sqlite" SYMBOLIC)
expect_refused("merged database: 'results.sqlite' resolves to ${WORK_DIR}/outside/merged.sqlite"
               merge r6/x)

# rpd worlds --out: its files go inside; a world file that is a folder linked outside is refused
file(MAKE_DIRECTORY "${WORK_DIR}/a/b/w")
file(CREATE_LINK "${WORK_DIR}/outside" "${WORK_DIR}/a/b/w/labels.yaml" SYMBOLIC)
expect_refused("the worlds folder: 'labels.yaml' resolves to ${WORK_DIR}/outside"
               worlds --scenario paper_case --count 1 --seed 1 --out w)
file(REMOVE "${WORK_DIR}/a/b/w/labels.yaml")

# rpd generate: a scenario whose name would put the traces outside --out
file(READ "${SOURCE_DIR}/datasets/scenarios/paper_case.yaml" scenario)
string(REGEX REPLACE "(^|\n)name: [^\n]*" "\\1name: ../escape" scenario "${scenario}")
file(WRITE "${WORK_DIR}/a/b/evil.yaml" "${scenario}")
expect_refused("scenario name: '../escape_0000.csv' has a '..' component"
               generate --scenario evil.yaml --count 1 --seed 1 --out g)

file(GLOB left "${WORK_DIR}/outside/*")
if(left)
  message(FATAL_ERROR "written outside: ${left}")
endif()
