# rpd::execution: plan selection, instantiation, the plan interpreter, the backends (symbolic and
# the Simbody robot), scoring, test worlds and the plan check (README.md).
rpd_add_library(execution
  SOURCES
    execution_options.cc
    selection.cc
    instantiation.cc
    sequencing.cc
    executor.cc
    backend.cc
    simulation_backend.cc
    outcome.cc
    scoring.cc
    test_worlds.cc
    plan_check.cc
    execution.cc
    valii_run.cc
  PUBLIC_DEPS rpd::core rpd::trace rpd::world rpd::language rpd::robot rpd::induction fmt::fmt)
