cmake_minimum_required(VERSION 3.20)
project(decas VERSION 0.1.0 LANGUAGES CXX)

# decas: cascaded de Casteljau DDA interpolation of Bezier curves, as a C++ model, Verilog RTL
# and Verilator testbenches. See README.md ("Layout") for the layers and where each lives.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BUILD_TESTING "Build the tests (needs GoogleTest); the command and libraries build without" ON)
option(DECAS_WITH_VERILATOR "Build the simulation layer (verilated cores, verilator backend) and its testbenches (needs verilator)" ON)
option(DECAS_WITH_SYSTEMC "Build the SystemC lockstep testbench (needs libsystemc-dev)" ON)
option(DECAS_WITH_SYNTH "Add the Yosys synthesis tests (needs yosys)" ON)
option(DECAS_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer, no recovery (docs/verification.md)" OFF)
# LinuxCNC's interpreter as the G-code reader (import/linuxcnc): on when librs274 and its headers
# are there. LinuxCNC is GPL-2.0; a decas built with it is distributed under GPL-2.0 terms
# (README, "License"), one built with -DDECAS_WITH_LINUXCNC=OFF is MIT only.
find_library(DECAS_LINUXCNC_LIBRARY rs274)
find_library(DECAS_LINUXCNC_TOOLDATA_LIBRARY tooldata)
find_path(DECAS_LINUXCNC_INCLUDE_DIR interp_base.hh PATH_SUFFIXES linuxcnc)
find_package(Boost QUIET)  # interp_base.hh includes boost/noncopyable.hpp
if(DECAS_LINUXCNC_LIBRARY AND DECAS_LINUXCNC_TOOLDATA_LIBRARY AND DECAS_LINUXCNC_INCLUDE_DIR AND Boost_FOUND)
  set(decas_linuxcnc_found ON)
else()
  set(decas_linuxcnc_found OFF)
endif()
option(DECAS_WITH_LINUXCNC "Build the LinuxCNC G-code reader (needs linuxcnc-uspace-dev, libboost-dev; GPL-2.0)" ${decas_linuxcnc_found})
if(DECAS_WITH_LINUXCNC AND NOT decas_linuxcnc_found)
  message(FATAL_ERROR "DECAS_WITH_LINUXCNC: librs274 or its headers (linuxcnc-uspace-dev) or boost headers (libboost-dev) not found")
endif()
option(DECAS_FUZZ "Build the libFuzzer targets of tests/fuzz and their CTest smoke runs (needs clang)" OFF)

include(GNUInstallDirs)
include(cmake/DecasDefs.cmake)

# Sanitizers and fuzzing apply to every target of the tree (the libraries the tests and the fuzz
# targets link included), so they are set before the first add_subdirectory.
if(DECAS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DECAS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DECAS_FUZZ needs clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback from the libraries too
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
find_package(benchmark QUIET)
if(DECAS_WITH_VERILATOR)
  # Debian's libsystemc has no CMake config; Verilator's package finds it through these.
  if(NOT DEFINED ENV{SYSTEMC_INCLUDE} AND EXISTS /usr/include/systemc.h)
    set(ENV{SYSTEMC_INCLUDE} /usr/include)
  endif()
  if(NOT DEFINED ENV{SYSTEMC_LIBDIR} AND EXISTS /usr/lib/x86_64-linux-gnu/libsystemc.so)
    set(ENV{SYSTEMC_LIBDIR} /usr/lib/x86_64-linux-gnu)
  endif()
  find_package(verilator QUIET HINTS $ENV{VERILATOR_ROOT} ${VERILATOR_ROOT})
  # SystemC for the --sc builds (sim/systemc, tests/lockstep/systemc, tests/card/systemc):
  # DECAS_HAVE_SYSTEMC, and the C++ standard Debian's libsystemc is built as
  # (sc_api_version_2_3_4_cxx201703L; the project is C++20).
  find_path(DECAS_SYSTEMC_H systemc.h HINTS $ENV{SYSTEMC_INCLUDE})
  find_library(DECAS_SYSTEMC_LIB systemc HINTS $ENV{SYSTEMC_LIBDIR})
  set(DECAS_HAVE_SYSTEMC OFF)
  if(DECAS_WITH_SYSTEMC AND DECAS_SYSTEMC_H AND DECAS_SYSTEMC_LIB)
    set(DECAS_HAVE_SYSTEMC ON)
  elseif(DECAS_WITH_SYSTEMC)
    message(STATUS "decas: SystemC not found (set SYSTEMC_INCLUDE / SYSTEMC_LIBDIR): no SystemC benches, no systemc backend")
  endif()
  set(DECAS_SYSTEMC_CPLUSPLUS 201703L CACHE STRING "C++ standard libsystemc was built with (its sc_api_version symbol)")
endif()

set(DECAS_EXAMPLES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/examples)

# The card of `decas run --card` (docs/card.md): the model card and the verilated ones of the
# verilator and systemc backends have these parameters, so that their step files can be compared
# byte for byte (DECAS_RUN_CARD_GPARAMS: the same as Verilator -G options).
set(DECAS_RUN_CARD_DEGREE 3)
set(DECAS_RUN_CARD_AXES 3)
set(DECAS_RUN_CARD_M_MAX 20)
set(DECAS_RUN_CARD_FRAC_BITS 8)
set(DECAS_RUN_CARD_QUEUE_DEPTH_LOG2 9)
set(DECAS_RUN_CARD_TIMING_BITS 16)
set(DECAS_RUN_CARD_MAX_PAYLOAD 255)
set(DECAS_RUN_CARD_GPARAMS -GDEGREE=${DECAS_RUN_CARD_DEGREE} -GAXES=${DECAS_RUN_CARD_AXES} -GM_MAX=${DECAS_RUN_CARD_M_MAX}
    -GFRAC_BITS=${DECAS_RUN_CARD_FRAC_BITS} -GQUEUE_DEPTH_LOG2=${DECAS_RUN_CARD_QUEUE_DEPTH_LOG2}
    -GTIMING_BITS=${DECAS_RUN_CARD_TIMING_BITS} -GMAX_PAYLOAD=${DECAS_RUN_CARD_MAX_PAYLOAD})

# Layers, bottom up (each folder one library; README.md "Layout").
add_subdirectory(model)      # decas_kernel, decas_geometry, decas_formats, decas_analysis
add_subdirectory(import)     # decas_import: G-code, SVG, text -> paths
add_subdirectory(host)       # decas_host: the motion card's host library (link client, spidev)
add_subdirectory(sim)        # decas_sim: verilated cores as a product (verilator backend)
add_subdirectory(apps/decas) # the command
add_subdirectory(rtl)        # RTL lint, formal, synthesis tests (the RTL itself is not built here)
if(BUILD_TESTING)
  add_subdirectory(tests)    # every test: model, import, command, lockstep benches
  add_subdirectory(bench)
endif()

include(cmake/DecasInstall.cmake)
