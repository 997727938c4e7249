# Importer tests: unit tests of G-code, SVG, text and NURBS, and the command on the import examples.
# Unit tests (GoogleTest).
include(GoogleTest)
add_executable(decas_import_tests
  test_util.cpp
  test_gcode.cpp
  test_svg.cpp
  test_text.cpp
  test_nurbs.cpp
  test_limits.cpp
  test_rational_arcs.cpp
)
target_link_libraries(decas_import_tests PRIVATE decas_import decas_analysis decas_formats GTest::gtest_main)
target_compile_definitions(decas_import_tests PRIVATE
  DECAS_TEST_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
  DECAS_EXAMPLES_DIR="${DECAS_EXAMPLES_DIR}")
gtest_discover_tests(decas_import_tests DISCOVERY_MODE PRE_TEST)

# End-to-end: the decas command on every import example (run, and convert + run of the result).
# The decas target is defined later (apps/decas); generator expressions resolve at generate time.
set(decas_import_examples
  gcode/shapes.ngc
  svg/drawing.svg
  text/hello.json
)
foreach(example IN LISTS decas_import_examples)
  string(MAKE_C_IDENTIFIER "${example}" example_id)
  set(example_out ${CMAKE_CURRENT_BINARY_DIR}/example_runs/${example_id})
  add_test(NAME import.example.run.${example_id}
    COMMAND $<TARGET_FILE:decas> run ${DECAS_EXAMPLES_DIR}/${example} --quiet
        --steps ${example_out}.steps.txt --report ${example_out}.report.json
        --plot ${example_out}.plot.svg)
  add_test(NAME import.example.convert.${example_id}
    COMMAND $<TARGET_FILE:decas> convert ${DECAS_EXAMPLES_DIR}/${example} -o ${example_out}.path.json)
endforeach()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/example_runs)

# The command line: `decas text`, a convert round trip, exit status 2 on bad input with a
# file:line:column message, and no output file left behind.
set(cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${cli_dir})
file(WRITE ${cli_dir}/bad.ngc "G0 X1\nG1 X2 E1000\n")
file(WRITE ${cli_dir}/bad.svg "<svg>\n<path d=\"M0 0 L1 1\">\n</svg>\n")
add_test(NAME import.cli.text
  COMMAND $<TARGET_FILE:decas> text "Hi" --font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
    --height 1000 --lift 100 -o ${cli_dir}/hi.json)
add_test(NAME import.cli.text_run
  COMMAND $<TARGET_FILE:decas> run ${cli_dir}/hi.json --quiet --steps ${cli_dir}/hi.steps.txt
    --report ${cli_dir}/hi.report.json --plot ${cli_dir}/hi.plot.svg)
set_tests_properties(import.cli.text_run PROPERTIES DEPENDS import.cli.text)
add_test(NAME import.cli.convert_steps_per_mm
  COMMAND $<TARGET_FILE:decas> convert ${DECAS_EXAMPLES_DIR}/gcode/shapes.ngc
    --steps-per-mm X=80,Y=80,Z=40 -o ${cli_dir}/shapes80.json)
# These check the builtin G-code reader's messages (line and column): --gcode=builtin for G-code
# ($4, unquoted: nothing for SVG).
foreach(bad IN ITEMS bad.ngc bad.svg)
  string(MAKE_C_IDENTIFIER "${bad}" bad_id)
  set(reader_option "")
  if(bad MATCHES "[.]ngc$")
    set(reader_option "--gcode=builtin")
  endif()
  add_test(NAME import.cli.error_${bad_id}
    COMMAND sh -c "rm -f \"$2\"; \"$0\" convert \"$1\" $4 -o \"$2\" 2>\"$2.err\"; s=$?; cat \"$2.err\"; test $s -eq 2 && test ! -e \"$2\" && grep -q \"decas: error: .*$3\" \"$2.err\""
      $<TARGET_FILE:decas> ${cli_dir}/${bad} ${cli_dir}/${bad_id}.out.json "${bad}:[0-9]*:[0-9]*:" "${reader_option}")
endforeach()
if(TARGET decas_import_linuxcnc)
  # The LinuxCNC reader: exit 2, LinuxCNC's message with the file and line, nothing written.
  add_test(NAME import.cli.error_bad_ngc_linuxcnc
    COMMAND sh -c "rm -f \"$2\"; \"$0\" convert \"$1\" --gcode linuxcnc -o \"$2\" 2>\"$2.err\"; s=$?; cat \"$2.err\"; test $s -eq 2 && test ! -e \"$2\" && grep -q \"decas: error: .*bad.ngc:2: LinuxCNC: \" \"$2.err\""
      $<TARGET_FILE:decas> ${cli_dir}/bad.ngc ${cli_dir}/bad_ngc_linuxcnc.out.json)
endif()
# A reader that does not exist, and the subroutine path with the builtin reader: usage errors.
add_test(NAME import.cli.error_unknown_gcode_reader
  COMMAND sh -c "\"$0\" convert \"$1\" --gcode fanuc -o \"$2\"; test $? -eq 2 && test ! -e \"$2\""
    $<TARGET_FILE:decas> ${DECAS_EXAMPLES_DIR}/gcode/shapes.ngc ${cli_dir}/fanuc.json)
add_test(NAME import.cli.error_subroutine_path_builtin
  COMMAND sh -c "\"$0\" convert \"$1\" --gcode builtin --subroutine-path /tmp -o \"$2\"; test $? -eq 2 && test ! -e \"$2\""
    $<TARGET_FILE:decas> ${DECAS_EXAMPLES_DIR}/gcode/shapes.ngc ${cli_dir}/subs_builtin.json)
