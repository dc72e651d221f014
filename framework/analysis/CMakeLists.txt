rpd_add_library(analysis
  SOURCES bo_sequence.cc features.cc filter.cc metrics.cc segmenter.cc synthetic_traces.cc tdnn.cc
          tdnn_kernels.cc tdnn_kernels_generic.cc evaluation.cc
  PUBLIC_DEPS rpd::core rpd::trace Eigen3::Eigen
  PRIVATE_DEPS rpd::suitesparse NLopt::nlopt nlohmann_json::nlohmann_json)

# TDNN kernels (tdnn_kernels.h): the portable path everywhere; on x86-64 also AVX2 + FMA and
# AVX-512F translation units, compiled with those instruction sets only for themselves and chosen
# at run time by the CPU's features, so the build needs no -march. No kernel file lets the compiler
# contract a * b + c (only the explicit FMA intrinsics fuse), so every path's rounding is fixed.
set_source_files_properties(tdnn_kernels_generic.cc DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(rpd_analysis PRIVATE tdnn_kernels_avx2.cc tdnn_kernels_avx512.cc)
  set_source_files_properties(tdnn_kernels_avx2.cc DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                              PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
  set_source_files_properties(tdnn_kernels_avx512.cc DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                              PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx2;-mfma;-ffp-contract=off")
  set_source_files_properties(tdnn_kernels.cc DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                              PROPERTIES COMPILE_DEFINITIONS "RPD_TDNN_X86=1")
endif()
