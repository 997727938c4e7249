# decas_sccard: the card of `decas run --card --backend systemc` (docs/card.md, "decas run --card"):
# decas_card verilated with --sc at the run card's parameters (DECAS_RUN_CARD_*, the top
# CMakeLists.txt) and clocked by the SystemC kernel. Only the decas-systemc binary links it
# (apps/decas): Verilator's --sc runtime, compiled into this library, and the --cc runtime of
# decas_sim cannot share a process.
add_library(decas_sccard STATIC src/systemc_card.cpp)
target_include_directories(decas_sccard PUBLIC include)
verilate(decas_sccard SYSTEMC
  PREFIX Vsc_decas_card_run
  SOURCES ${DECAS_RTL_DIR}/decas_card.v
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${DECAS_RTL_DIR} -y ${DECAS_RTL_DIR} --top-module decas_card
                 ${DECAS_RUN_CARD_GPARAMS}
  OPT_SLOW -O0)
verilator_link_systemc(decas_sccard)
target_link_libraries(decas_sccard PUBLIC decas_card)
# libsystemc's C++ standard (the top CMakeLists.txt)
target_compile_definitions(decas_sccard PUBLIC SC_CPLUSPLUS=${DECAS_SYSTEMC_CPLUSPLUS})
target_compile_definitions(decas_sccard PRIVATE DECAS_RUN_CARD_AXES=${DECAS_RUN_CARD_AXES})
# -Wall only: with -Wextra the SystemC and Verilator headers warn (unused parameters)
set_source_files_properties(src/systemc_card.cpp PROPERTIES COMPILE_OPTIONS "-Wall")
