# Planner tests (GoogleTest): arc length, junction speeds, the passes, the profiles, the
# bundled examples (imported as the command imports them).
add_executable(decas_planner_tests test_arc_length.cpp test_examples.cpp test_feed_plan.cpp)
target_include_directories(decas_planner_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(decas_planner_tests PRIVATE decas_planner decas_kernel decas_import decas_test_support GTest::gtest_main)
target_compile_definitions(decas_planner_tests PRIVATE DECAS_EXAMPLES_DIR="${DECAS_EXAMPLES_DIR}")
target_compile_options(decas_planner_tests PRIVATE -Wall -Wextra -Wpedantic)
gtest_discover_tests(decas_planner_tests DISCOVERY_MODE PRE_TEST)
