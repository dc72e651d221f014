# rpd induce -> rpd worlds -> rpd execute --simulate end to end on the seed's example: the outcome
# lines and the aggregate are asserted, the VAL II program is written; a plan file outside a
# knowledge base and a malformed world file exit 2 with a located message.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
function(run_rpd)
  execute_process(COMMAND "${RPD}" ${ARGN} WORKING_DIRECTORY "${WORK_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(rc "${rc}" PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

run_rpd(induce --scenario paper_case --oracle perfect -o induced.plan --kb kb)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK_DIR}/kb/paper_case.plan")
  message(FATAL_ERROR "rpd induce exited ${rc}:\n${out}\n${err}")
endif()
run_rpd(worlds --scenario paper_case --count 6 --seed 3 --out worlds)
if(NOT rc EQUAL 0 OR NOT out MATCHES "6 worlds in worlds \\(([0-9]) feasible\\)")
  message(FATAL_ERROR "rpd worlds exited ${rc}:\n${out}\n${err}")
endif()
set(feasible "${CMAKE_MATCH_1}")

# six drawn worlds, simulated, with the VAL II program of the last applicable one
run_rpd(execute --plan kb/paper_case.plan --worlds worlds --scenario paper_case --simulate
        --valii program.v2)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rpd execute exited ${rc}:\n${out}\n${err}")
endif()
string(REGEX MATCHALL "world[0-5]: [a-z_]+" lines "${out}")
list(LENGTH lines n)
if(NOT n EQUAL 6)
  message(FATAL_ERROR "expected an outcome line per world:\n${out}")
endif()
# every feasible world succeeds, every infeasible one is correctly refused
if(NOT out MATCHES "aggregate: worlds=6 applicable=${feasible} succeeded=${feasible} ")
  message(FATAL_ERROR "unexpected aggregate (${feasible} feasible):\n${out}")
endif()
math(EXPR infeasible "6 - ${feasible}")
if(NOT out MATCHES "correctly_refused=${infeasible} ")
  message(FATAL_ERROR "infeasible worlds not all correctly refused:\n${out}")
endif()
file(READ "${WORK_DIR}/program.v2" program)
if(NOT program MATCHES "CLOSEI" OR NOT program MATCHES "MOVES")
  message(FATAL_ERROR "program.v2 is not a VAL II program:\n${program}")
endif()

# the program that ran in world5, run again by `rpd valii run`: the same class and path
string(REGEX MATCH "world5: ([a-z_]+) [^\n]* path=([0-9.]+) m" w5 "${out}")
set(w5_class "${CMAKE_MATCH_1}")
set(w5_path "${CMAKE_MATCH_2}")
run_rpd(valii run program.v2 --world worlds/world5.yaml --scenario paper_case)
if(NOT rc EQUAL 0 OR NOT out MATCHES "outcome: ${w5_class}" OR NOT out MATCHES "path: ${w5_path} m"
   OR NOT out MATCHES "relations:\n")
  message(FATAL_ERROR "rpd valii run exited ${rc} (world5: ${w5_class}, ${w5_path} m):\n${out}\n${err}")
endif()
if(w5_class STREQUAL "succeeded" AND NOT out MATCHES "in\\(cyl1,shelf9\\)")
  message(FATAL_ERROR "rpd valii run: the goal relations are missing:\n${out}")
endif()
# a program outside the subset: exit 2, FILE:LINE:COL
file(WRITE "${WORK_DIR}/bad.v2" ".PROGRAM bad\n  JUMP l1\n.END\n")
run_rpd(valii run bad.v2 --world worlds/world5.yaml)
if(NOT rc EQUAL 2 OR NOT err MATCHES "bad.v2:2:3: expected an instruction")
  message(FATAL_ERROR "malformed VAL II: exit ${rc}, message:\n${err}")
endif()

# a plan written with -o only is not executable: a clear error naming the remedy
run_rpd(execute --plan induced.plan --worlds worlds --scenario paper_case)
if(NOT rc EQUAL 2 OR NOT err MATCHES "induced.plan is not in a knowledge base \\(no index.yaml in \\.\\)")
  message(FATAL_ERROR "plain plan file: exit ${rc}, message:\n${err}")
endif()
# a malformed world file: exit 2, the file and line named
file(WRITE "${WORK_DIR}/bad_world.yaml" "objects:\n  - name: cyl1\n    type: cylinder\n    positon: [0, 0, 0]\n")
run_rpd(execute --plan kb --world bad_world.yaml --scenario paper_case)
if(NOT rc EQUAL 2 OR NOT err MATCHES "bad_world.yaml:[0-9]+:[0-9]+:")
  message(FATAL_ERROR "malformed world: exit ${rc}, message:\n${err}")
endif()
# --set simulation.KEY=VALUE sets the simulated robot's options: a budget of 0.5 s stops every
# world in its first transfer; effort limits on still succeed; an unknown key or value exits 2
run_rpd(execute --plan kb --worlds worlds --scenario paper_case --simulate
        --set simulation.time_budget=0.5)
if(NOT rc EQUAL 0 OR NOT out MATCHES "simulation_failed .*budget_exceeded: transfer to"
   OR out MATCHES "succeeded plan=")
  message(FATAL_ERROR "--set simulation.time_budget=0.5: exit ${rc}:\n${out}\n${err}")
endif()
run_rpd(execute --plan kb/paper_case.plan --world worlds/world0.yaml --scenario paper_case
        --simulate --set simulation.effort_limits=true --set simulation.servo_bandwidth_hz=6)
if(NOT rc EQUAL 0 OR NOT out MATCHES "world0: (succeeded|not_applicable)")
  message(FATAL_ERROR "--set simulation.effort_limits=true: exit ${rc}:\n${out}\n${err}")
endif()
run_rpd(execute --plan kb --worlds worlds --scenario paper_case --simulate
        --set simulation.integratr=Verlet)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--set:[0-9]+:[0-9]+: simulation.integratr: unknown key")
  message(FATAL_ERROR "--set with an unknown key: exit ${rc}:\n${err}")
endif()
run_rpd(execute --plan kb --worlds worlds --scenario paper_case --simulate --set effort_limits=1)
if(NOT rc EQUAL 2 OR NOT err MATCHES "expected a key simulation.NAME")
  message(FATAL_ERROR "--set without simulation.: exit ${rc}:\n${err}")
endif()
