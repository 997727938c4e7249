# The decas command: the top layer. It links the libraries and, when Verilator is there, the
# simulation layer; never test code (tests/cli checks the symbols of the binary).
add_executable(decas main.cpp toolpath_input.cpp)
target_link_libraries(decas PRIVATE decas_kernel decas_formats decas_analysis decas_governor decas_baseline decas_import CLI11::CLI11)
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
