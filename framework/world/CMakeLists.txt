rpd_add_library(world
  SOURCES fact.cc manipulation.cc relations.cc shape.cc scenario.cc test_world.cc world.cc world_file.cc
  PUBLIC_DEPS rpd::core Eigen3::Eigen)
