# decas_sim: the simulation layer, everything that runs the RTL as a product (README.md in this
# folder): the verilated cores (one library each), their registry, the Dut interface and its
# Harness<V>, waveform tracing, and the verilator backend of `decas run --backend verilator`.
# The lockstep testbenches that use it are in tests/lockstep; nothing here is test code.
#
# Every parameter set of DECAS_VCORE_SETS is verilated once per mode into a library target
# decas_vcore_d<DEGREE>_a<AXES>_<mode>; the backend and the lockstep tests reuse them. The
# Verilator runtime (verilated.cpp, tracing) is compiled once, in runtime/.

if(NOT DECAS_WITH_VERILATOR)
  message(STATUS "decas: DECAS_WITH_VERILATOR=OFF: no simulation layer, no verilator backend")
  return()
endif()
if(NOT verilator_FOUND)  # found by the top-level CMakeLists.txt
  message(STATUS "decas: Verilator not found: no simulation layer, no verilator backend")
  return()
endif()

# An entry is DEGREE,AXES[,M_MAX[,MODE[,FRAC_BITS]]]: M_MAX defaults to DECAS_VCORE_M_MAX, MODE
# (exact, paper or rational) to exact and paper, FRAC_BITS to 0 (a core with FRAC_BITS > 0 is
# exact or rational; its name gets the suffix _f<FRAC_BITS>). A rational core has the RTL's
# default WEIGHT_BITS (DECAS_DEFAULT_WEIGHT_BITS). 5,1,2,paper: a small M_MAX whose integrand corrections 2r
# exceed 2^M_MAX; 9,4,8,exact,8: a degree above 7 on 4 axes, 3 words per register, 8 fraction bits and a small M_MAX (the planner cuts segments for it, docs/algorithm.md 4.8); 2,5,6: 5 axes,
# a small M_MAX (exact only: its paper core gave way to the rational one, for CI time);
# 3,3,20,exact,8: control points with 8 fraction bits (docs/algorithm.md 4.7); 3,3,20,rational,8:
# the rational core (docs/algorithm.md 7) that imported arcs (rational quadratics, F = 8) run on.
set(DECAS_VCORE_SETS_DEFAULT "1,2;3,3;5,2;7,3;3,6;5,1,2,paper;9,4,8,exact,8;2,5,6,exact;3,3,20,exact,8;3,3,20,rational,8")
set(DECAS_VCORE_SETS "${DECAS_VCORE_SETS_DEFAULT}" CACHE STRING
    "DEGREE,AXES[,M_MAX[,MODE[,FRAC_BITS]]] sets verilated for the verilator backend and the tests")
# The tests that need every default core (tests/lockstep/test_cli_backend.cpp) ask whether these are they.
if(DECAS_VCORE_SETS STREQUAL DECAS_VCORE_SETS_DEFAULT)
  set(DECAS_VCORE_SETS_ARE_DEFAULT 1 PARENT_SCOPE)
else()
  set(DECAS_VCORE_SETS_ARE_DEFAULT 0 PARENT_SCOPE)
endif()
set(DECAS_VCORE_M_MAX 20 CACHE STRING "M_MAX parameter of the verilated cores whose set does not give one")
set(DECAS_VERILATOR_TRACE VCD CACHE STRING "Waveform format the cores are verilated with: VCD, FST or OFF")
set_property(CACHE DECAS_VERILATOR_TRACE PROPERTY STRINGS VCD FST OFF)

set(DECAS_RTL_DIR ${PROJECT_SOURCE_DIR}/rtl)

