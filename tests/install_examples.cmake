# install_examples: `cmake --install` of this build into a temporary prefix, then the
# standalone examples/ project is configured (find_package(hexblocks), -DCMAKE_PREFIX_PATH) and
# built, a box tet mesh is made with gmsh (examples/box.geo, MSH 4.1) and the C and (with
# Fortran) the Fortran example run on it: each must write a hex .msh with type-5 elements.
# pkgconfig_example: the same install, then examples/c/hexmesh.c compiled with
# `cc $(pkg-config --cflags --libs hexblocks)` (the installed hexblocks.pc) and run.
# Flags, compilers and properties: tests/support/install_test.cmake.
include(${CMAKE_CURRENT_LIST_DIR}/support/install_test.cmake)
if(HB_GMSH_EXE)
  set(_hb_ex_gmsh ${HB_GMSH_EXE})
else()
  set(_hb_ex_gmsh gmsh)
endif()
foreach(_hb_ex_mode install_examples pkgconfig_example)
  add_test(NAME ${_hb_ex_mode}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_install_examples.sh ${_hb_ex_mode}
            ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${_hb_ex_mode} ${CMAKE_SOURCE_DIR}/examples
            ${CMAKE_COMMAND} ${CMAKE_C_COMPILER} "${HB_INSTALL_TEST_FC}" "${HB_INSTALL_TEST_SAN_FLAGS}" ${_hb_ex_gmsh})
  hb_install_test_properties(${_hb_ex_mode} 900)
endforeach()
