# The host library (host/, docs/card.md "Host library"): the link client against scripted cards
# and against the card's link model at the pins; the spidev transport's errors without a device.
add_executable(decas_host_tests test_link_client.cpp test_spidev_transport.cpp)
target_link_libraries(decas_host_tests PRIVATE decas_host decas_card GTest::gtest_main)
target_include_directories(decas_host_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/card)  # spi_master.hpp
target_compile_options(decas_host_tests PRIVATE -Wall -Wextra -Wpedantic)
gtest_discover_tests(decas_host_tests TEST_PREFIX "host." DISCOVERY_MODE PRE_TEST PROPERTIES LABELS host)
