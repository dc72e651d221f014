# A tiny project outside rpd that uses an installed rpd through find_package(rpd).
cmake_minimum_required(VERSION 3.25)
project(rpd_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(rpd 0.1 REQUIRED CONFIG)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE rpd::framework)
