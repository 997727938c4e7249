# Governor tests (GoogleTest): constants, the norm and its pipeline, the registers clock by clock,
# the host rounding and governed runs (docs/governor.md); the serial datapath's run against the
# card's governed-core model (decas_card).
add_executable(decas_governor_tests test_governor_core.cpp test_governed_run.cpp test_governed_serial_run.cpp)
target_link_libraries(decas_governor_tests PRIVATE decas_governor decas_card decas_planner decas_kernel decas_test_support
                      GTest::gtest_main)
target_compile_options(decas_governor_tests PRIVATE -Wall -Wextra -Wpedantic)
gtest_discover_tests(decas_governor_tests DISCOVERY_MODE PRE_TEST)