add_test(NAME import.example.run.gcode_shapes_ngc_builtin
  COMMAND $<TARGET_FILE:decas> run ${DECAS_EXAMPLES_DIR}/gcode/shapes.ngc --gcode builtin --quiet
    --steps ${CMAKE_CURRENT_BINARY_DIR}/example_runs/builtin.steps.txt
    --report ${CMAKE_CURRENT_BINARY_DIR}/example_runs/builtin.report.json
    --plot ${CMAKE_CURRENT_BINARY_DIR}/example_runs/builtin.plot.svg)
add_test(NAME import.cli.error_missing_font
  COMMAND sh -c "\"$0\" text x --font /nonexistent.ttf --height 10 -o \"$1\"; test $? -eq 2 && test ! -e \"$1\""
    $<TARGET_FILE:decas> ${cli_dir}/nofont.json)
add_test(NAME import.cli.error_run_bad_gcode
  COMMAND sh -c "rm -f \"$2\"; \"$0\" run \"$1\" --quiet --steps \"$2\" --report \"$2.r\" --plot \"$2.p\"; test $? -eq 2 && test ! -e \"$2\""
    $<TARGET_FILE:decas> ${cli_dir}/bad.ngc ${cli_dir}/bad.steps.txt)

# Hostile inputs of issue #12 (docs/import.md, "Limits"), through the command: each is refused
# with exit status 2, a message at its place, and no output. Before the fixes they crashed (deep
# JSON and SVG: status 139), escaped as internal errors (status 1) or dropped an arc (status 0).
string(REPEAT "[" 100000 deep_open)
string(REPEAT "]" 100000 deep_close)
string(REPEAT "<g>" 5000 svg_open)
string(REPEAT "</g>" 5000 svg_close)
string(REPEAT "9" 400 long_number)
file(WRITE ${cli_dir}/deep_coord.json
  "{\"format\":\"decas-path/1\",\"axes\":[\"X\"],\"segments\":[{\"bezier\":[[0],[${deep_open}${deep_close}]]}]}")
file(WRITE ${cli_dir}/deep_text.json "{\"format\":\"decas-text/1\",\"text\":${deep_open}${deep_close}}")
file(WRITE ${cli_dir}/deep.svg "<svg>${svg_open}<path d=\"M0 0 L10 10\"/>${svg_close}</svg>\n")
file(WRITE ${cli_dir}/huge_turns.ngc "G1 X10\nG3 X10 Y0 I1 J0 P2147483648\n")
file(WRITE ${cli_dir}/long_feed.ngc "G1 X10 F${long_number}\n")
file(WRITE ${cli_dir}/overflow.json "{\"format\":\"decas-path/1\",\"axes\":[\"X\"],\"segments\":[{\"bezier\":[[0],[1e999]]}]}")
file(WRITE ${cli_dir}/overflow_text.json
  "{\"format\":\"decas-text/1\",\"text\":\"a\",\"font\":\"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf\",\"height\":1e999}")
set(hostile_cases
  "deep_coord.json|deep_coord.json: line 1, column 94: arrays and objects nested deeper than 32"
  "deep_text.json|deep_text.json: line 1, column 64: arrays and objects nested deeper than 32"
  "deep.svg|deep.svg:1:775: <g>: elements nested deeper than 256"
  "huge_turns.ngc|huge_turns.ngc:2:17: P (number of turns) must be an integer from 1 to 1000"
  "long_feed.ngc|long_feed.ngc:1:9: number 9*\\.\\.\\. after 'F' is out of range"
  "overflow.json|overflow.json: line 1, column 67: number 1e999 is out of range"
  "overflow_text.json|overflow_text.json: line 1, column 103: number 1e999 is out of range")
foreach(hostile IN LISTS hostile_cases)
  string(REPLACE "|" ";" hostile "${hostile}")
  list(GET hostile 0 hostile_file)
  list(GET hostile 1 hostile_message)
  string(MAKE_C_IDENTIFIER "${hostile_file}" hostile_id)
  set(reader_option "")
  if(hostile_file MATCHES "[.]ngc$")
    set(reader_option "--gcode=builtin")  # the builtin reader's limits
  endif()
  add_test(NAME import.cli.hostile_${hostile_id}
    COMMAND sh -c "rm -f \"$2\"; \"$0\" convert \"$1\" $4 -o \"$2\" 2>\"$2.err\"; s=$?; cat \"$2.err\"; test $s -eq 2 && test ! -e \"$2\" && grep -q \"^decas: error: .*$3\" \"$2.err\""
      $<TARGET_FILE:decas> ${cli_dir}/${hostile_file} ${cli_dir}/${hostile_id}.out.json "${hostile_message}" "${reader_option}")
endforeach()
# `decas text` with an overlong '/' (C0 AF): it drew "a/b".
add_test(NAME import.cli.text_overlong_utf8
  COMMAND sh -c "rm -f \"$1\"; \"$0\" text \"$(printf 'a\\300\\257b')\" --font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf --height 1000 -o \"$1\" 2>\"$1.err\"; s=$?; cat \"$1.err\"; test $s -eq 2 && test ! -e \"$1\" && grep -q '^decas: error: text: invalid UTF-8 at byte 2 (bytes c0 af 62)' \"$1.err\""
    $<TARGET_FILE:decas> ${cli_dir}/overlong.json)

# The LinuxCNC G-code reader (built when LinuxCNC's interpreter is there).
if(TARGET decas_import_linuxcnc)
  add_subdirectory(linuxcnc)
endif()
