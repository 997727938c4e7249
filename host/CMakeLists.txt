# decas_host: the host library of the motion card (docs/card.md, "Host library"): the link
# client (frames, sequence numbers, retries, link figures) over a Transport, and the Linux
# spidev transport for real cards. Above the card model (its frame codec); nothing here is test
# code. Planning and streaming a path come with the card top.
decas_library(host SOURCES
  src/link_client.cpp
  src/spidev_transport.cpp
  src/transport.cpp
  # a path made ready for the card, streamed with flow control, and the simulated card's pins
  src/card_program.cpp
  src/card_session.cpp
  src/pin_transport.cpp
  PUBLIC decas_card)
