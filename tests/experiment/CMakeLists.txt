rpd_add_test(experiment_config_test SOURCES experiment_config_test.cc DEPS rpd::experiment)
rpd_add_test(experiment_runner_test SOURCES runner_test.cc DEPS rpd::experiment)
# the HTML page is parsed strictly as XML (TinyXML, which urdfdom already needs)
rpd_add_test(experiment_report_test SOURCES report_test.cc
             DEPS rpd::experiment rpd::demo ${RPD_TINYXML_LIBRARY})
rpd_add_test(experiment_config_round_trip_test SOURCES config_round_trip_test.cc DEPS rpd::experiment)

# rpd report opened in headless chromium: every figure loads (report_browser_test.py)
if(TARGET rpd)
  add_executable(make_report_fixture make_report_fixture.cc)
  target_compile_options(make_report_fixture PRIVATE ${RPD_WARNING_FLAGS})
  target_link_libraries(make_report_fixture PRIVATE rpd::experiment)
  add_test(NAME experiment_report_browser
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py
                   $<TARGET_FILE:rpd> $<TARGET_FILE:make_report_fixture>
                   ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(experiment_report_browser PROPERTIES TIMEOUT 180)
endif()
rpd_add_test(experiment_model_cache_test SOURCES model_cache_test.cc DEPS rpd::experiment)
rpd_add_test(experiment_pipeline_test SOURCES pipeline_test.cc DEPS rpd::experiment)