# Compile-time settings shared by every translation unit that sees a Verilated class or Dut.
add_library(decas_sim_config INTERFACE)
target_include_directories(decas_sim_config INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
set(decas_trace_option)
if(DECAS_VERILATOR_TRACE STREQUAL "VCD")
  target_compile_definitions(decas_sim_config INTERFACE DECAS_SIM_TRACE_VCD)
  set(decas_trace_option TRACE)
elseif(DECAS_VERILATOR_TRACE STREQUAL "FST")
  target_compile_definitions(decas_sim_config INTERFACE DECAS_SIM_TRACE_FST)
  set(decas_trace_option TRACE_FST)
endif()

add_subdirectory(runtime)

# Verilator options: full lint (-Wall) on the RTL; the RTL engineer keeps it warning-free.
set(DECAS_VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${DECAS_RTL_DIR} -y ${DECAS_RTL_DIR}
    --top-module decas_core)
set(DECAS_VERILATOR_ARGS ${DECAS_VERILATOR_ARGS} PARENT_SCOPE)
set(DECAS_VCORE_M_MAX ${DECAS_VCORE_M_MAX} PARENT_SCOPE)

set(decas_vcore_names)
set(decas_vcore_entries)
set(decas_vcore_decls)
foreach(pair IN LISTS DECAS_VCORE_SETS)
  string(REPLACE "," ";" pair_list "${pair}")
  list(GET pair_list 0 degree)
  list(GET pair_list 1 axes)
  list(LENGTH pair_list pair_length)
  set(m_max ${DECAS_VCORE_M_MAX})
  set(m_suffix "")
  set(set_modes ${DECAS_MODE_NAMES})
  if(pair_length GREATER 2)
    list(GET pair_list 2 m_max)
    if(NOT m_max EQUAL DECAS_VCORE_M_MAX)
      set(m_suffix _m${m_max})
    endif()
  endif()
  if(pair_length GREATER 3)
    list(GET pair_list 3 set_modes)
    if(NOT set_modes IN_LIST DECAS_MODE_NAMES_ALL)
      message(FATAL_ERROR "decas: DECAS_VCORE_SETS entry ${pair}: mode must be one of ${DECAS_MODE_NAMES_ALL}")
    endif()
  endif()
  set(frac_bits 0)
  set(f_suffix "")
  if(pair_length GREATER 4)
    list(GET pair_list 4 frac_bits)
    if(NOT frac_bits EQUAL 0)
      if(NOT set_modes STREQUAL "exact" AND NOT set_modes STREQUAL "rational")
        message(FATAL_ERROR "decas: DECAS_VCORE_SETS entry ${pair}: FRAC_BITS > 0 needs MODE exact or rational")
      endif()
      set(f_suffix _f${frac_bits})
    endif()
  endif()
  foreach(mode_name IN LISTS set_modes)
    set(mode_value ${DECAS_MODE_VALUE_${mode_name}})
    set(name d${degree}_a${axes}${m_suffix}_${mode_name}${f_suffix})
    set(gparams -GDEGREE=${degree} -GAXES=${axes} -GM_MAX=${m_max} -GMODE=${mode_value} -GFRAC_BITS=${frac_bits})
    # Lint first, so that an RTL that does not verilate does not break the configure step of
    # the whole project: the core is left out and a failing test shows Verilator's output.
    execute_process(
      COMMAND ${VERILATOR_BIN} --lint-only ${DECAS_VERILATOR_ARGS} ${gparams} ${DECAS_RTL_DIR}/decas_core.v
      RESULT_VARIABLE lint_rc OUTPUT_VARIABLE lint_out ERROR_VARIABLE lint_out)
    if(lint_rc)
      message(WARNING "decas: Verilator rejects decas_core with ${gparams}; core ${name} left out:\n${lint_out}")
      if(BUILD_TESTING)
        add_test(NAME sim.verilate.${name}
                 COMMAND ${VERILATOR_BIN} --lint-only ${DECAS_VERILATOR_ARGS} ${gparams} ${DECAS_RTL_DIR}/decas_core.v)
      endif()
      continue()
    endif()

    set(VPREFIX Vdecas_core_${name})
    set(VNAME ${name})
    set(VDEGREE ${degree})
    set(VAXES ${axes})
    set(VMMAX ${m_max})
    set(VMODE ${mode_value})
    set(VFRAC ${frac_bits})
    set(VDESC "DEGREE=${degree} AXES=${axes} M_MAX=${m_max} MODE=${mode_value} FRAC_BITS=${frac_bits}")
    configure_file(src/core_factory.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/factory_${name}.cpp @ONLY)

    add_library(decas_vcore_${name} STATIC ${CMAKE_CURRENT_BINARY_DIR}/factory_${name}.cpp)
    verilate(decas_vcore_${name} ${decas_trace_option}
      PREFIX ${VPREFIX}
      SOURCES ${DECAS_RTL_DIR}/decas_core.v
      VERILATOR_ARGS ${DECAS_VERILATOR_ARGS} ${gparams}
      OPT_SLOW -O0)  # construction and trace set-up: run once, compile fast
    target_link_libraries(decas_vcore_${name} PUBLIC decas_sim_config decas_verilated_runtime decas_kernel)
    set_target_properties(decas_vcore_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    list(APPEND decas_vcore_names ${name})
    # Registry entries, sorted below by this key: degree, axes, M_MAX, mode, FRAC_BITS.
    math(EXPR sort_key "1000000000 + ${degree} * 10000000 + ${axes} * 100000 + ${m_max} * 1000 + ${mode_value} * 100 + ${frac_bits}")
    list(APPEND decas_vcore_entries
      "${sort_key}|    {\"${name}\", CoreParams{${degree}, ${axes}, ${m_max}, static_cast<Mode>(${mode_value}), ${frac_bits}}, &make_core_${name}},")
    list(APPEND decas_vcore_decls "std::unique_ptr<Dut> make_core_${name}()")
  endforeach()
endforeach()

# Governed cores (decas_governed_core: decas_core in exact mode + the feed governor,
# docs/governor.md), for `decas run --feed --backend verilator` and the governed lockstep.
# An entry is DEGREE,AXES[,M_MAX[,FRAC_BITS]]; the governor's norm is bit-exact only with AXES
# equal to the path's axes, so the backend needs one per axis count it serves. 3,3,20,8: the
# (3,3) governed core takes control points with 8 fraction bits (docs/algorithm.md 4.7).
set(DECAS_GOVERNED_SETS "3,3,20,8;5,2,20,8;7,3" CACHE STRING "DEGREE,AXES[,M_MAX[,FRAC_BITS]] sets of the governed core verilated")
set(decas_governed_names)
set(decas_governed_entries)
set(decas_governed_decls)
foreach(governed_set IN LISTS DECAS_GOVERNED_SETS)
  string(REPLACE "," ";" governed_list "${governed_set}")
  list(GET governed_list 0 degree)
  list(GET governed_list 1 axes)
  list(LENGTH governed_list governed_length)
  set(m_max ${DECAS_VCORE_M_MAX})
  if(governed_length GREATER 2)
    list(GET governed_list 2 m_max)
  endif()
  set(frac_bits 0)
  set(f_suffix "")
  if(governed_length GREATER 3)
    list(GET governed_list 3 frac_bits)
    if(NOT frac_bits EQUAL 0)
      set(f_suffix _f${frac_bits})
    endif()
  endif()
  set(name d${degree}_a${axes}_m${m_max}${f_suffix})
  set(gparams -GDEGREE=${degree} -GAXES=${axes} -GM_MAX=${m_max} -GFRAC_BITS=${frac_bits})
  set(governed_args -Wall -O3 --x-assign fast --x-initial fast -I${DECAS_RTL_DIR} -y ${DECAS_RTL_DIR}
      --top-module decas_governed_core)
  set(VPREFIX Vdecas_governed_core_${name})
  set(VNAME ${name})
  set(VDEGREE ${degree})
  set(VAXES ${axes})
  set(VMMAX ${m_max})
  set(VFRAC ${frac_bits})
  set(VDESC "DEGREE=${degree} AXES=${axes} M_MAX=${m_max} FRAC_BITS=${frac_bits}")
  configure_file(src/governed_factory.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/governed_factory_${name}.cpp @ONLY)
  add_library(decas_vgoverned_${name} STATIC ${CMAKE_CURRENT_BINARY_DIR}/governed_factory_${name}.cpp)
  verilate(decas_vgoverned_${name} ${decas_trace_option}
    PREFIX ${VPREFIX}
    SOURCES ${DECAS_RTL_DIR}/decas_governed_core.v
    VERILATOR_ARGS ${governed_args} ${gparams}
    OPT_SLOW -O0)
  target_link_libraries(decas_vgoverned_${name} PUBLIC decas_sim_config decas_verilated_runtime decas_kernel)
  set_target_properties(decas_vgoverned_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  list(APPEND decas_governed_names ${name})
  list(APPEND decas_governed_entries "    {\"governed_${name}\", CoreParams{${degree}, ${axes}, ${m_max}, Mode::Exact, ${frac_bits}}, &make_governed_${name}},")
  list(APPEND decas_governed_decls "std::unique_ptr<GovernedDut> make_governed_${name}()")
endforeach()
set(governed_registry_entries "")
foreach(entry IN LISTS decas_governed_entries)
  string(APPEND governed_registry_entries "${entry}\n")
endforeach()
list(JOIN decas_governed_decls ";\n" governed_registry_decls)
if(governed_registry_decls)
  string(APPEND governed_registry_decls ";")
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/governed_registry.cpp CONTENT [=[
// Generated by sim/CMakeLists.txt. Do not edit.
#include "decas/sim/governed.hpp"

namespace decas::sim {

@governed_registry_decls@

const std::vector<GovernedCoreInfo>& governed_cores() {
    static const std::vector<GovernedCoreInfo> cores = {
@governed_registry_entries@    };
    return cores;
}

}  // namespace decas::sim
]=] @ONLY)

# The runtime sources verilate() adds to every core are compiled once, in runtime/.
set_source_files_properties(${DECAS_VERILATOR_RUNTIME_SOURCES} DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                            PROPERTIES HEADER_FILE_ONLY ON)

# decas_use_shared_verilator_runtime(TARGET): a --cc test bench verilated in another directory
# links the runtime of runtime/ instead of compiling its own copy (some 20 s of CPU per bench).
# Call it after verilate(); the bench is verilated with TRACE, which the shared runtime has only
# when the cores trace to VCD, so otherwise the bench keeps its own copy.
set(DECAS_VERILATOR_RUNTIME_SOURCES ${DECAS_VERILATOR_RUNTIME_SOURCES} PARENT_SCOPE)
function(decas_use_shared_verilator_runtime target)
  if(NOT DECAS_VERILATOR_TRACE STREQUAL "VCD")
    return()
  endif()
  set_source_files_properties(${DECAS_VERILATOR_RUNTIME_SOURCES} DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                              PROPERTIES HEADER_FILE_ONLY ON)
  target_link_libraries(${target} PRIVATE decas_verilated_runtime)
endfunction()

if(NOT decas_vcore_names)
  message(WARNING "decas: no decas_core parameter set verilates; the verilator backend is not built")
  return()
endif()

list(SORT decas_vcore_entries)
set(registry_entries "")
foreach(entry IN LISTS decas_vcore_entries)
  string(REGEX REPLACE "^[0-9]+\\|" "" entry "${entry}")
  string(APPEND registry_entries "${entry}\n")
endforeach()
list(JOIN decas_vcore_decls ";\n" registry_decls)
string(APPEND registry_decls ";")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/cores_registry.cpp CONTENT [=[
// Generated by sim/CMakeLists.txt. Do not edit.
#include "decas/sim/cores.hpp"

namespace decas::sim {

@registry_decls@

const std::vector<CoreInfo>& verilated_cores() {
    static const std::vector<CoreInfo> cores = {
@registry_entries@    };
    return cores;
}

}  // namespace decas::sim
]=] @ONLY)

# decas_sim: the registry of verilated cores, every core, tracing, and the verilator backend.
# The card of `decas run --card --backend verilator` (docs/card.md): decas_card with the
# parameters the model card of `decas run --card` has (DECAS_RUN_CARD_*, the top CMakeLists.txt).
add_library(decas_vcard STATIC src/verilated_card.cpp)
verilate(decas_vcard
  PREFIX Vdecas_card_run
  SOURCES ${DECAS_RTL_DIR}/decas_card.v
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${DECAS_RTL_DIR} -y ${DECAS_RTL_DIR} --top-module decas_card
                 ${DECAS_RUN_CARD_GPARAMS}
  OPT_SLOW -O0)
target_compile_definitions(decas_vcard PRIVATE DECAS_RUN_CARD_AXES=${DECAS_RUN_CARD_AXES})
target_link_libraries(decas_vcard PUBLIC decas_sim_config decas_verilated_runtime decas_card)
set_target_properties(decas_vcard PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(decas_sim STATIC src/cores.cpp src/trace.cpp src/verilator_backend.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/cores_registry.cpp ${CMAKE_CURRENT_BINARY_DIR}/governed_registry.cpp)
add_library(decas::sim ALIAS decas_sim)
target_link_libraries(decas_sim PUBLIC decas_sim_config decas_kernel decas_governor decas_vcard)
foreach(name IN LISTS decas_vcore_names)
  target_link_libraries(decas_sim PUBLIC decas_vcore_${name})
endforeach()
foreach(name IN LISTS decas_governed_names)
  target_link_libraries(decas_sim PUBLIC decas_vgoverned_${name})
endforeach()
target_compile_options(decas_sim PRIVATE -Wall -Wextra)
set_target_properties(decas_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The card of `decas run --card --backend systemc`, in its own directory: its --sc Verilator
# runtime is compiled into it (the --cc runtime above is not its).
if(DECAS_HAVE_SYSTEMC)
  add_subdirectory(systemc)
endif()
