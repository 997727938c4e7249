# RTL lint and synthesis tests (docs/rtl.md, docs/synthesis.md).
#
#   rtl_lint_*      verilator --lint-only -Wall on decas_core for several parameter sets, both
#                   modes, on decas_governed_core (the core under the feed governor) for the
#                   same sets, and on the board wrappers (needs verilator).
#   rtl_reject_*    a bad parameter must stop elaboration (WILL_FAIL), in Verilator and Yosys.
#   rtl_synth_*     Yosys synth_ice40 of decas_core (3,3) exact: fails on a latch or on more
#                   logic cells than the UP5K has (needs yosys; ~10 s); of the card's board top
#                   decas_card_top (~40 s): no latch, its PLL and block RAMs in the netlist.
#   rtl_pnr_*       nextpnr-ice40 place and route of the wrapper on the UP5K (label "pnr";
#                   ~30 s; needs nextpnr-ice40). Exclude with  ctest -LE pnr.
#   rtl_formal_*    scripts/formal, one test per job (label "formal"): the `ifdef FORMAL
#                   properties of the RTL, BMC + k-induction + covers with yosys-smtbmc and z3
#                   (docs/formal.md; ~2.5 min in all for the core, plus ~2 min for the feed
#                   governor's jobs gov_cordic, governor_a1/a2 on an idle machine). Needs yosys,
#                   yosys-smtbmc and z3.
#                   Run only these:  ctest -L formal
#   rtl_fusesoc_core  rtl/check_fusesoc_core.py on the FuseSoC core file rtl/decas.core: CAPI=2
#                   header, every file named exists, every rtl/*.v and *.vh listed (needs
#                   python3 and python3-yaml; FuseSoC itself is not needed).

