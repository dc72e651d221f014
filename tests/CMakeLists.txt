find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

# one folder per framework folder (mirroring the source tree), plus cross-cutting suites
rpd_add_subfolders()
