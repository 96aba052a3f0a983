# The Fortran 2003 module `hexblocks` (iso_c_binding interfaces to the C ABI) and its test.
# The top level enables Fortran when HB_BUILD_FORTRAN is ON (cmake/HexBlocksDependencies.cmake).
if(NOT HB_BUILD_FORTRAN)
  return()
endif()

# The module library: the string helpers of the module (the interfaces themselves bind
# straight to libhexblocks). Consumers link libhexblocks_fortran and use the .mod file.
add_library(hexblocks_fortran SHARED hexblocks.f90)
target_link_libraries(hexblocks_fortran PUBLIC hexblocks)
set(HB_FORTRAN_MODDIR ${CMAKE_CURRENT_BINARY_DIR}/mod)
# .mod files are specific to the compiler and its version: installed under include/hexblocks/
# fortran, next to the C header (one compiler per installation, as Debian does it).
set(HB_FORTRAN_MOD_INSTALL_DIR ${CMAKE_INSTALL_INCLUDEDIR}/hexblocks/fortran)
set_target_properties(hexblocks_fortran PROPERTIES
  Fortran_MODULE_DIRECTORY ${HB_FORTRAN_MODDIR}
  VERSION ${PROJECT_VERSION} SOVERSION ${HB_ABI_VERSION})
target_include_directories(hexblocks_fortran PUBLIC
  $<BUILD_INTERFACE:${HB_FORTRAN_MODDIR}>
  $<INSTALL_INTERFACE:${HB_FORTRAN_MOD_INSTALL_DIR}>)
target_compile_options(hexblocks_fortran PRIVATE -std=f2003 -Wall -Wextra -pedantic)

install(TARGETS hexblocks_fortran EXPORT hexblocksTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${HB_FORTRAN_MODDIR}/hexblocks.mod DESTINATION ${HB_FORTRAN_MOD_INSTALL_DIR})

if(HB_BUILD_TESTS)
  add_executable(test_fortran test_fortran.f90)
  target_link_libraries(test_fortran PRIVATE hexblocks_fortran)
  target_compile_options(test_fortran PRIVATE -std=f2003 -Wall -Wextra -pedantic)
  add_test(NAME fortran_abi COMMAND test_fortran)
endif()
