# The LinuxCNC G-code reader: LinuxCNC's interpreter (librs274, GPL-2.0, Debian's
# linuxcnc-uspace and linuxcnc-uspace-dev) with decas's canonical machining functions. Its own
# library, so that a build without it (-DDECAS_WITH_LINUXCNC=OFF) links no GPL code (README,
# "License"). Found by import/CMakeLists.txt; its tests are in tests/import/linuxcnc.
add_library(decas_import_linuxcnc STATIC
  src/canon.cpp
  src/linuxcnc.cpp
)
add_library(decas::import_linuxcnc ALIAS decas_import_linuxcnc)
target_include_directories(decas_import_linuxcnc PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# LinuxCNC's headers are not warning-clean: a system include directory.
# librs274 embeds Python: its host names the built-in modules (canon.cpp), so Python's headers.
find_package(Python3 REQUIRED COMPONENTS Development)
target_include_directories(decas_import_linuxcnc SYSTEM PRIVATE ${DECAS_LINUXCNC_INCLUDE_DIR} ${Boost_INCLUDE_DIRS}
  ${Python3_INCLUDE_DIRS})
target_link_libraries(decas_import_linuxcnc PUBLIC decas_import PRIVATE ${DECAS_LINUXCNC_LIBRARY} ${DECAS_LINUXCNC_TOOLDATA_LIBRARY})
target_compile_options(decas_import_linuxcnc PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(decas_import_linuxcnc PROPERTIES POSITION_INDEPENDENT_CODE ON)
