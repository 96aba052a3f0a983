# abi_install: `cmake --install` of this build into a temporary staging directory, then a C99
# program (-std=c99 -pedantic-errors -Wall -Wextra -Werror), a C++ program and (with Fortran)
# a Fortran program are compiled against the INSTALLED header, module and library only, and run.
# Flags, compilers and properties: tests/support/install_test.cmake.
include(${CMAKE_CURRENT_LIST_DIR}/support/install_test.cmake)
add_test(NAME abi_install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_install.sh
          ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/abi_install
          ${CMAKE_C_COMPILER} ${CMAKE_CXX_COMPILER} "${HB_INSTALL_TEST_FC}" "${HB_INSTALL_TEST_SAN_FLAGS}"
          ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
hb_install_test_properties(abi_install 600)
