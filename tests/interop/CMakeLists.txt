rpd_add_test(interop_robomimic_test SOURCES robomimic_test.cc DEPS rpd::interop)

# rpd generate -> rpd export -> h5py (the keys and shapes robomimic's loader reads) -> rpd import:
# the imported traces are byte-identical to the generated ones
if(TARGET rpd)
  add_test(NAME interop_robomimic_cli
           COMMAND ${CMAKE_COMMAND} -DRPD=$<TARGET_FILE:rpd> -DPYTHON=/usr/bin/python3
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/robomimic_cli
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/robomimic_cli_test.cmake)
  set_tests_properties(interop_robomimic_cli PROPERTIES TIMEOUT 300
                       ENVIRONMENT "RPD_DATA_DIR=${PROJECT_SOURCE_DIR}")
endif()
