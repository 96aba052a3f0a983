# abi_install: `cmake --install` of this build into a temporary staging directory, then a C99
# program (-std=c99 -pedantic-errors -Wall -Wextra -Werror), a C++ program and (with Fortran)
# a Fortran program are compiled against the INSTALLED header, module and library only, and run.
# Under HB_SANITIZE the programs get the same -fsanitize flags (an instrumented library needs
# an instrumented program).
set(_hb_san_flags "")
if(HB_SANITIZE)
  string(REPLACE ";" "," _hb_san "${HB_SANITIZE}")
  set(_hb_san_flags "-fsanitize=${_hb_san} -fno-omit-frame-pointer")
endif()
set(_hb_fc "")
if(HB_BUILD_FORTRAN AND CMAKE_Fortran_COMPILER)
  set(_hb_fc ${CMAKE_Fortran_COMPILER})
endif()
add_test(NAME abi_install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_install.sh
          ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/abi_install
          ${CMAKE_C_COMPILER} ${CMAKE_CXX_COMPILER} "${_hb_fc}" "${_hb_san_flags}"
          ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
# It installs the whole build: run it alone, after everything is built.
set_tests_properties(abi_install PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
