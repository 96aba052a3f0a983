# The HexBlocks examples: a standalone CMake project built against an INSTALLED HexBlocks
# (the top-level CMakeLists.txt does not include this directory).
#
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/where/hexblocks/is/installed
#   cmake --build build-examples
#   gmsh -3 examples/box.geo -format msh41 -o box.msh
#   build-examples/hexmesh box.msh box_hex.msh        # C
#   build-examples/hexmesh_f box.msh box_hex_f.msh    # Fortran (when available)
#
# The Fortran example is built when the installation has the Fortran module
# (hexblocks::hexblocks_fortran) and a Fortran compiler is found; HB_EXAMPLES_FORTRAN=OFF skips it.
cmake_minimum_required(VERSION 3.18)
project(hexblocks_examples LANGUAGES C)

find_package(hexblocks 0.1 REQUIRED)

add_executable(hexmesh c/hexmesh.c)
set_target_properties(hexmesh PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(hexmesh PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(hexmesh PRIVATE hexblocks::hexblocks)

option(HB_EXAMPLES_FORTRAN "Build the Fortran example" ON)
if(HB_EXAMPLES_FORTRAN AND TARGET hexblocks::hexblocks_fortran)
  include(CheckLanguage)
  check_language(Fortran)
  if(CMAKE_Fortran_COMPILER)
    enable_language(Fortran)
    add_executable(hexmesh_f fortran/hexmesh.f90)
    set_target_properties(hexmesh_f PROPERTIES Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mod)
    target_compile_options(hexmesh_f PRIVATE -std=f2003 -Wall -Wextra -pedantic)
    target_link_libraries(hexmesh_f PRIVATE hexblocks::hexblocks_fortran)
  else()
    message(STATUS "No Fortran compiler: the Fortran example is not built")
  endif()
else()
  message(STATUS "The Fortran example is not built (no hexblocks::hexblocks_fortran, or HB_EXAMPLES_FORTRAN=OFF)")
endif()
