# Every test of the project, one folder per area (README.md "Tests"):
#   support/   decas_test_support: random segments, the mode figures (tests and bench/ link it)
#   model/     the kernel, formats and analysis libraries
#   planner/   the feed planner (decas_planner): arc length, junctions, profiles
#   governor/  the feed governor (decas_governor): norm, registers, host rounding, governed runs
#   import/    the importers, and the command on the import examples
#   cli/       the decas command end to end, and the layering checks
#   lockstep/  the Verilator and SystemC lockstep benches, the soak, the verilator backend
#   card/      the motion card: the step/dir stage's timing checker, and its lockstep (Verilator)
#   host/      the card's host library (decas_host): the link client, the spidev transport
#   fuzz/      libFuzzer targets of the parsers and the kernel, CTest smoke runs (DECAS_FUZZ=ON)
# RTL lint, formal and synthesis tests are declared in rtl/CMakeLists.txt beside the RTL.
include(GoogleTest)

add_library(decas_test_support STATIC support/src/figures.cpp)
target_include_directories(decas_test_support PUBLIC support/include)
target_link_libraries(decas_test_support PUBLIC decas_kernel PRIVATE decas_analysis)
target_compile_options(decas_test_support PRIVATE -Wall -Wextra -Wpedantic)

add_subdirectory(model)
add_subdirectory(planner)
add_subdirectory(governor)
add_subdirectory(import)
add_subdirectory(cli)
if(TARGET decas_sim)
  add_subdirectory(lockstep)
endif()
add_subdirectory(card)
add_subdirectory(host)
if(DECAS_FUZZ)
  add_subdirectory(fuzz)
endif()

# Test executables compile at -O1: their own code drives the libraries under test, which keep the
# build type's flags (so what is tested is what ships, and the lockstep harness decas_lockstep,
# a library, stays at -O3). -O1 about halves the compile time of the heavy test sources
# (GoogleTest, nlohmann/json), the larger part of a CI build. The verilated sources of a bench
# keep their own level (verilate()'s OPT_FAST, set per source, comes later on the command line).
function(decas_compile_test_executables_at_o1 directory)
  get_property(targets DIRECTORY ${directory} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
    endif()
  endforeach()
  get_property(subdirectories DIRECTORY ${directory} PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    decas_compile_test_executables_at_o1(${subdirectory})
  endforeach()
endfunction()
decas_compile_test_executables_at_o1(${CMAKE_CURRENT_SOURCE_DIR})
