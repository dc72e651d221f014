# `rpd --help`, `rpd version` (every design-card library with a version), and a usage error.
execute_process(COMMAND "${RPD}" --help RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "version")
  message(FATAL_ERROR "rpd --help failed (${rc}): ${out}")
endif()
# the commands in pipeline order, grouped; none left out of the order
string(REGEX MATCHALL "\n  [a-z][a-z-]+ " listed "${out}")
string(REPLACE "\n  " "" listed "${listed}")
string(REPLACE " " "" listed "${listed}")
set(pipeline robot world generate plot export import synthesize-traces filter train segment
             evaluate-segmenter induce plan worlds execute valii run table plot report merge list version)
if(NOT listed STREQUAL pipeline)
  message(FATAL_ERROR "rpd --help lists\n  ${listed}\nexpected, in pipeline order,\n  ${pipeline}")
endif()
foreach(group "Robot and world:" "Demonstrations:" "Segmentation:" "Induction and execution:"
              "Experiments:" "About:")
  string(FIND "${out}" "\n${group}\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "rpd --help has no group ${group}:\n${out}")
  endif()
endforeach()
if(out MATCHES "Other commands")
  message(FATAL_ERROR "a command is missing from kHelpOrder (framework/cli/main.cc):\n${out}")
endif()
execute_process(COMMAND "${RPD}" version RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rpd version failed (${rc})")
endif()
foreach(lib eigen sundials simbody urdfdom nlopt suitesparse yaml-cpp sqlite)
  if(NOT out MATCHES "(^|\n)${lib}: [0-9]")
    message(FATAL_ERROR "rpd version lacks a version for ${lib}:\n${out}")
  endif()
endforeach()
foreach(key rpd git build_type compiler host)
  if(NOT out MATCHES "(^|\n)${key}: ")
    message(FATAL_ERROR "rpd version lacks ${key}:\n${out}")
  endif()
endforeach()
execute_process(COMMAND "${RPD}" no-such-command RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "rpd no-such-command exited ${rc}, expected 2")
endif()
execute_process(COMMAND "${RPD}" --log-level loud version RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "rpd --log-level loud exited ${rc}, expected 2")
endif()

# --log-level changes what is logged: the command line is logged at debug level only
execute_process(COMMAND "${RPD}" --log-level debug version RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "\\[debug\\] command line: [^\n]*rpd --log-level debug version")
  message(FATAL_ERROR "rpd --log-level debug version logged no debug line (${rc}):\n${err}")
endif()
foreach(level error warn)
  execute_process(COMMAND "${RPD}" --log-level ${level} version RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR err MATCHES "debug")
    message(FATAL_ERROR "rpd --log-level ${level} version logged at debug level (${rc}):\n${err}")
  endif()
endforeach()
execute_process(COMMAND "${RPD}" version RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "")
  message(FATAL_ERROR "rpd version (default level warn) wrote to stderr (${rc}):\n${err}")
endif()

# rpd plan check: a good plan file prints normalized (exit 0), a bad condition file and a call of
# an undefined plan exit 2 with FILE:LINE:COL messages on stderr
set(plan_dir "${CMAKE_CURRENT_BINARY_DIR}/rpd_cli_plan_check")
file(MAKE_DIRECTORY "${plan_dir}")
set(fig12 "${CMAKE_CURRENT_LIST_DIR}/../data/language/fig12_plan.plan")
execute_process(COMMAND "${RPD}" plan check "${fig12}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
file(READ "${fig12}" expected)
string(REGEX REPLACE "^(#[^\n]*\n)+" "" expected "${expected}")  # the file's header comment
if(NOT rc EQUAL 0 OR NOT out STREQUAL expected OR NOT err STREQUAL "")
  message(FATAL_ERROR "rpd plan check fig12_plan.plan (${rc}) did not print the file back:\n"
                      "${out}\n--- stderr\n${err}")
endif()
# the seed's notation ((equal C nil), ;; comments, no 'then') normalized
file(WRITE "${plan_dir}/seed.plan" "plan OG2 { body: grip(cub1) }\n"
     "plan main { body: OG2 ;; put the cube away\n"
     "  if (equal (space(cylinder, (-70 180 530))) nil) OG2 }\n")
execute_process(COMMAND "${RPD}" plan check "${plan_dir}/seed.plan" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(CONCAT expected "plan OG2 {\n  pre: true\n  post: true\n  body:\n    grip(cub1)\n}\n\n"
       "plan main {\n  pre: true\n  post: true\n  body:\n    OG2 ;\n"
       "    if not space(cylinder,(-70 180 530)) then OG2\n}\n")
if(NOT rc EQUAL 0 OR NOT out STREQUAL expected)
  message(FATAL_ERROR "rpd plan check seed.plan (${rc}) printed:\n${out}\n--- expected\n"
                      "${expected}\n--- stderr\n${err}")
endif()
file(WRITE "${plan_dir}/bad.cond" "on(cyl1,tray) ^\n  in(cyl1 shelf9)\n")
execute_process(COMMAND "${RPD}" plan check "${plan_dir}/bad.cond" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT out STREQUAL "" OR
   NOT err STREQUAL "${plan_dir}/bad.cond:2:11: expected ')'; got 'shelf9'\n")
  message(FATAL_ERROR "rpd plan check bad.cond exited ${rc}, expected 2 and "
                      "bad.cond:2:11: expected ')'; got 'shelf9'; stderr:\n${err}\nstdout:\n${out}")
endif()
file(WRITE "${plan_dir}/undefined.plan" "plan main {\n  body:\n    grip(cub1) ;\n    OG7\n}\n")
execute_process(COMMAND "${RPD}" plan check "${plan_dir}/undefined.plan" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT out STREQUAL "" OR
   NOT err STREQUAL "${plan_dir}/undefined.plan:4:5: plan 'main': calls 'OG7', which is not defined\n")
  message(FATAL_ERROR "rpd plan check undefined.plan exited ${rc}, expected 2 and "
                      "undefined.plan:4:5: plan 'main': calls 'OG7', ...; stderr:\n${err}")
endif()
