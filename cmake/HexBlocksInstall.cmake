# Installation of the package files (included at the end of the top-level CMakeLists.txt):
#   <libdir>/cmake/hexblocks/   hexblocksConfig.cmake, hexblocksConfigVersion.cmake and the
#                               exported targets hexblocks::hexblocks (the C ABI) and, when the
#                               Fortran module is built, hexblocks::hexblocks_fortran
#   <libdir>/pkgconfig/         hexblocks.pc (C only)
#   <datadir>/doc/hexblocks/    README.md, docs/*.md, the plugin's README
#   <datadir>/hexblocks/examples/  the standalone examples project (examples/CMakeLists.txt)
# Users:
#   find_package(hexblocks 0.1 REQUIRED)      # or: find_package(hexblocks 0.1 REQUIRED COMPONENTS fortran)
#   target_link_libraries(app PRIVATE hexblocks::hexblocks)
# Everything is relative to the prefix: `cmake --install build --prefix /elsewhere` works.
include(CMakePackageConfigHelpers)

set(HB_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/hexblocks)
set(HB_INSTALL_PKGCONFIGDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# ------------------------------------------------------------------ CMake package
install(EXPORT hexblocksTargets
  NAMESPACE hexblocks::
  FILE hexblocksTargets.cmake
  DESTINATION ${HB_INSTALL_CMAKEDIR})

set(HB_CONFIG_HAS_FORTRAN OFF)
if(TARGET hexblocks_fortran)
  set(HB_CONFIG_HAS_FORTRAN ON)
endif()
configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/hexblocksConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/hexblocksConfig.cmake
  INSTALL_DESTINATION ${HB_INSTALL_CMAKEDIR})
# 0.x: the ABI number is the guarantee (libhexblocks.so.1); a 0.y request accepts any 0.z >= 0.y.
write_basic_package_version_file(
  ${CMAKE_BINARY_DIR}/cmake/hexblocksConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_BINARY_DIR}/cmake/hexblocksConfig.cmake
  ${CMAKE_BINARY_DIR}/cmake/hexblocksConfigVersion.cmake
  DESTINATION ${HB_INSTALL_CMAKEDIR})

# ------------------------------------------------------------------ pkg-config
# Relocatable: prefix is found from the .pc file's own place (${pcfiledir}).
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(HB_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(HB_PC_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}")
  set(HB_PC_INCLUDEDIR "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
else()
  file(RELATIVE_PATH _hb_pc_up /${HB_INSTALL_PKGCONFIGDIR} /)
  string(REGEX REPLACE "/$" "" _hb_pc_up "${_hb_pc_up}")
  set(HB_PC_PREFIX "\${pcfiledir}/${_hb_pc_up}")
  set(HB_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(HB_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/hexblocks.pc.in ${CMAKE_BINARY_DIR}/cmake/hexblocks.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/cmake/hexblocks.pc DESTINATION ${HB_INSTALL_PKGCONFIGDIR})

# ------------------------------------------------------------------ documentation
set(HB_INSTALL_DOCDIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/hexblocks)
file(GLOB _hb_docs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${_hb_docs} DESTINATION ${HB_INSTALL_DOCDIR})
if(EXISTS ${PROJECT_SOURCE_DIR}/gmsh_plugin/README.md)
  install(FILES ${PROJECT_SOURCE_DIR}/gmsh_plugin/README.md DESTINATION ${HB_INSTALL_DOCDIR}
    RENAME gmsh_plugin.md)
endif()

# ------------------------------------------------------------------ examples
# The standalone examples project, buildable from the installed copy (see its CMakeLists.txt).
set(HB_INSTALL_EXAMPLESDIR ${CMAKE_INSTALL_DATADIR}/hexblocks/examples)
install(FILES
  ${PROJECT_SOURCE_DIR}/examples/CMakeLists.txt
  ${PROJECT_SOURCE_DIR}/examples/Makefile.pkgconfig
  ${PROJECT_SOURCE_DIR}/examples/box.geo
  ${PROJECT_SOURCE_DIR}/examples/lshape.geo
  DESTINATION ${HB_INSTALL_EXAMPLESDIR})
install(FILES ${PROJECT_SOURCE_DIR}/examples/c/hexmesh.c DESTINATION ${HB_INSTALL_EXAMPLESDIR}/c)
install(FILES ${PROJECT_SOURCE_DIR}/examples/fortran/hexmesh.f90 DESTINATION ${HB_INSTALL_EXAMPLESDIR}/fortran)
