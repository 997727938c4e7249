# Model tests (GoogleTest): kernel, formats, analysis.
add_executable(decas_model_tests
  test_analysis.cpp
  test_chords.cpp
  test_core_config.cpp
  test_exact_mode.cpp
  test_feed_measure.cpp
  test_formats.cpp
  test_fraction.cpp
  test_path_json_limits.cpp
  test_paper_mode.cpp
  test_rational.cpp
  test_run.cpp
  test_subdivide.cpp
)
target_link_libraries(decas_model_tests PRIVATE decas_kernel decas_geometry decas_formats decas_analysis decas_planner decas_baseline
                      decas_test_support GTest::gtest_main)
gtest_discover_tests(decas_model_tests DISCOVERY_MODE PRE_TEST)
