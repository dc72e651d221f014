rpd_add_library(induction
  SOURCES answer_check.cc bo_sequence.cc forward_trace.cc induce.cc knowledge_base.cc
  PUBLIC_DEPS rpd::core rpd::world rpd::language rpd::dialog rpd::trace fmt::fmt)
