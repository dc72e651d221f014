rpd_add_library(oracles
  SOURCES matching.cc perfect_oracle.cc noisy_oracle.cc accept_all_oracle.cc scripted_oracle.cc
          console_oracle.cc registry.cc
  PUBLIC_DEPS rpd::core rpd::world rpd::language rpd::dialog yaml-cpp fmt::fmt)
