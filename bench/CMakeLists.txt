find_package(benchmark REQUIRED CONFIG)

rpd_add_subfolders()
