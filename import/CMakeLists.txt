# Importers (G-code, SVG, text): toolpaths users already have, converted to decas-path/1.
# Their tests are in tests/import.
find_package(pugixml REQUIRED)
find_package(Freetype REQUIRED)

add_library(decas_import STATIC
  src/builder.cpp
  src/approx.cpp
  src/nurbs.cpp
  src/rational.cpp
  src/gcode.cpp
  src/svg.cpp
  src/text.cpp
  src/detect.cpp
)
add_library(decas::import ALIAS decas_import)
target_include_directories(decas_import PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The importers produce paths and notes (formats) from curves (geometry); they know nothing of
# the analysis.
target_link_libraries(decas_import PUBLIC decas_formats decas_geometry
  PRIVATE pugixml::pugixml Freetype::Freetype nlohmann_json::nlohmann_json)
target_compile_options(decas_import PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(decas_import PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME import)
set_property(GLOBAL APPEND PROPERTY DECAS_INSTALLED_LIBRARIES decas_import)
set_property(GLOBAL APPEND PROPERTY DECAS_INSTALLED_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The LinuxCNC reader: a library of its own (GPL-2.0 code linked), not installed.
if(DECAS_WITH_LINUXCNC)
  add_subdirectory(linuxcnc)
endif()

