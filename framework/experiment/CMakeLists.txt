rpd_add_library(experiment
  SOURCES experiment_config.cc metric_catalogue.cc model_cache.cc mpi_transport.cc pipeline.cc plot.cc report.cc
          report_html.cc results_db.cc runner.cc
  PUBLIC_DEPS rpd::core rpd::analysis rpd::induction rpd::dialog rpd::execution rpd::oracles
  PRIVATE_DEPS rpd::world rpd::trace rpd::demo rpd::robot rpd::dialog rpd::oracles rpd::induction rpd::execution rpd::language
               SQLite::SQLite3 nlohmann_json::nlohmann_json Threads::Threads)
if(MPI_C_FOUND)
  target_link_libraries(rpd_experiment PRIVATE MPI::MPI_C)
  target_compile_definitions(rpd_experiment PRIVATE RPD_HAVE_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
if(TARGET PkgConfig::PLPLOT)
  target_link_libraries(rpd_experiment PRIVATE PkgConfig::PLPLOT)
  target_compile_definitions(rpd_experiment PRIVATE RPD_HAVE_PLPLOT=1)
endif()
