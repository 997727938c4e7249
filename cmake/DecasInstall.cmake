# DecasInstall.cmake -- `cmake --install`: the command, the libraries and their headers, the
# generated constants, the RTL sources, and a CMake package so that another project can write
#   find_package(decas REQUIRED)  target_link_libraries(app PRIVATE decas::kernel decas::import)
# (decas::kernel, decas::geometry, decas::formats, decas::analysis, decas::planner, decas::baseline,
# decas::import).
include(CMakePackageConfigHelpers)

get_property(decas_libraries GLOBAL PROPERTY DECAS_INSTALLED_LIBRARIES)
get_property(decas_include_dirs GLOBAL PROPERTY DECAS_INSTALLED_INCLUDE_DIRS)
install(TARGETS ${decas_libraries} EXPORT decasTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(dir IN LISTS decas_include_dirs)
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES ${DECAS_GENERATED_INCLUDE}/decas/kernel/defs_generated.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/decas/kernel)
# The RTL, for HDL users (rtl/decas.core lists the same files for FuseSoC).
file(GLOB decas_rtl_files ${PROJECT_SOURCE_DIR}/rtl/*.v ${PROJECT_SOURCE_DIR}/rtl/*.vh)
install(FILES ${decas_rtl_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/decas/rtl)

install(EXPORT decasTargets NAMESPACE decas:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/decas)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/decasConfig.cmake.in
  ${PROJECT_BINARY_DIR}/decasConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/decas
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/decasConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/decasConfig.cmake ${PROJECT_BINARY_DIR}/decasConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/decas)
