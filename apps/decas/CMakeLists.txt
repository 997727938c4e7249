# The decas command: the top layer. It links the libraries and, when Verilator is there, the
# simulation layer; never test code (tests/cli checks the symbols of the binary).
add_executable(decas main.cpp toolpath_input.cpp)
target_link_libraries(decas PRIVATE decas_kernel decas_formats decas_analysis decas_governor decas_baseline decas_import
                      decas_host CLI11::CLI11)
# The card of `decas run --card` (docs/card.md): the model's parameters, the same as the verilated
# card of the verilator backend (sim/CMakeLists.txt reads these too).
target_compile_definitions(decas PRIVATE DECAS_RUN_CARD_DEGREE=${DECAS_RUN_CARD_DEGREE} DECAS_RUN_CARD_AXES=${DECAS_RUN_CARD_AXES}
  DECAS_RUN_CARD_M_MAX=${DECAS_RUN_CARD_M_MAX} DECAS_RUN_CARD_FRAC_BITS=${DECAS_RUN_CARD_FRAC_BITS}
  DECAS_RUN_CARD_QUEUE_DEPTH_LOG2=${DECAS_RUN_CARD_QUEUE_DEPTH_LOG2}
  DECAS_RUN_CARD_TIMING_BITS=${DECAS_RUN_CARD_TIMING_BITS} DECAS_RUN_CARD_MAX_PAYLOAD=${DECAS_RUN_CARD_MAX_PAYLOAD})
target_compile_options(decas PRIVATE -Wall -Wextra)
# The command's own sources parse options and call the libraries, which do the work at the build
# type's level; at -O1 the option parser (CLI11, header-only) compiles in half the time.
set_source_files_properties(main.cpp toolpath_input.cpp PROPERTIES
                            COMPILE_OPTIONS $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
if(TARGET decas_import_linuxcnc)
  target_link_libraries(decas PRIVATE decas_import_linuxcnc)
  target_compile_definitions(decas PRIVATE DECAS_HAVE_LINUXCNC)
endif()
if(TARGET decas_sim)
  target_link_libraries(decas PRIVATE decas_sim)
  target_compile_definitions(decas PRIVATE DECAS_HAVE_VERILATOR_BACKEND)
endif()
# Put the binary at the top of the build tree: README commands use build/decas.
set_target_properties(decas PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS decas RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
