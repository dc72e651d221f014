rpd_add_library(dialog
  SOURCES question.cc transcript.cc session.cc review.cc
  PUBLIC_DEPS rpd::core rpd::trace rpd::world rpd::language yaml-cpp fmt::fmt)
