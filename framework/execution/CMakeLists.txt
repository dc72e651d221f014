# rpd::execution: plan selection, instantiation, sequencing, execution (symbolic and on the Simbody
# robot), baselines and metrics (README.md).
rpd_add_library(execution
  SOURCES execution.cc
  PUBLIC_DEPS rpd::core rpd::trace rpd::world rpd::language rpd::robot rpd::induction fmt::fmt)
