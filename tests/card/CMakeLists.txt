# The motion card (docs/card.md): model-only tests of decas_card (the step/dir stage's timing
# checker, the link's frames and pins, the queue and counters, the command unit behind the link
# model), and, with Verilator, each card module in lockstep with its model every clock.
add_executable(decas_card_tests test_pin_timing.cpp test_spi_link_model.cpp test_segment_queue.cpp test_command_unit.cpp
  test_card_model.cpp)
target_link_libraries(decas_card_tests PRIVATE decas_card decas_host GTest::gtest_main)
target_compile_options(decas_card_tests PRIVATE -Wall -Wextra -Wpedantic)
gtest_discover_tests(decas_card_tests TEST_PREFIX "card." DISCOVERY_MODE PRE_TEST PROPERTIES LABELS card)

if(NOT TARGET decas_sim)
  return()
endif()

# decas_card_lockstep(TARGET name SOURCE test.cpp): a lockstep bench (label card; one label only:
# gtest_discover_tests passes a list of labels on as separate properties), to which
# decas_card_verilate adds its verilated modules.
function(decas_card_lockstep)
  cmake_parse_arguments(arg "" "TARGET;SOURCE" "" ${ARGN})
  add_executable(${arg_TARGET} ${arg_SOURCE})
  target_link_libraries(${arg_TARGET} PRIVATE decas_card decas_test_support GTest::gtest GTest::gtest_main)
  # -Wall only: with -Wextra the Verilator runtime headers warn (unused parameters)
  set_source_files_properties(${arg_SOURCE} PROPERTIES COMPILE_OPTIONS "-Wall")
  gtest_discover_tests(${arg_TARGET} TEST_PREFIX "card.lockstep." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 LABELS card)
endfunction()

# decas_card_verilate(TARGET name TOP module SOURCES files... PARAMS P=v ... DEFINE_PREFIX X_):
# verilates one module (class V<module>, traced) into the bench, on the shared Verilator
# runtime, with the parameters P=v; the bench sees each as the macro X_P (its value written once).
function(decas_card_verilate)
  cmake_parse_arguments(arg "" "TARGET;TOP;DEFINE_PREFIX" "SOURCES;PARAMS" ${ARGN})
  set(defines ${arg_PARAMS})
  list(TRANSFORM defines PREPEND "${arg_DEFINE_PREFIX}")
  target_compile_definitions(${arg_TARGET} PRIVATE ${defines})
  list(TRANSFORM arg_PARAMS PREPEND "-G")
  verilate(${arg_TARGET} TRACE
    PREFIX V${arg_TOP}
    SOURCES ${arg_SOURCES}
    VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${PROJECT_SOURCE_DIR}/rtl --top-module ${arg_TOP}
                   ${arg_PARAMS}
    OPT_SLOW -O0)
  decas_use_shared_verilator_runtime(${arg_TARGET})
endfunction()

set(rtl ${PROJECT_SOURCE_DIR}/rtl)

# The step/dir output stage (docs/card.md, "Step/dir output stage").
decas_card_lockstep(TARGET decas_step_stage_tests SOURCE test_step_stage.cpp)
decas_card_verilate(TARGET decas_step_stage_tests TOP decas_step_stage SOURCES ${rtl}/decas_step_stage.v
  PARAMS AXES=3 TIMING_BITS=8 DEFINE_PREFIX DECAS_STEP_STAGE_)

# The host link (docs/card.md, "Host link").
decas_card_lockstep(TARGET decas_spi_link_tests SOURCE test_spi_link.cpp)
decas_card_verilate(TARGET decas_spi_link_tests TOP decas_spi_link SOURCES ${rtl}/decas_spi_link.v ${rtl}/decas_crc16.v
  PARAMS MAX_PAYLOAD=16 DEFINE_PREFIX DECAS_SPI_LINK_)

# The segment queue and the position counters (one bench, two verilated models).
decas_card_lockstep(TARGET decas_queue_lockstep_tests SOURCE test_queue_lockstep.cpp)
decas_card_verilate(TARGET decas_queue_lockstep_tests TOP decas_segment_queue SOURCES ${rtl}/decas_segment_queue.v
  PARAMS DEPTH_LOG2=4 DEFINE_PREFIX DECAS_QUEUE_)
decas_card_verilate(TARGET decas_queue_lockstep_tests TOP decas_position_counters
  SOURCES ${rtl}/decas_position_counters.v PARAMS AXES=3 POSITION_BITS=8 DEFINE_PREFIX DECAS_COUNTERS_)

# The command unit (docs/card.md, "Command unit"), fed by the link model driven at its pins.
decas_card_lockstep(TARGET decas_card_cmd_tests SOURCE test_card_cmd_lockstep.cpp)
decas_card_verilate(TARGET decas_card_cmd_tests TOP decas_card_cmd SOURCES ${rtl}/decas_card_cmd.v
  PARAMS AXES=3 TIMING_BITS=8 QUEUE_DEPTH_LOG2=4 DEGREE=5 M_MAX=13 FRAC_BITS=4 MAX_PAYLOAD=64 DEFINE_PREFIX DECAS_CARD_CMD_)

# The whole card (docs/card.md, "Card top") against the card model at the pins, driven by the
# host library's link client.
decas_card_lockstep(TARGET decas_card_lockstep_tests SOURCE test_card_lockstep.cpp)
target_link_libraries(decas_card_lockstep_tests PRIVATE decas_host)
# The card's sources and the parameters both card benches (this one, systemc/) verilate it with.
set(decas_card_rtl
    ${rtl}/decas_card.v ${rtl}/decas_sync.v ${rtl}/decas_spi_link.v ${rtl}/decas_crc16.v ${rtl}/decas_card_cmd.v
    ${rtl}/decas_segment_queue.v ${rtl}/decas_governed_core.v ${rtl}/decas_core.v ${rtl}/decas_governor.v
    ${rtl}/decas_gov_norm.v ${rtl}/decas_gov_cordic.v ${rtl}/decas_load_buffer.v ${rtl}/decas_exact_axis.v
    ${rtl}/decas_paper_axis.v ${rtl}/decas_paper_integrator.v ${rtl}/decas_rational_axis.v
    ${rtl}/decas_rational_weight.v ${rtl}/decas_bit_select.v ${rtl}/decas_step_stage.v ${rtl}/decas_position_counters.v
    ${rtl}/decas_feed_override.v ${rtl}/decas_gov_stop.v ${rtl}/decas_ahead_length.v)
set(decas_card_params DEGREE=3 AXES=3 M_MAX=12 FRAC_BITS=0 QUEUE_DEPTH_LOG2=6 TIMING_BITS=8 MAX_PAYLOAD=255)
decas_card_verilate(TARGET decas_card_lockstep_tests TOP decas_card SOURCES ${decas_card_rtl}
  PARAMS ${decas_card_params} DEFINE_PREFIX DECAS_CARD_TOP_)

# The same card as a SystemC co-simulation, with the same scenarios.
if(DECAS_WITH_SYSTEMC)
  add_subdirectory(systemc)
endif()
