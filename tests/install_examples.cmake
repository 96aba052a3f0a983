# install_examples: `cmake --install` of this build into a temporary prefix, then the
# standalone examples/ project is configured (find_package(hexblocks), -DCMAKE_PREFIX_PATH) and
# built, a box tet mesh is made with gmsh (examples/box.geo, MSH 4.1) and the C and (with
# Fortran) the Fortran example run on it: each must write a hex .msh with type-5 elements.
# pkgconfig_example: the same install, then examples/c/hexmesh.c compiled with
# `cc $(pkg-config --cflags --libs hexblocks)` (the installed hexblocks.pc) and run.
# Both install the whole build: run them alone (RUN_SERIAL), after everything is built.
set(_hb_ex_flags "")
if(HB_SANITIZE)
  string(REPLACE ";" "," _hb_ex_san "${HB_SANITIZE}")
  set(_hb_ex_flags "-fsanitize=${_hb_ex_san} -fno-omit-frame-pointer")
endif()
set(_hb_ex_fc "")
if(HB_BUILD_FORTRAN AND CMAKE_Fortran_COMPILER)
  set(_hb_ex_fc ${CMAKE_Fortran_COMPILER})
endif()
if(HB_GMSH_EXE)
  set(_hb_ex_gmsh ${HB_GMSH_EXE})
else()
  set(_hb_ex_gmsh gmsh)
endif()
foreach(_hb_ex_mode install_examples pkgconfig_example)
  add_test(NAME ${_hb_ex_mode}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_install_examples.sh ${_hb_ex_mode}
            ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${_hb_ex_mode} ${CMAKE_SOURCE_DIR}/examples
            ${CMAKE_COMMAND} ${CMAKE_C_COMPILER} "${_hb_ex_fc}" "${_hb_ex_flags}" ${_hb_ex_gmsh})
  set_tests_properties(${_hb_ex_mode} PROPERTIES RUN_SERIAL TRUE TIMEOUT 900
    ENVIRONMENT "OMP_NUM_THREADS=2")
endforeach()
