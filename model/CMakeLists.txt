# The reference model, as five libraries (model/README.md):
#   kernel    the bit-exact arithmetic the RTL mirrors (no file formats, no floating point)
#   geometry  floating-point Bezier math shared by the analysis and the importers
#   formats   decas-path/1, decas-steps/1, decas-report/1, atomic file output
#   analysis  measuring step streams against curves, the plot
#   planner   the feed governor's path planner: arc length, junction speeds, trapezoid profiles
#   governor  the feed governor clock by clock (bit-exact with the RTL), its registers, governed runs
#   baseline  the chord baseline decas is measured against (chords + Bresenham lines)
#   card      the motion card clock by clock (bit-exact with its RTL): link, command unit, queue,
#             the governed core fed by load words, step/dir stage, counters, the whole card
function(decas_library name)
  cmake_parse_arguments(arg "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(decas_${name} STATIC ${arg_SOURCES})
  add_library(decas::${name} ALIAS decas_${name})
  target_include_directories(decas_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(decas_${name} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
  target_compile_options(decas_${name} PRIVATE -Wall -Wextra -Wpedantic)
  set_target_properties(decas_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY DECAS_INSTALLED_LIBRARIES decas_${name})
  set_property(GLOBAL APPEND PROPERTY DECAS_INSTALLED_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
endfunction()

add_subdirectory(kernel)
add_subdirectory(geometry)
add_subdirectory(formats)
add_subdirectory(analysis)
add_subdirectory(planner)
add_subdirectory(governor)
add_subdirectory(baseline)
add_subdirectory(card)
