# The motion card (docs/card.md): model-only tests of decas_card, and, with Verilator, the
# output stage rtl/decas_step_stage.v in lockstep with decas::card::StepStage every clock.
add_executable(decas_card_tests test_pin_timing.cpp)
target_link_libraries(decas_card_tests PRIVATE decas_card GTest::gtest_main)
target_compile_options(decas_card_tests PRIVATE -Wall -Wextra -Wpedantic)
gtest_discover_tests(decas_card_tests TEST_PREFIX "card." DISCOVERY_MODE PRE_TEST PROPERTIES LABELS card)
# The host link (docs/card.md, "Host link"): frames, CRC, the link driven at its pins.
target_sources(decas_card_tests PRIVATE test_spi_link_model.cpp)

if(TARGET decas_sim)
  set(DECAS_STEP_STAGE_AXES 3)
  set(DECAS_STEP_STAGE_TIMING_BITS 8)
  add_executable(decas_step_stage_tests test_step_stage.cpp)
  verilate(decas_step_stage_tests ${decas_trace_option} TRACE
    PREFIX Vdecas_step_stage
    SOURCES ${PROJECT_SOURCE_DIR}/rtl/decas_step_stage.v
    VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${PROJECT_SOURCE_DIR}/rtl --top-module decas_step_stage
                   -GAXES=${DECAS_STEP_STAGE_AXES} -GTIMING_BITS=${DECAS_STEP_STAGE_TIMING_BITS}
    OPT_SLOW -O1)
  decas_use_shared_verilator_runtime(decas_step_stage_tests)
  target_link_libraries(decas_step_stage_tests PRIVATE decas_card GTest::gtest GTest::gtest_main)
  target_compile_definitions(decas_step_stage_tests PRIVATE DECAS_STEP_STAGE_AXES=${DECAS_STEP_STAGE_AXES}
                             DECAS_STEP_STAGE_TIMING_BITS=${DECAS_STEP_STAGE_TIMING_BITS})
  # -Wall only: with -Wextra the Verilator runtime headers warn (unused parameters)
  set_source_files_properties(test_step_stage.cpp PROPERTIES COMPILE_OPTIONS "-Wall")
  gtest_discover_tests(decas_step_stage_tests TEST_PREFIX "card.lockstep." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 LABELS "card;verilator")
endif()

# The host link (docs/card.md, "Host link"): rtl/decas_spi_link.v in lockstep with
# decas::card::SpiLink every clock.
if(TARGET decas_sim)
  set(DECAS_SPI_LINK_MAX_PAYLOAD 16)
  add_executable(decas_spi_link_tests test_spi_link.cpp)
  verilate(decas_spi_link_tests ${decas_trace_option} TRACE
    PREFIX Vdecas_spi_link
    SOURCES ${PROJECT_SOURCE_DIR}/rtl/decas_spi_link.v ${PROJECT_SOURCE_DIR}/rtl/decas_crc16.v
    VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${PROJECT_SOURCE_DIR}/rtl --top-module decas_spi_link
                   -GMAX_PAYLOAD=${DECAS_SPI_LINK_MAX_PAYLOAD}
    OPT_SLOW -O1)
  decas_use_shared_verilator_runtime(decas_spi_link_tests)
  target_link_libraries(decas_spi_link_tests PRIVATE decas_card GTest::gtest GTest::gtest_main)
  target_compile_definitions(decas_spi_link_tests PRIVATE DECAS_SPI_LINK_MAX_PAYLOAD=${DECAS_SPI_LINK_MAX_PAYLOAD})
  # -Wall only: with -Wextra the Verilator runtime headers warn (unused parameters)
  set_source_files_properties(test_spi_link.cpp PROPERTIES COMPILE_OPTIONS "-Wall")
  gtest_discover_tests(decas_spi_link_tests TEST_PREFIX "card.lockstep." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 LABELS "card;verilator")
endif()

