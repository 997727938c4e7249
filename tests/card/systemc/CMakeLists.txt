# SystemC co-simulation of the whole card (docs/card.md, "Card top"): decas_card verilated with
# --sc beside the card model wrapped as an sc_module, the host library's LinkClient driving the
# pins from an SC_THREAD, a checker comparing every output every clock. The scenarios are the
# C++ lockstep's (../card_scenarios.hpp); decas_card_rtl and decas_card_params come from ../.
# SYSTEMC_INCLUDE and SYSTEMC_LIBDIR are set by the top-level CMakeLists.txt when unset.
if(NOT DECAS_HAVE_SYSTEMC)  # the top CMakeLists.txt looked for it
  return()
endif()

add_executable(decas_sc_card sc_card.cpp)
target_include_directories(decas_sc_card PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(gparams ${decas_card_params})
list(TRANSFORM gparams PREPEND "-G")
verilate(decas_sc_card SYSTEMC
  PREFIX Vsc_decas_card
  SOURCES ${decas_card_rtl}
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${PROJECT_SOURCE_DIR}/rtl --top-module decas_card
                 ${gparams}
  OPT_SLOW -O0)
verilator_link_systemc(decas_sc_card)
# The --sc runtime only: no decas_sim (its --cc runtime must not meet this one in one binary).
target_link_libraries(decas_sc_card PRIVATE decas_card decas_host decas_governor GTest::gtest)
set(defines ${decas_card_params})
list(TRANSFORM defines PREPEND "DECAS_CARD_TOP_")
# Debian's libsystemc is built as C++17 (sc_api_version_2_3_4_cxx201703L), the project is C++20.
target_compile_definitions(decas_sc_card PRIVATE ${defines} SC_CPLUSPLUS=${DECAS_SYSTEMC_CPLUSPLUS})
# -Wall only: with -Wextra the SystemC and Verilator headers warn (unused parameters)
set_source_files_properties(sc_card.cpp PROPERTIES COMPILE_OPTIONS "-Wall")

# All scenarios in one simulation, the card reset (i_reset, and the model's reset() at the same
# edge) between them: a Verilated SystemC model cannot be rebuilt inside one process, and a
# process per scenario would verilate nothing less but repeat the elaboration and lose the check
# that a reset of a used card (positions, counters, settings left by the previous scenario), not
# only of a powered-up one, brings RTL and model to the same state.
# `decas_sc_card --scenario NAME` runs one (the names: stream hold estop corrupt lost underrun abort).
add_test(NAME card.systemc.scenarios COMMAND decas_sc_card)
set_tests_properties(card.systemc.scenarios PROPERTIES TIMEOUT 300 LABELS card COST 20)