set(DECAS_RTL_DIR ${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB DECAS_RTL_SOURCES CONFIGURE_DEPENDS ${DECAS_RTL_DIR}/*.v)
set(DECAS_SYNTH_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/synth)

# The FuseSoC core file is checked statically (FuseSoC is not a build dependency).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import yaml"
                  RESULT_VARIABLE decas_python_yaml_rc OUTPUT_QUIET ERROR_QUIET)
  if(decas_python_yaml_rc EQUAL 0)
    add_test(NAME rtl_fusesoc_core
      COMMAND ${Python3_EXECUTABLE} ${DECAS_RTL_DIR}/check_fusesoc_core.py ${DECAS_RTL_DIR}/decas.core)
  else()
    message(STATUS "rtl: python3-yaml not found, rtl_fusesoc_core test skipped")
  endif()
else()
  message(STATUS "rtl: python3 not found, rtl_fusesoc_core test skipped")
endif()

# Formal property checks: one CTest per enabled job of scripts/formal.
set(DECAS_FORMAL_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/formal)
find_program(DECAS_FORMAL_YOSYS yosys)
find_program(DECAS_YOSYS_SMTBMC yosys-smtbmc)
find_program(DECAS_Z3 z3)
if(DECAS_FORMAL_YOSYS AND DECAS_YOSYS_SMTBMC AND DECAS_Z3)
  execute_process(COMMAND ${DECAS_FORMAL_SCRIPT} --names
                  OUTPUT_VARIABLE decas_formal_jobs RESULT_VARIABLE decas_formal_rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT decas_formal_rc EQUAL 0 OR decas_formal_jobs STREQUAL "")
    message(FATAL_ERROR "rtl: scripts/formal --names failed")
  endif()
  string(REPLACE "\n" ";" decas_formal_jobs "${decas_formal_jobs}")
  foreach(job IN LISTS decas_formal_jobs)
    add_test(NAME rtl_formal_${job}
      COMMAND ${DECAS_FORMAL_SCRIPT} --workdir ${CMAKE_CURRENT_BINARY_DIR}/formal ${job})
    set_tests_properties(rtl_formal_${job} PROPERTIES LABELS formal TIMEOUT 600 COST 100)  # started first: the longest tests
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DECAS_FORMAL_SCRIPT})
else()
  message(STATUS "rtl: yosys, yosys-smtbmc or z3 not found, formal tests (rtl_formal_*) skipped")
endif()

# Parameter sets DEGREE:AXES:M_MAX linted in all three modes (exact, paper, rational).
# 5:1:2, 8:2:3, 15:1:1: paper corrections 2r >= 2^M_MAX (a wider integrand register).
# 3:4:20, 2:5:20: AXES 4 and 5; 9:2:20, 11:1:16: degrees above 7.
set(DECAS_LINT_SETS 1:2:20 3:3:20 5:2:20 7:3:20 3:6:20 1:1:1 15:6:30 5:1:2 8:2:3 15:1:1 3:4:20 2:5:20 9:2:20 11:1:16)

if(DECAS_WITH_VERILATOR)
  find_program(DECAS_VERILATOR verilator)
  if(DECAS_VERILATOR)
    foreach(set IN LISTS DECAS_LINT_SETS)
      string(REPLACE ":" ";" p "${set}")
      list(GET p 0 degree)
      list(GET p 1 axes)
      list(GET p 2 m_max)
      foreach(mode 0 1 2)
        if(mode EQUAL 0)
          set(mode_name exact)
        elseif(mode EQUAL 1)
          set(mode_name paper)
        else()
          set(mode_name rational)
        endif()
        add_test(NAME rtl_lint_core_d${degree}_a${axes}_m${m_max}_${mode_name}
          COMMAND ${DECAS_VERILATOR} --lint-only -Wall -I${DECAS_RTL_DIR}
                  -GDEGREE=${degree} -GAXES=${axes} -GM_MAX=${m_max} -GMODE=${mode}
                  --top-module decas_core ${DECAS_RTL_SOURCES}
          WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      endforeach()
    endforeach()
    # The governed core (decas_core exact + decas_governor, docs/governor.md) on every set.
    foreach(set IN LISTS DECAS_LINT_SETS)
      string(REPLACE ":" ";" p "${set}")
      list(GET p 0 degree)
      list(GET p 1 axes)
      list(GET p 2 m_max)
      add_test(NAME rtl_lint_governed_core_d${degree}_a${axes}_m${m_max}
        COMMAND ${DECAS_VERILATOR} --lint-only -Wall -I${DECAS_RTL_DIR}
                -GDEGREE=${degree} -GAXES=${axes} -GM_MAX=${m_max}
                --top-module decas_governed_core ${DECAS_RTL_SOURCES}
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    endforeach()
    # Rational mode (docs/algorithm.md 7) with fraction bits and WEIGHT_BITS at both ends.
    foreach(set 3:3:20:8:31 1:1:1:0:1 15:6:30:16:32 9:4:8:8:32)
      string(REPLACE ":" ";" p "${set}")
      list(GET p 0 degree)
      list(GET p 1 axes)
      list(GET p 2 m_max)
      list(GET p 3 frac_bits)
      list(GET p 4 weight_bits)
      add_test(NAME rtl_lint_core_d${degree}_a${axes}_m${m_max}_rational_f${frac_bits}_w${weight_bits}
        COMMAND ${DECAS_VERILATOR} --lint-only -Wall -I${DECAS_RTL_DIR}
                -GDEGREE=${degree} -GAXES=${axes} -GM_MAX=${m_max} -GMODE=2 -GFRAC_BITS=${frac_bits}
                -GWEIGHT_BITS=${weight_bits} --top-module decas_core ${DECAS_RTL_SOURCES}
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    endforeach()
    # FRAC_BITS (docs/algorithm.md 4.7): exact mode with fraction bits, core and governed core.
    foreach(set 3:3:20:8 5:2:20:16 1:1:1:8 15:6:30:16)
      string(REPLACE ":" ";" p "${set}")
      list(GET p 0 degree)
      list(GET p 1 axes)
      list(GET p 2 m_max)
      list(GET p 3 frac_bits)
      foreach(top decas_core decas_governed_core)
        add_test(NAME rtl_lint_${top}_d${degree}_a${axes}_m${m_max}_f${frac_bits}
          COMMAND ${DECAS_VERILATOR} --lint-only -Wall -I${DECAS_RTL_DIR}
                  -GDEGREE=${degree} -GAXES=${axes} -GM_MAX=${m_max} -GFRAC_BITS=${frac_bits}
                  --top-module ${top} ${DECAS_RTL_SOURCES}
          WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      endforeach()
    endforeach()
    add_test(NAME rtl_lint_governed_synth_top
      COMMAND ${DECAS_VERILATOR} --lint-only -Wall -I${DECAS_RTL_DIR}
              --top-module decas_governed_synth_top ${DECAS_RTL_SOURCES}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    add_test(NAME rtl_lint_governed_synth_top_serial
      COMMAND ${DECAS_VERILATOR} --lint-only -Wall -I${DECAS_RTL_DIR} -GDATAPATH=1
              --top-module decas_governed_synth_top ${DECAS_RTL_SOURCES}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    foreach(mode 0 1)
      add_test(NAME rtl_lint_synth_top_mode${mode}
        COMMAND ${DECAS_VERILATOR} --lint-only -Wall -I${DECAS_RTL_DIR} -GMODE=${mode} -GCE_DIV=12
                --top-module decas_core_synth_top ${DECAS_RTL_SOURCES}
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    endforeach()
    # Illegal parameters must not elaborate.
    # FRAC_BITS=-1, FRAC_BITS=17; MODE=1;FRAC_BITS=8: paper mode with fraction bits; MODE=3: no
    # such mode; WEIGHT_BITS=0, 33: outside 1 .. DECAS_MAX_WEIGHT_BITS.
    foreach(bad DEGREE=0 DEGREE=16 AXES=0 AXES=7 M_MAX=0 M_MAX=31 MODE=3 FRAC_BITS=-1 FRAC_BITS=17 "MODE=1,FRAC_BITS=8"
                WEIGHT_BITS=0 "MODE=2,WEIGHT_BITS=33")
      string(REPLACE "=" "_" bad_name "${bad}")
      string(REPLACE "," "_" bad_name "${bad_name}")
      string(REPLACE "-" "m" bad_name "${bad_name}")
      string(REPLACE "," ";-G" bad_args "-G${bad}")
      add_test(NAME rtl_reject_verilator_${bad_name}
        COMMAND ${DECAS_VERILATOR} --lint-only -I${DECAS_RTL_DIR} ${bad_args}
                --top-module decas_core ${DECAS_RTL_SOURCES}
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties(rtl_reject_verilator_${bad_name} PROPERTIES WILL_FAIL TRUE)
    endforeach()
    # MODE=2: the governor does not take rational cores (decas_governed_core stops it).
    foreach(bad DEGREE=0 AXES=7 M_MAX=31 FRAC_BITS=17 MODE=2)
      string(REPLACE "=" "_" bad_name "${bad}")
      add_test(NAME rtl_reject_verilator_governed_${bad_name}
        COMMAND ${DECAS_VERILATOR} --lint-only -I${DECAS_RTL_DIR} -G${bad}
                --top-module decas_governed_core ${DECAS_RTL_SOURCES}
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties(rtl_reject_verilator_governed_${bad_name} PROPERTIES WILL_FAIL TRUE)
    endforeach()
  else()
    message(STATUS "rtl: verilator not found, RTL lint tests skipped")
  endif()
endif()

if(DECAS_WITH_SYNTH)
  find_program(DECAS_YOSYS yosys)
  find_program(DECAS_NEXTPNR_ICE40 nextpnr-ice40)
  if(DECAS_YOSYS)
    add_test(NAME rtl_synth_core_d3_a3_exact_up5k
      COMMAND ${DECAS_SYNTH_SCRIPT} --top decas_core --device up5k --no-pnr
              -G DEGREE=3 -G AXES=3 -G MODE=0 --max-lc 5280
              --outdir ${CMAKE_CURRENT_BINARY_DIR}/synth_core_d3_a3_exact)
    set_tests_properties(rtl_synth_core_d3_a3_exact_up5k PROPERTIES LABELS synth TIMEOUT 180)
    # The sources joined with spaces: inside the quoted Yosys script a CMake list would be
    # joined with ';' and read as one (missing) file name.
    list(JOIN DECAS_RTL_SOURCES " " decas_rtl_sources_spaced)
    foreach(bad DEGREE=16 AXES=7 M_MAX=31 MODE=3 FRAC_BITS=17 WEIGHT_BITS=33 FAST_VEL_CHECK=2)
      string(REPLACE "=" "_" bad_name "${bad}")
      string(REPLACE "=" ";" bad_kv "${bad}")
      list(GET bad_kv 0 bad_param)
      list(GET bad_kv 1 bad_value)
      add_test(NAME rtl_reject_yosys_${bad_name}
        COMMAND ${DECAS_YOSYS} -q -p
                "read_verilog -I${DECAS_RTL_DIR} ${decas_rtl_sources_spaced}; chparam -set ${bad_param} ${bad_value} decas_core; hierarchy -check -top decas_core"
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties(rtl_reject_yosys_${bad_name} PROPERTIES WILL_FAIL TRUE LABELS synth)
    endforeach()
    # The card's board top with the PLL primitives (Yosys's cells_sim.v blackboxes): the UP5K
    # one synthesised (~40 s; the card does not fit either part at (3,3), docs/synthesis.md, so
    # the test checks what the netlist must hold, not the fit: no latch, the PLL, and the
    # queue's 512 entries of 34 bits in five 512 x 8 block RAMs), the HX8K one (SB_PLL40_CORE)
    # elaborated, and a VCO outside 533 .. 1066 MHz refused.
    add_test(NAME rtl_synth_card_top_d3_a3_up5k
      COMMAND ${DECAS_SYNTH_SCRIPT} --top decas_card_top --device up5k --no-pnr
              -G M_MAX=20 -G QUEUE_DEPTH_LOG2=9
              --outdir ${CMAKE_CURRENT_BINARY_DIR}/synth_card_top_d3_a3_up5k)
    set_tests_properties(rtl_synth_card_top_d3_a3_up5k PROPERTIES LABELS synth TIMEOUT 300
      PASS_REGULAR_EXPRESSION "\"latches\": 0, .*\"SB_PLL40_PAD\": 1,.*\"ebr\": 5}")
    # The serial datapath keeps its registers in block RAM: (7,3) at M_MAX 20 is two RAMs of
    # 40 x 32 bits per axis, each two SB_RAM40_4K (256 x 16): 12 in all.
    add_test(NAME rtl_synth_serial_d7_a3_up5k
      COMMAND ${DECAS_SYNTH_SCRIPT} --device up5k --no-pnr -G DATAPATH=1 -G DEGREE=7 -G AXES=3 --max-lc 5280
              --outdir ${CMAKE_CURRENT_BINARY_DIR}/synth_serial_d7_a3_up5k)
    set_tests_properties(rtl_synth_serial_d7_a3_up5k PROPERTIES LABELS synth TIMEOUT 300
      PASS_REGULAR_EXPRESSION "\"latches\": 0, .*\"ebr\": 12}")
    set(decas_card_top_hierarchy "read_verilog -lib -specify +/ice40/cells_sim.v; read_verilog -I${DECAS_RTL_DIR} ${decas_rtl_sources_spaced}")
    add_test(NAME rtl_yosys_card_top_pll_core
      COMMAND ${DECAS_YOSYS} -q -p
              "${decas_card_top_hierarchy}; chparam -set PLL 2 -set LED_ACTIVE_LOW 0 decas_card_top; hierarchy -check -top decas_card_top; select -assert-count 1 t:SB_PLL40_CORE"
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(rtl_yosys_card_top_pll_core PROPERTIES LABELS synth)
    add_test(NAME rtl_reject_yosys_card_top_vco
      COMMAND ${DECAS_YOSYS} -q -p
              "${decas_card_top_hierarchy}; chparam -set PLL 1 -set DIVF 10 decas_card_top; hierarchy -check -top decas_card_top"
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(rtl_reject_yosys_card_top_vco PROPERTIES WILL_FAIL TRUE LABELS synth)
    if(DECAS_NEXTPNR_ICE40)
      add_test(NAME rtl_pnr_synth_top_d3_a3_exact_up5k
        COMMAND ${DECAS_SYNTH_SCRIPT} --device up5k -G DEGREE=3 -G AXES=3 -G MODE=0 --max-lc 5280
                --outdir ${CMAKE_CURRENT_BINARY_DIR}/pnr_synth_top_d3_a3_exact_up5k)
      set_tests_properties(rtl_pnr_synth_top_d3_a3_exact_up5k PROPERTIES LABELS "synth;pnr" TIMEOUT 300)
    endif()
    # The synthesis table of docs/synthesis.md (slow, not a test): cmake --build . --target synth_table
    add_custom_target(synth_table
      COMMAND ${CMAKE_COMMAND} -E echo "See docs/synthesis.md for the commands; running them:"
      COMMAND ${DECAS_SYNTH_SCRIPT} --device up5k --freq 24 -G DEGREE=3 -G AXES=3 -G MODE=0
      COMMAND ${DECAS_SYNTH_SCRIPT} --device hx8k --freq 48 -G DEGREE=3 -G AXES=3 -G MODE=0
      COMMAND ${DECAS_SYNTH_SCRIPT} --device up5k --freq 24 -G DEGREE=3 -G AXES=3 -G MODE=1
      COMMAND ${DECAS_SYNTH_SCRIPT} --device hx8k --freq 48 -G DEGREE=3 -G AXES=3 -G MODE=1
      USES_TERMINAL)
  else()
    message(STATUS "rtl: yosys not found, synthesis tests skipped")
  endif()
endif()

# The card's modules (docs/card.md): each linted (-Wall) at its parameter extremes, and each
# illegal value must stop elaboration. decas_card_module_checks(NAME name TOP module SOURCES
# files... LINT "P=v,Q=w" ... REJECT "P=v,Q=w" ...) adds rtl_lint_<name>_<P_v_Q_w> and
# rtl_reject_verilator_<name>_<P_v_Q_w> (a minus sign spelt m).
function(decas_card_module_checks)
  cmake_parse_arguments(arg "" "NAME;TOP" "SOURCES;LINT;REJECT" ${ARGN})
  foreach(params IN LISTS arg_LINT)
    string(REPLACE "," ";-G" args "-G${params}")
    string(REGEX REPLACE "[=,]" "_" suffix "${params}")
    string(REPLACE "-" "m" suffix "${suffix}")
    add_test(NAME rtl_lint_${arg_NAME}_${suffix}
      COMMAND ${DECAS_VERILATOR} --lint-only -Wall -I${DECAS_RTL_DIR} ${args} --top-module ${arg_TOP} ${arg_SOURCES}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endforeach()
  foreach(bad IN LISTS arg_REJECT)
    string(REPLACE "," ";-G" args "-G${bad}")
    string(REGEX REPLACE "[=,]" "_" suffix "${bad}")
    string(REPLACE "-" "m" suffix "${suffix}")
    add_test(NAME rtl_reject_verilator_${arg_NAME}_${suffix}
      COMMAND ${DECAS_VERILATOR} --lint-only -I${DECAS_RTL_DIR} ${args} --top-module ${arg_TOP} ${arg_SOURCES}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(rtl_reject_verilator_${arg_NAME}_${suffix} PROPERTIES WILL_FAIL TRUE)
  endforeach()
endfunction()

if(DECAS_WITH_VERILATOR AND DECAS_VERILATOR)
  # The serial datapath (docs/rtl.md, "Serial datapath") and the wrapper built on it.
  decas_card_module_checks(NAME serial_core TOP decas_serial_core
    SOURCES ${DECAS_RTL_DIR}/decas_serial_core.v ${DECAS_RTL_DIR}/decas_serial_ram.v
    LINT "DEGREE=1,AXES=1,M_MAX=1" "DEGREE=3,AXES=3,M_MAX=20" "DEGREE=7,AXES=3,M_MAX=20"
         "DEGREE=15,AXES=6,M_MAX=30,FRAC_BITS=16" "DEGREE=4,AXES=2,M_MAX=4,FRAC_BITS=3" "DEGREE=5,AXES=3,M_MAX=20,FRAC_BITS=8"
         "D1_PORT=1,DEGREE=1,AXES=1,M_MAX=1" "D1_PORT=1,DEGREE=7,AXES=3,M_MAX=20,FRAC_BITS=2"
    REJECT DEGREE=0 DEGREE=16 AXES=0 AXES=7 M_MAX=0 M_MAX=31 FRAC_BITS=-1 FRAC_BITS=17 D1_PORT=2 D1_PORT=-1)
  # The governed core on the serial datapath (docs/governor.md 3.2).
  decas_card_module_checks(NAME governed_serial TOP decas_governed_core SOURCES ${DECAS_RTL_SOURCES}
    LINT "DATAPATH=1" "DATAPATH=1,DEGREE=7,AXES=3,M_MAX=12" "DATAPATH=1,DEGREE=1,AXES=1,M_MAX=10,FRAC_BITS=4"
    REJECT DATAPATH=2 "DATAPATH=1,MODE=1")
  decas_card_module_checks(NAME serial_ram TOP decas_serial_ram SOURCES ${DECAS_RTL_DIR}/decas_serial_ram.v
    LINT "WIDTH=32,DEPTH=8,AW=3" "WIDTH=16,DEPTH=464,AW=9"
    REJECT "DEPTH=1,AW=0" "DEPTH=8,AW=4" WIDTH=0)
  decas_card_module_checks(NAME synth_top_serial TOP decas_core_synth_top SOURCES ${DECAS_RTL_SOURCES}
    LINT "DATAPATH=1" "DATAPATH=1,DEGREE=15,AXES=6,M_MAX=30,FRAC_BITS=16" "DATAPATH=1,CE_DIV=12"
    REJECT DATAPATH=2 "DATAPATH=1,MODE=1" "DATAPATH=1,MODE=2")
  decas_card_module_checks(NAME step_stage TOP decas_step_stage SOURCES ${DECAS_RTL_DIR}/decas_step_stage.v
    LINT "AXES=1,TIMING_BITS=2" "AXES=6,TIMING_BITS=16"
    REJECT AXES=0 AXES=7 TIMING_BITS=1 TIMING_BITS=17)
  decas_card_module_checks(NAME spi_link TOP decas_spi_link
    SOURCES ${DECAS_RTL_DIR}/decas_spi_link.v ${DECAS_RTL_DIR}/decas_crc16.v
    LINT MAX_PAYLOAD=1 MAX_PAYLOAD=255 MAX_PAYLOAD=65535
    REJECT MAX_PAYLOAD=0 MAX_PAYLOAD=65536 MAX_PAYLOAD=-1)
  add_test(NAME rtl_lint_crc16
    COMMAND ${DECAS_VERILATOR} --lint-only -Wall -I${DECAS_RTL_DIR} --top-module decas_crc16 ${DECAS_RTL_DIR}/decas_crc16.v
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  decas_card_module_checks(NAME segment_queue TOP decas_segment_queue SOURCES ${DECAS_RTL_DIR}/decas_segment_queue.v
    LINT DEPTH_LOG2=2 DEPTH_LOG2=4 DEPTH_LOG2=9 DEPTH_LOG2=14
    REJECT DEPTH_LOG2=1 DEPTH_LOG2=15)
  decas_card_module_checks(NAME position_counters TOP decas_position_counters
    SOURCES ${DECAS_RTL_DIR}/decas_position_counters.v
    LINT "AXES=1,POSITION_BITS=8" "AXES=6,POSITION_BITS=32" "AXES=3,POSITION_BITS=17"
    REJECT AXES=0 AXES=7 POSITION_BITS=7 POSITION_BITS=33)
  decas_card_module_checks(NAME card_cmd TOP decas_card_cmd SOURCES ${DECAS_RTL_DIR}/decas_card_cmd.v
    LINT "AXES=1,TIMING_BITS=2,QUEUE_DEPTH_LOG2=2" "AXES=3,TIMING_BITS=16,QUEUE_DEPTH_LOG2=9"
         "AXES=6,TIMING_BITS=16,QUEUE_DEPTH_LOG2=14"
    REJECT AXES=0 AXES=7 TIMING_BITS=1 TIMING_BITS=17 QUEUE_DEPTH_LOG2=1 QUEUE_DEPTH_LOG2=15)
  add_test(NAME rtl_lint_feed_override
    COMMAND ${DECAS_VERILATOR} --lint-only -Wall -I${DECAS_RTL_DIR} --top-module decas_feed_override
            ${DECAS_RTL_DIR}/decas_feed_override.v
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  decas_card_module_checks(NAME sync TOP decas_sync SOURCES ${DECAS_RTL_DIR}/decas_sync.v
    LINT RESET_VALUE=0 RESET_VALUE=1
    REJECT RESET_VALUE=2 RESET_VALUE=-1)
  # the card top: its own parameter rule (MAX_PAYLOAD) and the submodules' ranges through it
  decas_card_module_checks(NAME card TOP decas_card SOURCES ${DECAS_RTL_SOURCES}
    LINT "DEGREE=1,AXES=1,M_MAX=2,QUEUE_DEPTH_LOG2=2,TIMING_BITS=2,MAX_PAYLOAD=5"
         "DEGREE=3,AXES=3,M_MAX=20,QUEUE_DEPTH_LOG2=9,TIMING_BITS=16,MAX_PAYLOAD=255"
         "DEGREE=3,AXES=3,M_MAX=5,QUEUE_DEPTH_LOG2=9,TIMING_BITS=8,MAX_PAYLOAD=255,STOP_AHEAD=0"
    REJECT MAX_PAYLOAD=4 MAX_PAYLOAD=65536 QUEUE_DEPTH_LOG2=15 TIMING_BITS=1 AXES=7 STOP_AHEAD=2)
  # the board top (docs/synthesis.md, "Card top"): Verilator has no iCE40 PLL primitive, so it
  # lints PLL=0 (the oscillator is the card clock); the PLL branches are elaborated by Yosys
  # against its cells_sim.v (rtl_synth_card_top_*, rtl_yosys_card_top_*). The rejects keep
  # PLL=0 so that they fail on the parameter rule, not on a missing primitive.
  decas_card_module_checks(NAME card_top TOP decas_card_top SOURCES ${DECAS_RTL_SOURCES}
    LINT "PLL=0"
         "PLL=0,M_MAX=8,TIMING_BITS=8,ESTOP_ACTIVE_LOW=1,ENABLE_ACTIVE_LOW=1,LED_ACTIVE_LOW=0"
    REJECT PLL=3 "PLL=0,DIVQ=0" "PLL=0,DIVF=128" "PLL=0,ESTOP_ACTIVE_LOW=2" "PLL=0,LED_ACTIVE_LOW=-1"
           "PLL=0,MAX_PAYLOAD=4")
endif()
