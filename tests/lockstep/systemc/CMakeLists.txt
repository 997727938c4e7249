# SystemC lockstep bench: decas_core (3, 3) verilated with --sc, once per mode (exact, paper,
# rational with its default WEIGHT_BITS), in one sc_main
# beside the model wrapped as sc_modules (loader, i_ce driver, model core, checker).
# SYSTEMC_INCLUDE and SYSTEMC_LIBDIR are set by the top-level CMakeLists.txt when unset.
if(NOT DECAS_HAVE_SYSTEMC)  # the top CMakeLists.txt looked for it
  return()
endif()


add_executable(decas_sc_lockstep sc_lockstep.cpp)
foreach(mode_name IN ITEMS exact paper rational)
  set(mode_value ${DECAS_MODE_VALUE_${mode_name}})
  verilate(decas_sc_lockstep SYSTEMC
    PREFIX Vsc_decas_core_d3_a3_${mode_name}
    SOURCES ${DECAS_RTL_DIR}/decas_core.v
    VERILATOR_ARGS ${DECAS_VERILATOR_ARGS} -GDEGREE=3 -GAXES=3 -GM_MAX=${DECAS_VCORE_M_MAX} -GMODE=${mode_value}
    OPT_SLOW -O0)
endforeach()
verilator_link_systemc(decas_sc_lockstep)
# decas_lockstep holds the interface model and the comparisons, no core: the --cc cores and
# their runtime (decas_sim) must not meet the --sc runtime in one binary.
target_link_libraries(decas_sc_lockstep PRIVATE decas_lockstep decas_kernel)
# Debian's libsystemc is built as C++17 (API symbol sc_api_version_2_3_4_cxx201703L); the
# project is C++20 (the model's headers need it), so tell the SystemC headers which API to use.
target_compile_definitions(decas_sc_lockstep PRIVATE DECAS_SC_M_MAX=${DECAS_VCORE_M_MAX}
                           SC_CPLUSPLUS=${DECAS_SYSTEMC_CPLUSPLUS})
add_test(NAME lockstep.systemc_lockstep COMMAND decas_sc_lockstep --seed 1 --segments 400)
set_tests_properties(lockstep.systemc_lockstep PROPERTIES TIMEOUT 300 LABELS verilator COST 20)  # COST: started early

# SystemC lockstep of the governed core (decas_core + the feed governor), (3, 3), every clock,
# with FRAC_BITS = 8 and fractional control points (the core bench above covers FRAC_BITS = 0).
set(DECAS_SC_GOV_M_MAX 8)
set(DECAS_SC_GOV_FRAC_BITS 8)
add_executable(decas_sc_governed sc_governed.cpp)
verilate(decas_sc_governed SYSTEMC
  PREFIX Vsc_decas_governed_core_d3_a3
  SOURCES ${DECAS_RTL_DIR}/decas_governed_core.v
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${DECAS_RTL_DIR} -y ${DECAS_RTL_DIR}
                 --top-module decas_governed_core -GDEGREE=3 -GAXES=3 -GM_MAX=${DECAS_SC_GOV_M_MAX}
                 -GFRAC_BITS=${DECAS_SC_GOV_FRAC_BITS}
  OPT_SLOW -O0)
verilator_link_systemc(decas_sc_governed)
target_link_libraries(decas_sc_governed PRIVATE decas_lockstep decas_kernel decas_governor)
target_compile_definitions(decas_sc_governed PRIVATE DECAS_SC_GOV_M_MAX=${DECAS_SC_GOV_M_MAX}
                           DECAS_SC_GOV_FRAC_BITS=${DECAS_SC_GOV_FRAC_BITS}
                           SC_CPLUSPLUS=${DECAS_SYSTEMC_CPLUSPLUS})
add_test(NAME lockstep.systemc_governed COMMAND decas_sc_governed --seed 1 --segments 200)
set_tests_properties(lockstep.systemc_governed PROPERTIES TIMEOUT 300 LABELS verilator COST 20)

# SystemC lockstep of the feed governor driving the serial datapath (decas_governed_core with
# DATAPATH = 1, docs/governor.md 3.2), (3, 2) at M_MAX 12, every clock against
# decas::card::GovernedCoreModel (Datapath::Serial).
set(DECAS_SC_GOV_SERIAL_M_MAX 12)
add_executable(decas_sc_governed_serial sc_governed_serial.cpp)
verilate(decas_sc_governed_serial SYSTEMC
  PREFIX Vsc_decas_governed_serial_core
  SOURCES ${DECAS_RTL_DIR}/decas_governed_core.v
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${DECAS_RTL_DIR} -y ${DECAS_RTL_DIR}
                 --top-module decas_governed_core -GDATAPATH=1 -GDEGREE=3 -GAXES=2 -GM_MAX=${DECAS_SC_GOV_SERIAL_M_MAX}
  OPT_SLOW -O0)
verilator_link_systemc(decas_sc_governed_serial)
target_link_libraries(decas_sc_governed_serial PRIVATE decas_lockstep decas_kernel decas_governor decas_card)
target_compile_definitions(decas_sc_governed_serial PRIVATE DECAS_SC_GOV_SERIAL_M_MAX=${DECAS_SC_GOV_SERIAL_M_MAX}
                           SC_CPLUSPLUS=${DECAS_SYSTEMC_CPLUSPLUS})
add_test(NAME lockstep.systemc_governed_serial COMMAND decas_sc_governed_serial --seed 1 --segments 120)
set_tests_properties(lockstep.systemc_governed_serial PROPERTIES TIMEOUT 300 LABELS verilator)

# SystemC lockstep of the bare serial datapath (decas_serial_core, docs/rtl.md "Serial
# datapath"), (3,3) at M_MAX 12 (two words per register): every iteration's steps, o_seg_last
# and o_tag against decas::Cascade, and its o_tick exactly serial_clocks_per_iteration() - 1
# edges after its start.
set(DECAS_SC_SERIAL_M_MAX 12)
add_executable(decas_sc_serial sc_serial.cpp)
verilate(decas_sc_serial SYSTEMC
  PREFIX Vsc_decas_serial_core
  SOURCES ${DECAS_RTL_DIR}/decas_serial_core.v
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${DECAS_RTL_DIR} -y ${DECAS_RTL_DIR}
                 --top-module decas_serial_core -GDEGREE=3 -GAXES=3 -GM_MAX=${DECAS_SC_SERIAL_M_MAX}
  OPT_SLOW -O0)
verilator_link_systemc(decas_sc_serial)
target_link_libraries(decas_sc_serial PRIVATE decas_lockstep decas_kernel)
target_compile_definitions(decas_sc_serial PRIVATE DECAS_SC_SERIAL_M_MAX=${DECAS_SC_SERIAL_M_MAX}
                           SC_CPLUSPLUS=${DECAS_SYSTEMC_CPLUSPLUS})
add_test(NAME lockstep.systemc_serial COMMAND decas_sc_serial --seed 1 --segments 600)
set_tests_properties(lockstep.systemc_serial PROPERTIES TIMEOUT 300 LABELS verilator)
