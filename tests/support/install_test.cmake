# What the tests that stage an install of this build share (tests/abi_install.cmake,
# tests/install_examples.cmake): the flags and compilers their programs are built with, and the
# test properties. The staging itself is in their scripts (tests/scripts/check_install*.sh).
include_guard(GLOBAL)

# HB_INSTALL_TEST_SAN_FLAGS: under HB_SANITIZE, the programs built against the installed
# library get the same -fsanitize flags (an instrumented library needs an instrumented program).
set(HB_INSTALL_TEST_SAN_FLAGS "")
if(HB_SANITIZE)
  string(REPLACE ";" "," _hb_install_san "${HB_SANITIZE}")
  set(HB_INSTALL_TEST_SAN_FLAGS "-fsanitize=${_hb_install_san} -fno-omit-frame-pointer")
endif()
# HB_INSTALL_TEST_FC: the Fortran compiler, "" without Fortran (the scripts then skip it).
set(HB_INSTALL_TEST_FC "")
if(HB_BUILD_FORTRAN AND CMAKE_Fortran_COMPILER)
  set(HB_INSTALL_TEST_FC ${CMAKE_Fortran_COMPILER})
endif()

# hb_install_test_properties(<test> <timeout seconds>): each installs the whole build, so it
# runs alone (RUN_SERIAL), after everything is built.
function(hb_install_test_properties name timeout)
  set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE TIMEOUT ${timeout} ENVIRONMENT "OMP_NUM_THREADS=2")
endfunction()
