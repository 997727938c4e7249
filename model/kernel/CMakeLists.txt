# decas_kernel: the bit-exact kernel (README.md in this folder). Depends on nothing but the
# generated constants of rtl/decas_defs.vh.
decas_library(kernel SOURCES
  src/cascade.cpp
  src/cascade_exact.cpp
  src/cascade_rational.cpp
  src/cascade_paper.cpp
  src/core_config.cpp
  src/defs.cpp
  src/path.cpp
  src/plan.cpp
  src/run.cpp
  src/setup.cpp
  src/subdivide.cpp
  src/wide_int.cpp)
target_include_directories(decas_kernel PUBLIC
  $<BUILD_INTERFACE:${DECAS_GENERATED_INCLUDE}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
