# The decas command end to end (GoogleTest driving the binary), and the layering checks.
add_executable(decas_cli_tests test_cli.cpp)
target_link_libraries(decas_cli_tests PRIVATE decas_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(decas_cli_tests PRIVATE
  DECAS_BINARY="$<TARGET_FILE:decas>" DECAS_EXAMPLES_DIR="${DECAS_EXAMPLES_DIR}")
add_dependencies(decas_cli_tests decas)
gtest_discover_tests(decas_cli_tests DISCOVERY_MODE PRE_TEST)

# The chord baseline through the command (--interpolator chords, check of its step file).
add_executable(decas_cli_chords_tests test_cli_chords.cpp)
target_link_libraries(decas_cli_chords_tests PRIVATE decas_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(decas_cli_chords_tests PRIVATE
  DECAS_BINARY="$<TARGET_FILE:decas>" DECAS_EXAMPLES_DIR="${DECAS_EXAMPLES_DIR}")
target_compile_options(decas_cli_chords_tests PRIVATE -Wall -Wextra -Wpedantic)
add_dependencies(decas_cli_chords_tests decas)
gtest_discover_tests(decas_cli_chords_tests DISCOVERY_MODE PRE_TEST)

# Governed runs through the command (--feed, --accel: tick=clock step files, the feed measured).
add_executable(decas_cli_feed_tests test_cli_feed.cpp)
target_link_libraries(decas_cli_feed_tests PRIVATE decas_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(decas_cli_feed_tests PRIVATE
  DECAS_BINARY="$<TARGET_FILE:decas>" DECAS_EXAMPLES_DIR="${DECAS_EXAMPLES_DIR}")
target_compile_options(decas_cli_feed_tests PRIVATE -Wall -Wextra -Wpedantic)
add_dependencies(decas_cli_feed_tests decas)
gtest_discover_tests(decas_cli_feed_tests DISCOVERY_MODE PRE_TEST)

# Fractional control points and exact subdivision through the command (--fraction-bits, --m-max).
add_executable(decas_cli_fraction_tests test_cli_fraction.cpp)
target_link_libraries(decas_cli_fraction_tests PRIVATE decas_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(decas_cli_fraction_tests PRIVATE
  DECAS_BINARY="$<TARGET_FILE:decas>" DECAS_EXAMPLES_DIR="${DECAS_EXAMPLES_DIR}")
target_compile_options(decas_cli_fraction_tests PRIVATE -Wall -Wextra -Wpedantic)
add_dependencies(decas_cli_fraction_tests decas)
gtest_discover_tests(decas_cli_fraction_tests DISCOVERY_MODE PRE_TEST)

# Layering: the shipped command links no test code (no symbol of the lockstep benches, of
# GoogleTest or of the test support library), and no kernel header includes a higher layer.
add_test(NAME layering.command_links_no_test_code
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_no_test_symbols $<TARGET_FILE:decas>)
add_test(NAME layering.includes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layer_includes ${PROJECT_SOURCE_DIR})

# Installation: `cmake --install` into a temporary prefix, then a separate project builds
# against it with find_package(decas) (tests/cli/consumer). Not in a sanitizer tree: the
# consumer is built without the sanitizer runtime the installed libraries need.
if(NOT DECAS_SANITIZE)
  add_test(NAME install.find_package_consumer
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_install ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/install_check)
  set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 300)
endif()
