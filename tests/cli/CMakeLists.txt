# The decas command end to end (GoogleTest driving the binary), and the layering checks.
# decas_add_cli_test(TARGET SOURCE): a GoogleTest program that drives the built `decas`
# (DECAS_BINARY) on the bundled examples (DECAS_EXAMPLES_DIR).
function(decas_add_cli_test target source)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE decas_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(${target} PRIVATE
    DECAS_BINARY="$<TARGET_FILE:decas>" DECAS_EXAMPLES_DIR="${DECAS_EXAMPLES_DIR}")
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  add_dependencies(${target} decas)
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST)
endfunction()

decas_add_cli_test(decas_cli_tests test_cli.cpp)
# The chord baseline through the command (--interpolator chords, check of its step file).
decas_add_cli_test(decas_cli_chords_tests test_cli_chords.cpp)
# Governed runs through the command (--feed, --accel: tick=clock step files, the feed measured).
decas_add_cli_test(decas_cli_feed_tests test_cli_feed.cpp)
# Fractional control points and exact subdivision through the command (--fraction-bits, --m-max).
decas_add_cli_test(decas_cli_fraction_tests test_cli_fraction.cpp)
# Runs through the motion card (--card: host library, link, queue, governor, step/dir stage).
decas_add_cli_test(decas_cli_card_tests test_cli_card.cpp)
target_link_libraries(decas_cli_card_tests PRIVATE decas_card)  # its pin timing checker reads the --pins VCD

# Layering: the shipped command links no test code (no symbol of the lockstep benches, of
# GoogleTest or of the test support library), and no kernel header includes a higher layer.
add_test(NAME layering.command_links_no_test_code
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_no_test_symbols $<TARGET_FILE:decas>)
if(TARGET decas-systemc)
  add_test(NAME layering.systemc_command_links_no_test_code
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_no_test_symbols $<TARGET_FILE:decas-systemc>)
endif()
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
