# cross-cutting tests that are not about one framework folder

# SUNDIALS (static, symbols hidden) and Simbody (shared) in one process
if(TARGET rpd_demo_ode)
  rpd_add_test(integration_sundials_simbody_test SOURCES sundials_simbody_coexistence_test.cc
               DEPS rpd::demo_ode SimTKsimbody SimTKmath SimTKcommon)
  rpd_simbody_sources(sundials_simbody_coexistence_test.cc)
endif()

# cmake --install + find_package(rpd) from another project
add_test(NAME integration_install_consumer
         COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -DSANITIZE=${RPD_SANITIZE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.cmake)
set_tests_properties(integration_install_consumer PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# the rpd executable: --help, version names the six libraries of the design card, bad usage exits 2
add_test(NAME integration_rpd_cli
         COMMAND ${CMAKE_COMMAND} -DRPD=$<TARGET_FILE:rpd> -P ${CMAKE_CURRENT_SOURCE_DIR}/rpd_cli_test.cmake)

# rpd run on a tiny experiment, its table asserted; resume; a bad config writes nothing
add_test(NAME integration_rpd_run
         COMMAND ${CMAKE_COMMAND} -DRPD=$<TARGET_FILE:rpd> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/rpd_run
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/rpd_run_test.cmake)
set_tests_properties(integration_rpd_run PROPERTIES TIMEOUT 600 ENVIRONMENT "RPD_DATA_DIR=${PROJECT_SOURCE_DIR}")

# the segmentation review's metrics in the tables; trained models cached by data and config
add_test(NAME integration_rpd_run_review
         COMMAND ${CMAKE_COMMAND} -DRPD=$<TARGET_FILE:rpd> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/rpd_run_review
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/rpd_run_review_test.cmake)
set_tests_properties(integration_rpd_run_review PROPERTIES TIMEOUT 600
                     ENVIRONMENT "RPD_DATA_DIR=${PROJECT_SOURCE_DIR}")

# learning from corrections: the curve's points, shared models, the same results with 1 or 2 jobs
add_test(NAME integration_rpd_run_corrections
         COMMAND ${CMAKE_COMMAND} -DRPD=$<TARGET_FILE:rpd> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/rpd_run_corrections
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/rpd_run_corrections_test.cmake)
set_tests_properties(integration_rpd_run_corrections PROPERTIES TIMEOUT 600
                     ENVIRONMENT "RPD_DATA_DIR=${PROJECT_SOURCE_DIR}")

# 1 vs 2 jobs, 1 vs 2 shards merged, 1 vs 2 MPI ranks: identical metrics
add_test(NAME integration_rpd_run_determinism
         COMMAND ${CMAKE_COMMAND} -DRPD=$<TARGET_FILE:rpd> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/rpd_run_determinism -DSANITIZE=${RPD_SANITIZE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/rpd_run_determinism_test.cmake)
set_tests_properties(integration_rpd_run_determinism PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE
                     ENVIRONMENT "RPD_DATA_DIR=${PROJECT_SOURCE_DIR}")

# rpd induce, rpd worlds, rpd execute --simulate --valii on the seed's example; bad inputs exit 2
add_test(NAME integration_rpd_execute
         COMMAND ${CMAKE_COMMAND} -DRPD=$<TARGET_FILE:rpd> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/rpd_execute
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/rpd_execute_test.cmake)
set_tests_properties(integration_rpd_execute PROPERTIES TIMEOUT 600
                     ENVIRONMENT "RPD_DATA_DIR=${PROJECT_SOURCE_DIR}")

# the place meaning next_to end to end: rpd world check, induce, worlds, execute (world model and
# simulated PUMA) on tests/data/execution/next_to.yaml
add_test(NAME integration_rpd_next_to
         COMMAND ${CMAKE_COMMAND} -DRPD=$<TARGET_FILE:rpd> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/rpd_next_to
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/rpd_next_to_test.cmake)
set_tests_properties(integration_rpd_next_to PROPERTIES TIMEOUT 120
                     ENVIRONMENT "RPD_DATA_DIR=${PROJECT_SOURCE_DIR}")

# names and output paths stay inside their folders: traversal, absolute names, symbolic links
add_test(NAME integration_rpd_run_paths
         COMMAND ${CMAKE_COMMAND} -DRPD=$<TARGET_FILE:rpd> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/rpd_run_paths
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/rpd_run_paths_test.cmake)
set_tests_properties(integration_rpd_run_paths PROPERTIES TIMEOUT 300
                     ENVIRONMENT "RPD_DATA_DIR=${PROJECT_SOURCE_DIR}")

# SIGTERM / SIGINT mid-run: exit 143 / 130, the rerun command, resume to the same table
add_test(NAME integration_rpd_run_signals
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rpd_run_signals_test.sh $<TARGET_FILE:rpd>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/rpd_run_signals)
set_tests_properties(integration_rpd_run_signals PROPERTIES TIMEOUT 600
                     ENVIRONMENT "RPD_DATA_DIR=${PROJECT_SOURCE_DIR}")

# --max-trial-seconds / --max-trial-memory: same table when not hit; timeout and memory recorded
add_test(NAME integration_rpd_run_limits
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rpd_run_limits_test.sh $<TARGET_FILE:rpd>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/rpd_run_limits)
set_tests_properties(integration_rpd_run_limits PROPERTIES TIMEOUT 600
                     ENVIRONMENT "RPD_DATA_DIR=${PROJECT_SOURCE_DIR}")
