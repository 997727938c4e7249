# The decas command: the top layer. It links the libraries and, when Verilator is there, the
# simulation layer; never test code (tests/cli checks the symbols of the binary).
# decas_command(TARGET): the command's sources and libraries; the caller adds its backends.
function(decas_command target)
  add_executable(${target} main.cpp toolpath_input.cpp)
  target_link_libraries(${target} PRIVATE decas_kernel decas_formats decas_analysis decas_governor decas_baseline
                        decas_import decas_host CLI11::CLI11)
  # The card of `decas run --card` (docs/card.md): the model's parameters, the same as the
  # verilated cards of the verilator and systemc backends (sim/ reads these too).
  target_compile_definitions(${target} PRIVATE DECAS_RUN_CARD_DEGREE=${DECAS_RUN_CARD_DEGREE}
    DECAS_RUN_CARD_AXES=${DECAS_RUN_CARD_AXES} DECAS_RUN_CARD_M_MAX=${DECAS_RUN_CARD_M_MAX}
    DECAS_RUN_CARD_FRAC_BITS=${DECAS_RUN_CARD_FRAC_BITS} DECAS_RUN_CARD_QUEUE_DEPTH_LOG2=${DECAS_RUN_CARD_QUEUE_DEPTH_LOG2}
    DECAS_RUN_CARD_TIMING_BITS=${DECAS_RUN_CARD_TIMING_BITS} DECAS_RUN_CARD_MAX_PAYLOAD=${DECAS_RUN_CARD_MAX_PAYLOAD})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(TARGET decas_import_linuxcnc)
    target_link_libraries(${target} PRIVATE decas_import_linuxcnc)
    target_compile_definitions(${target} PRIVATE DECAS_HAVE_LINUXCNC)
  endif()
  # Put the binaries at the top of the build tree: README commands use build/decas.
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endfunction()
# The command's own sources parse options and call the libraries, which do the work at the build
# type's level; at -O1 the option parser (CLI11, header-only) compiles in half the time.
set_source_files_properties(main.cpp toolpath_input.cpp PROPERTIES
                            COMPILE_OPTIONS $<$<CONFIG:Release,RelWithDebInfo>:-O1>)

decas_command(decas)
if(TARGET decas_sim)
  target_link_libraries(decas PRIVATE decas_sim)
  target_compile_definitions(decas PRIVATE DECAS_HAVE_VERILATOR_BACKEND)
endif()
# decas-systemc: the same command with the systemc backend of `run --card` in place of the
# verilator backend (Verilator's --sc and --cc runtimes cannot share one binary); `decas run --card
# --backend systemc` runs it from beside itself.
if(TARGET decas_sccard)
  decas_command(decas-systemc)
  target_link_libraries(decas-systemc PRIVATE decas_sccard)
  target_compile_definitions(decas-systemc PRIVATE DECAS_HAVE_SYSTEMC_BACKEND)
  target_compile_definitions(decas PRIVATE DECAS_SYSTEMC_COMMAND="decas-systemc")
  install(TARGETS decas-systemc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(TARGETS decas RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
