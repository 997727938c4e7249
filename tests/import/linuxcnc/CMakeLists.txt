# The LinuxCNC reader: unit and differential tests (GoogleTest), and LinuxCNC's shipped programs
# end to end through the command.
add_executable(decas_import_linuxcnc_tests test_linuxcnc.cpp)
target_link_libraries(decas_import_linuxcnc_tests PRIVATE decas_import_linuxcnc decas_import decas_formats GTest::gtest_main)
target_compile_definitions(decas_import_linuxcnc_tests PRIVATE DECAS_EXAMPLES_DIR="${DECAS_EXAMPLES_DIR}")
target_compile_options(decas_import_linuxcnc_tests PRIVATE -Wall -Wextra -Wpedantic)
gtest_discover_tests(decas_import_linuxcnc_tests DISCOVERY_MODE PRE_TEST)

find_program(DECAS_RS274 rs274)
set(decas_ncfiles /usr/share/linuxcnc/ncfiles)
if(DECAS_RS274 AND EXISTS ${decas_ncfiles})
  add_test(NAME import.linuxcnc.shipped_programs
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shipped_programs $<TARGET_FILE:decas> ${DECAS_RS274} ${decas_ncfiles}
      ${CMAKE_CURRENT_BINARY_DIR}/shipped)
  set_tests_properties(import.linuxcnc.shipped_programs PROPERTIES TIMEOUT 300 COST 50)  # COST: started first
  # The same programs with rational arcs: exact landing, and nothing refused that cubics read.
  add_test(NAME import.linuxcnc.shipped_programs_rational
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shipped_programs_rational $<TARGET_FILE:decas> ${decas_ncfiles}
      ${CMAKE_CURRENT_BINARY_DIR}/shipped_rational)
  set_tests_properties(import.linuxcnc.shipped_programs_rational PROPERTIES TIMEOUT 300 COST 50)
endif()

# An interrupted run leaves no temporary: SIGTERM while LinuxCNC's interpreter loops endlessly
# (exit by the signal, 143), and the reader's folder in TMPDIR is gone.
set(interrupt_dir ${CMAKE_CURRENT_BINARY_DIR}/interrupt)
file(MAKE_DIRECTORY ${interrupt_dir}/tmp)
file(WRITE ${interrupt_dir}/loop.ngc "G21 F100\nG1 X1\no100 while [1]\nG1 X2\nG1 X1\no100 endwhile\nM2\n")
add_test(NAME import.linuxcnc.interrupted_run_leaves_no_temporary
  COMMAND sh -c "rm -rf \"$1\"/tmp/*; TMPDIR=\"$1/tmp\" \"$0\" convert \"$1/loop.ngc\" -o \"$1/loop.json\" & p=$!; sleep 1; ls -A \"$1/tmp\"; kill -TERM $p; wait $p; s=$?; left=$(ls -A \"$1/tmp\"); echo \"status $s, left: $left\"; test $s -eq 143 && test -z \"$left\" && test ! -e \"$1/loop.json\""
    $<TARGET_FILE:decas> ${interrupt_dir})
