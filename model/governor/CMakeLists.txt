# decas_governor: the feed governor in the model (docs/governor.md): the norm pipeline and the
# governor's registers clock by clock (bit-exact with rtl/decas_governor.v), the host-side
# rounding of a feed plan to its registers, governed runs. Above the kernel and the planner.
decas_library(governor SOURCES
  src/governor.cpp
  src/plan.cpp
  src/run.cpp
  PUBLIC decas_kernel decas_planner)
