# decas_card: the motion card in the model (docs/card.md), clock by clock and bit-exact with its
# RTL: the step/dir output stage (rtl/decas_step_stage.v), and an independent checker of the
# step/dir pin timing. Above the kernel (its constants only).
# Also the host link: its frame codec (the host's side) and the SPI link layer (rtl/decas_spi_link.v).
decas_library(card SOURCES
  src/step_stage.cpp
  src/pin_timing.cpp
  # the host link: frames and CRC (frame.hpp), the SPI link layer (rtl/decas_spi_link.v)
  src/frame.cpp
  src/spi_link.cpp
  PUBLIC decas_kernel)

# The segment queue (rtl/decas_segment_queue.v) and the position counters
# (rtl/decas_position_counters.v), clock by clock.
target_sources(decas_card PRIVATE
  src/segment_queue.cpp
  src/position_counters.cpp)

# The command unit (rtl/decas_card_cmd.v), clock by clock.
target_sources(decas_card PRIVATE src/command_unit.cpp)

# The card top (rtl/decas_card.v): the governed core fed by load words (its image decoded into
# the kernel's cascade, the governor's model behind its profile port), and the whole card.
target_sources(decas_card PRIVATE
  src/core_model.cpp
  src/feed_override.cpp
  src/ahead_length.cpp
  src/card.cpp)
target_link_libraries(decas_card PUBLIC decas_governor)