# The segment queue and the position counters (docs/card.md): model-only tests in
# decas_card_tests, and, with Verilator, rtl/decas_segment_queue.v and
# rtl/decas_position_counters.v in lockstep with decas::card::SegmentQueue and
# decas::card::PositionCounters every clock (one executable, two verilated models).
target_sources(decas_card_tests PRIVATE test_segment_queue.cpp)
if(TARGET decas_sim)
  set(DECAS_QUEUE_DEPTH_LOG2 4)
  set(DECAS_COUNTERS_AXES 3)
  set(DECAS_COUNTERS_POSITION_BITS 8)
  add_executable(decas_queue_lockstep_tests test_queue_lockstep.cpp)
  verilate(decas_queue_lockstep_tests ${decas_trace_option} TRACE
    PREFIX Vdecas_segment_queue
    SOURCES ${PROJECT_SOURCE_DIR}/rtl/decas_segment_queue.v
    VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${PROJECT_SOURCE_DIR}/rtl --top-module decas_segment_queue
                   -GDEPTH_LOG2=${DECAS_QUEUE_DEPTH_LOG2}
    OPT_SLOW -O1)
  verilate(decas_queue_lockstep_tests ${decas_trace_option} TRACE
    PREFIX Vdecas_position_counters
    SOURCES ${PROJECT_SOURCE_DIR}/rtl/decas_position_counters.v
    VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${PROJECT_SOURCE_DIR}/rtl --top-module decas_position_counters
                   -GAXES=${DECAS_COUNTERS_AXES} -GPOSITION_BITS=${DECAS_COUNTERS_POSITION_BITS}
    OPT_SLOW -O1)
  decas_use_shared_verilator_runtime(decas_queue_lockstep_tests)
  target_link_libraries(decas_queue_lockstep_tests PRIVATE decas_card GTest::gtest GTest::gtest_main)
  target_compile_definitions(decas_queue_lockstep_tests PRIVATE DECAS_QUEUE_DEPTH_LOG2=${DECAS_QUEUE_DEPTH_LOG2}
                             DECAS_COUNTERS_AXES=${DECAS_COUNTERS_AXES}
                             DECAS_COUNTERS_POSITION_BITS=${DECAS_COUNTERS_POSITION_BITS})
  # -Wall only: with -Wextra the Verilator runtime headers warn (unused parameters)
  set_source_files_properties(test_queue_lockstep.cpp PROPERTIES COMPILE_OPTIONS "-Wall")
  gtest_discover_tests(decas_queue_lockstep_tests TEST_PREFIX "card.lockstep." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 LABELS "card;verilator")
endif()

# The command unit (docs/card.md, "Command unit"): model tests behind the link model in
# decas_card_tests, and, with Verilator, rtl/decas_card_cmd.v in lockstep with
# decas::card::CommandUnit every clock, both fed by the link model driven at its pins.
target_sources(decas_card_tests PRIVATE test_command_unit.cpp)
if(TARGET decas_sim)
  set(DECAS_CARD_CMD_AXES 3)
  set(DECAS_CARD_CMD_TIMING_BITS 8)
  set(DECAS_CARD_CMD_QUEUE_DEPTH_LOG2 4)
  add_executable(decas_card_cmd_tests test_card_cmd_lockstep.cpp)
  verilate(decas_card_cmd_tests ${decas_trace_option} TRACE
    PREFIX Vdecas_card_cmd
    SOURCES ${PROJECT_SOURCE_DIR}/rtl/decas_card_cmd.v
    VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${PROJECT_SOURCE_DIR}/rtl --top-module decas_card_cmd
                   -GAXES=${DECAS_CARD_CMD_AXES} -GTIMING_BITS=${DECAS_CARD_CMD_TIMING_BITS}
                   -GQUEUE_DEPTH_LOG2=${DECAS_CARD_CMD_QUEUE_DEPTH_LOG2}
    OPT_SLOW -O1)
  decas_use_shared_verilator_runtime(decas_card_cmd_tests)
  target_link_libraries(decas_card_cmd_tests PRIVATE decas_card GTest::gtest GTest::gtest_main)
  target_compile_definitions(decas_card_cmd_tests PRIVATE DECAS_CARD_CMD_AXES=${DECAS_CARD_CMD_AXES}
                             DECAS_CARD_CMD_TIMING_BITS=${DECAS_CARD_CMD_TIMING_BITS}
                             DECAS_CARD_CMD_QUEUE_DEPTH_LOG2=${DECAS_CARD_CMD_QUEUE_DEPTH_LOG2})
  # -Wall only: with -Wextra the Verilator runtime headers warn (unused parameters)
  set_source_files_properties(test_card_cmd_lockstep.cpp PROPERTIES COMPILE_OPTIONS "-Wall")
  gtest_discover_tests(decas_card_cmd_tests TEST_PREFIX "card.lockstep." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 LABELS "card;verilator")
endif()
