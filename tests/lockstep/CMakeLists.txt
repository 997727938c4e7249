# Lockstep testbenches (C++ harness, SystemC bench, soak) over the simulation layer (sim/).
# docs/verification.md describes the tests.

set(DECAS_RTL_DIR ${PROJECT_SOURCE_DIR}/rtl)

# decas_lockstep: the cycle-level interface reference, the lockstep driver and the random
# stimulus. It works on decas::sim::Dut&, so it is compiled once for the --cc cores and the
# SystemC bench alike, and it holds no core.
add_library(decas_lockstep STATIC lockstep.cpp)
target_include_directories(decas_lockstep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(decas_lockstep PUBLIC decas_sim_config decas_kernel decas_test_support)
target_compile_options(decas_lockstep PRIVATE -Wall -Wextra)

# Lockstep tests: every case on every verilated core.
add_executable(decas_lockstep_tests test_lockstep.cpp test_backend.cpp)
target_link_libraries(decas_lockstep_tests PRIVATE decas_lockstep decas_sim decas_formats decas_import GTest::gtest GTest::gtest_main)
target_compile_definitions(decas_lockstep_tests PRIVATE DECAS_EXAMPLES_DIR="${DECAS_EXAMPLES_DIR}")
target_compile_options(decas_lockstep_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(decas_lockstep_tests TEST_PREFIX "lockstep." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 LABELS verilator)

# `decas run --backend verilator` against `--backend model`, byte for byte on the step files.
add_executable(decas_cli_backend_tests test_cli_backend.cpp)
target_link_libraries(decas_cli_backend_tests PRIVATE decas_kernel decas_formats decas_import decas_test_support GTest::gtest)
target_compile_options(decas_cli_backend_tests PRIVATE -Wall -Wextra)
# With the default DECAS_VCORE_SETS every random path must fit a core; a reduced build may skip some.
target_compile_definitions(decas_cli_backend_tests PRIVATE DECAS_VCORE_SETS_ARE_DEFAULT=${DECAS_VCORE_SETS_ARE_DEFAULT})
# With decas-systemc built, `--card --backend systemc` runs are compared too.
if(TARGET decas-systemc)
  target_compile_definitions(decas_cli_backend_tests PRIVATE DECAS_HAVE_SYSTEMC_COMMAND=1)
  add_dependencies(decas_cli_backend_tests decas-systemc)
else()
  target_compile_definitions(decas_cli_backend_tests PRIVATE DECAS_HAVE_SYSTEMC_COMMAND=0)
endif()
add_test(NAME lockstep.cli_backend
         COMMAND decas_cli_backend_tests --decas $<TARGET_FILE:decas> --examples ${DECAS_EXAMPLES_DIR}
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/cli_backend_work)
# COST: CTest starts the costly tests first (a fresh tree has no timings), so that a long one
# does not run alone at the end of a parallel run.
set_tests_properties(lockstep.cli_backend PROPERTIES TIMEOUT 600 LABELS verilator COST 30)

# Soak: not in CTest. `decas_lockstep_soak --seed S --iterations N [--core NAME]`.
add_executable(decas_lockstep_soak soak_main.cpp)
target_link_libraries(decas_lockstep_soak PRIVATE decas_lockstep decas_sim GTest::gtest)
target_compile_options(decas_lockstep_soak PRIVATE -Wall -Wextra)

if(DECAS_WITH_SYSTEMC)
  add_subdirectory(systemc)
endif()

# The board wrapper decas_core_synth_top, verilated with a small core, driven through its pins
# (reset button, serial load stream, run pin) and compared with the model at every o_tick.
set(DECAS_SYNTH_TOP_GPARAMS -GDEGREE=3 -GAXES=3 -GM_MAX=8 -GMODE=0)
add_executable(decas_synth_top_tests test_synth_top.cpp)
verilate(decas_synth_top_tests TRACE
  PREFIX Vdecas_core_synth_top
  SOURCES ${DECAS_RTL_DIR}/decas_core_synth_top.v
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${DECAS_RTL_DIR} -y ${DECAS_RTL_DIR}
                 --top-module decas_core_synth_top ${DECAS_SYNTH_TOP_GPARAMS}
  OPT_SLOW -O0)
decas_use_shared_verilator_runtime(decas_synth_top_tests)
target_link_libraries(decas_synth_top_tests PRIVATE decas_lockstep GTest::gtest GTest::gtest_main)
target_compile_definitions(decas_synth_top_tests PRIVATE DECAS_SYNTH_TOP_DEGREE=3 DECAS_SYNTH_TOP_AXES=3
                           DECAS_SYNTH_TOP_M_MAX=8)
# -Wall -Wextra on the test only: the Verilator-generated sources are not warning-free with them.
set_source_files_properties(test_synth_top.cpp PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra")
gtest_discover_tests(decas_synth_top_tests TEST_PREFIX "lockstep.synth_top." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 LABELS verilator)

# The same wrapper with the serial datapath (DATAPATH = 1: decas_serial_core), the same test.
add_executable(decas_synth_top_serial_tests test_synth_top.cpp)
verilate(decas_synth_top_serial_tests TRACE
  PREFIX Vdecas_core_synth_top
  SOURCES ${DECAS_RTL_DIR}/decas_core_synth_top.v
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${DECAS_RTL_DIR} -y ${DECAS_RTL_DIR}
                 --top-module decas_core_synth_top ${DECAS_SYNTH_TOP_GPARAMS} -GDATAPATH=1
  OPT_SLOW -O0)
decas_use_shared_verilator_runtime(decas_synth_top_serial_tests)
target_link_libraries(decas_synth_top_serial_tests PRIVATE decas_lockstep GTest::gtest GTest::gtest_main)
target_compile_definitions(decas_synth_top_serial_tests PRIVATE DECAS_SYNTH_TOP_DEGREE=3 DECAS_SYNTH_TOP_AXES=3
                           DECAS_SYNTH_TOP_M_MAX=8 DECAS_SYNTH_TOP_DATAPATH=1)
set_source_files_properties(test_synth_top.cpp PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra")
gtest_discover_tests(decas_synth_top_serial_tests TEST_PREFIX "lockstep.synth_top_serial." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 LABELS verilator)

# The serial datapath decas_serial_core on its own (test_serial_core.cpp), for three parameter
# sets: (3,3) with two words per register; (7,2) with fractional points, three words for D_1
# and narrower differences that end a word or more below it; (1,2), one word, where the last
# read slot is also the one that gives the direction.
foreach(decas_serial_set "3;3;12;0" "7;2;12;2" "1;2;10;0")
  list(GET decas_serial_set 0 decas_sd)
  list(GET decas_serial_set 1 decas_sa)
  list(GET decas_serial_set 2 decas_sm)
  list(GET decas_serial_set 3 decas_sf)
  set(decas_serial_target decas_serial_core_tests_d${decas_sd}_a${decas_sa}_m${decas_sm}_f${decas_sf})
  add_executable(${decas_serial_target} test_serial_core.cpp)
  verilate(${decas_serial_target} TRACE
    PREFIX Vdecas_serial_core
    SOURCES ${DECAS_RTL_DIR}/decas_serial_core.v
    VERILATOR_ARGS -Wall -O3 --x-assign unique --x-initial unique -I${DECAS_RTL_DIR} -y ${DECAS_RTL_DIR}
                   --top-module decas_serial_core -GDEGREE=${decas_sd} -GAXES=${decas_sa} -GM_MAX=${decas_sm}
                   -GFRAC_BITS=${decas_sf}
    OPT_SLOW -O0)
  decas_use_shared_verilator_runtime(${decas_serial_target})
  target_link_libraries(${decas_serial_target} PRIVATE decas_lockstep GTest::gtest GTest::gtest_main)
  target_compile_definitions(${decas_serial_target} PRIVATE DECAS_SERIAL_DEGREE=${decas_sd} DECAS_SERIAL_AXES=${decas_sa}
                             DECAS_SERIAL_M_MAX=${decas_sm} DECAS_SERIAL_FRAC_BITS=${decas_sf})
  gtest_discover_tests(${decas_serial_target} TEST_PREFIX "lockstep.serial.d${decas_sd}_a${decas_sa}_m${decas_sm}_f${decas_sf}."
                       DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS verilator)
endforeach()

# The feed governor driving the serial datapath (decas_governed_core, DATAPATH = 1:
# decas_serial_core with its D_1 copy), against decas::card::GovernedCoreModel every clock
# (test_governed_serial.cpp). One set: (3,2) at M_MAX 12, two words per register, so that the
# norm also samples the D_1 copy while its words are rewritten.
add_executable(decas_governed_serial_tests test_governed_serial.cpp)
verilate(decas_governed_serial_tests TRACE
  PREFIX Vdecas_governed_core
  SOURCES ${DECAS_RTL_DIR}/decas_governed_core.v
  VERILATOR_ARGS -Wall -O3 --x-assign unique --x-initial unique -I${DECAS_RTL_DIR} -y ${DECAS_RTL_DIR}
                 --top-module decas_governed_core -GDATAPATH=1 -GDEGREE=3 -GAXES=2 -GM_MAX=12
  OPT_SLOW -O0)
decas_use_shared_verilator_runtime(decas_governed_serial_tests)
target_link_libraries(decas_governed_serial_tests PRIVATE decas_lockstep decas_card decas_governor GTest::gtest GTest::gtest_main)
target_compile_definitions(decas_governed_serial_tests PRIVATE DECAS_GOVERNED_SERIAL_DEGREE=3 DECAS_GOVERNED_SERIAL_AXES=2
                           DECAS_GOVERNED_SERIAL_M_MAX=12)
set_source_files_properties(test_governed_serial.cpp PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra")
gtest_discover_tests(decas_governed_serial_tests TEST_PREFIX "lockstep.governed_serial." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 LABELS verilator)

# The governed cores of the simulation layer (decas_governed_core: decas_core + the feed
# governor) in lockstep with the model (InterfaceModel + decas::governor::Governor) every clock.
add_executable(decas_governed_tests test_governed.cpp test_governed_backend.cpp)
target_link_libraries(decas_governed_tests PRIVATE decas_lockstep decas_sim decas_governor decas_import GTest::gtest GTest::gtest_main)
target_compile_options(decas_governed_tests PRIVATE -Wall -Wextra)
# How many governed sets were asked for: every one must be in the registry.
list(LENGTH DECAS_GOVERNED_SETS decas_governed_set_count)
target_compile_definitions(decas_governed_tests PRIVATE DECAS_GOVERNED_SET_COUNT=${decas_governed_set_count})
gtest_discover_tests(decas_governed_tests TEST_PREFIX "lockstep.governed." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 LABELS verilator)
