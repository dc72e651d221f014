# cmake/GitRevision.cmake on a scratch repository: a clean tree gives the bare revision, a changed
# tracked file appends -dirty, committing removes it again, and outside a repository the revision
# is "unknown". Called by CTest with -DSOURCE_DIR=... -DWORK_DIR=...
find_program(GIT git REQUIRED)
set(repo "${WORK_DIR}/repo")
set(out "${WORK_DIR}/git_revision.h")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${repo}")

function(git)
  execute_process(COMMAND "${GIT}" -c user.name=rpd -c user.email=rpd@example.invalid
                          -c init.defaultBranch=main -c commit.gpgsign=false ${ARGN}
                  WORKING_DIRECTORY "${repo}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "git ${ARGN} failed: ${err}")
  endif()
endfunction()

# the revision GitRevision.cmake writes for `dir`
function(revision dir result)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${dir} -DOUTPUT=${out}
                          -P "${SOURCE_DIR}/cmake/GitRevision.cmake" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "GitRevision.cmake failed (${rc})")
  endif()
  file(READ "${out}" text)
  if(NOT text MATCHES "kGitRevision = \"([^\"]*)\"")
    message(FATAL_ERROR "no kGitRevision in:\n${text}")
  endif()
  set(${result} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

git(init -q)
file(WRITE "${repo}/file.txt" "one\n")
git(add file.txt)
git(commit -q -m one)
execute_process(COMMAND "${GIT}" rev-parse --short=12 HEAD WORKING_DIRECTORY "${repo}"
                OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE)

revision("${repo}" clean)
if(NOT clean STREQUAL head)
  message(FATAL_ERROR "clean tree: expected '${head}'; got '${clean}'")
endif()

file(WRITE "${repo}/file.txt" "two\n")
revision("${repo}" dirty)
if(NOT dirty STREQUAL "${head}-dirty")
  message(FATAL_ERROR "changed tracked file: expected '${head}-dirty'; got '${dirty}'")
endif()

git(commit -q -a -m two)
execute_process(COMMAND "${GIT}" rev-parse --short=12 HEAD WORKING_DIRECTORY "${repo}"
                OUTPUT_VARIABLE head2 OUTPUT_STRIP_TRAILING_WHITESPACE)
revision("${repo}" committed)
if(NOT committed STREQUAL head2 OR committed MATCHES "dirty")
  message(FATAL_ERROR "after committing: expected '${head2}'; got '${committed}'")
endif()

file(MAKE_DIRECTORY "${WORK_DIR}/not_a_repo")
set(ENV{GIT_CEILING_DIRECTORIES} "${WORK_DIR}")
revision("${WORK_DIR}/not_a_repo" none)
if(NOT none STREQUAL "unknown")
  message(FATAL_ERROR "outside a repository: expected 'unknown'; got '${none}'")
endif()
message(STATUS "git revision: ${clean}, ${dirty}, ${committed}, ${none}")
