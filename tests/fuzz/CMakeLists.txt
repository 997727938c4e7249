# libFuzzer targets, one per parser, and their CTest runs (DECAS_FUZZ=ON, clang only; see
# docs/verification.md, "Fuzzing and sanitizers"). Each target is decas_fuzz_<name>:
#   path_json  decas::parse_path_json, the path_to_json round trip, exact-mode planning
#   steps      decas::parse_step_file, the format_step_file round trip, analyse on a fixed path
#   gcode      decas::import::import_gcode          svg   decas::import::import_svg
#   text_job   decas::import::parse_text_job, then import_text with the test font
#   kernel     structure-aware: random small paths -> run_path; exact landing and the 0.5 BLU bound
# Seed corpora are copied at configure time into <build>/tests/fuzz/seeds/<name>: the examples of
# the format (examples/) and the hand-written seeds of seeds/<name>/.
# CTest (label fuzz):
#   fuzz.smoke.<name>        a bounded run from the seeds (DECAS_FUZZ_SMOKE_RUNS inputs or
#                            DECAS_FUZZ_SMOKE_SECONDS, whichever comes first; fuzzrun.py smoke):
#                            fails on a crash, leak, timeout or out-of-memory other than the
#                            known open findings of found/<name>/
#   fuzz.regressions.<name>  replays regressions/<name>/*: inputs that crashed once, now fixed
#   fuzz.found.<name>        DISABLED: the crashes of found/<name>/ not fixed yet (listed, not run)
set(DECAS_FUZZ_SMOKE_RUNS 20000 CACHE STRING "Inputs each CTest fuzz smoke run executes at most")
set(DECAS_FUZZ_SMOKE_SECONDS 10 CACHE STRING "Seconds each CTest fuzz smoke run takes at most")
set(DECAS_FUZZ_FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
# Every target's binary, seeds, dictionary and input size limit, for fuzzrun.py (CTest, scripts/fuzz).
set(DECAS_FUZZ_MANIFEST ${CMAKE_CURRENT_BINARY_DIR}/targets.json)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

function(decas_fuzz_target name)
  cmake_parse_arguments(arg "" "SOURCE;DICT;MAX_LEN" "LIBRARIES;EXAMPLES" ${ARGN})
  set(target decas_fuzz_${name})
  add_executable(${target} ${arg_SOURCE})
  target_link_libraries(${target} PRIVATE ${arg_LIBRARIES})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer -Wall -Wextra -Wpedantic)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE DECAS_FUZZ_FONT="${DECAS_FUZZ_FONT}")

  set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
  file(GLOB seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}/*)
  foreach(pattern IN LISTS arg_EXAMPLES)
    file(GLOB examples CONFIGURE_DEPENDS ${DECAS_EXAMPLES_DIR}/${pattern})
    list(APPEND seeds ${examples})
  endforeach()
  file(REMOVE_RECURSE ${seed_dir})
  file(MAKE_DIRECTORY ${seed_dir})
  file(COPY ${seeds} DESTINATION ${seed_dir})

  set(dict "")
  if(arg_DICT)
    set(dict ${CMAKE_CURRENT_SOURCE_DIR}/dict/${arg_DICT})
  endif()
  set_property(GLOBAL APPEND PROPERTY DECAS_FUZZ_MANIFEST
    "    \"${name}\": {\"binary\": \"$<TARGET_FILE:${target}>\", \"seeds\": \"${seed_dir}\", \"dict\": \"${dict}\", \"max_len\": ${arg_MAX_LEN}}")
  add_test(NAME fuzz.smoke.${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzzrun.py smoke --manifest ${DECAS_FUZZ_MANIFEST}
            --target ${name} --runs ${DECAS_FUZZ_SMOKE_RUNS} --seconds ${DECAS_FUZZ_SMOKE_SECONDS}
            --work ${CMAKE_CURRENT_BINARY_DIR}/smoke/${name})
  math(EXPR smoke_timeout "${DECAS_FUZZ_SMOKE_SECONDS} + 240")
  set_tests_properties(fuzz.smoke.${name} PROPERTIES LABELS fuzz TIMEOUT ${smoke_timeout})

  # Replayed: each file runs once; the test fails if any still crashes, leaks or trips a check.
  file(GLOB regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  if(regressions)
    add_test(NAME fuzz.regressions.${name} COMMAND ${target} ${regressions})
    set_tests_properties(fuzz.regressions.${name} PROPERTIES LABELS fuzz)
  endif()
  # Not replayed yet (the defects are open): listed as disabled so that every CTest run names them.
  file(GLOB found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/found/${name}/*)
  if(found)
    add_test(NAME fuzz.found.${name} COMMAND ${target} ${found})
    set_tests_properties(fuzz.found.${name} PROPERTIES LABELS fuzz DISABLED TRUE)
  endif()
endfunction()

decas_fuzz_target(path_json SOURCE fuzz_path_json.cpp DICT json.dict MAX_LEN 4096
  LIBRARIES decas_formats decas_kernel EXAMPLES paths/*.json)
decas_fuzz_target(steps SOURCE fuzz_steps.cpp DICT steps.dict MAX_LEN 4096
  LIBRARIES decas_analysis decas_formats decas_kernel)
decas_fuzz_target(gcode SOURCE fuzz_gcode.cpp DICT gcode.dict MAX_LEN 4096
  LIBRARIES decas_import decas_formats EXAMPLES gcode/*.ngc)
decas_fuzz_target(svg SOURCE fuzz_svg.cpp DICT svg.dict MAX_LEN 4096
  LIBRARIES decas_import decas_formats EXAMPLES svg/*.svg)
decas_fuzz_target(text_job SOURCE fuzz_text_job.cpp DICT json.dict MAX_LEN 1024
  LIBRARIES decas_import decas_formats EXAMPLES text/*.json)
decas_fuzz_target(kernel SOURCE fuzz_kernel.cpp MAX_LEN 256 LIBRARIES decas_kernel)

get_property(manifest_entries GLOBAL PROPERTY DECAS_FUZZ_MANIFEST)
list(JOIN manifest_entries ",\n" manifest_targets)
file(GENERATE OUTPUT ${DECAS_FUZZ_MANIFEST} CONTENT
"{\"source_root\": \"${PROJECT_SOURCE_DIR}\",
 \"found\": \"${CMAKE_CURRENT_SOURCE_DIR}/found\",
 \"targets\": {
${manifest_targets}
 }}
")
