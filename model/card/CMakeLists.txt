# decas_card: the motion card in the model (docs/card.md), clock by clock and bit-exact with its
# RTL: the step/dir output stage (rtl/decas_step_stage.v), and an independent checker of the
# step/dir pin timing. Above the kernel (its constants only).
decas_library(card SOURCES
  src/step_stage.cpp
  src/pin_timing.cpp
  PUBLIC decas_kernel)

# The segment queue (rtl/decas_segment_queue.v) and the position counters
# (rtl/decas_position_counters.v), clock by clock.
target_sources(decas_card PRIVATE
  src/segment_queue.cpp
  src/position_counters.cpp)
