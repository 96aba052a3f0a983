# Every dependency is a Debian package; a missing one stops the configure step with the
# package to install (scripts/install-deps.sh installs them all).
macro(hb_missing what pkg)
  message(FATAL_ERROR "HexBlocks: ${what} not found. Install the Debian package: apt-get install -y ${pkg}"
                      " (or run scripts/install-deps.sh)")
endmacro()

find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  hb_missing("Eigen3" "libeigen3-dev")
endif()

find_path(HB_LBFGSPP_INCLUDE LBFGS.h PATHS /usr/include /usr/local/include)
if(NOT HB_LBFGSPP_INCLUDE OR NOT EXISTS ${HB_LBFGSPP_INCLUDE}/LBFGSpp/Param.h)
  hb_missing("LBFGS++ (LBFGS.h)" "liblbfgspp-dev")
endif()
add_library(HB::lbfgspp INTERFACE IMPORTED)
target_include_directories(HB::lbfgspp SYSTEM INTERFACE ${HB_LBFGSPP_INCLUDE})

# Boost.Graph's Boykov-Kolmogorov max-flow (header-only) for the polycube labelling's graph cut.
find_path(HB_BOOST_GRAPH_INCLUDE boost/graph/boykov_kolmogorov_max_flow.hpp PATHS /usr/include /usr/local/include)
if(NOT HB_BOOST_GRAPH_INCLUDE)
  hb_missing("Boost.Graph (boost/graph/boykov_kolmogorov_max_flow.hpp)" "libboost-graph-dev")
endif()
add_library(HB::boost_graph INTERFACE IMPORTED)
target_include_directories(HB::boost_graph SYSTEM INTERFACE ${HB_BOOST_GRAPH_INCLUDE})

find_package(OpenMP QUIET COMPONENTS CXX)
if(NOT OpenMP_CXX_FOUND)
  hb_missing("OpenMP for C++" "g++")
endif()

find_path(HB_TETGEN_INCLUDE tetgen.h)
find_library(HB_TETGEN_LIB tet)
if(NOT HB_TETGEN_INCLUDE OR NOT HB_TETGEN_LIB)
  hb_missing("TetGen (tetgen.h, libtet)" "libtet1.5-dev")
endif()
add_library(HB::tetgen UNKNOWN IMPORTED)
set_target_properties(HB::tetgen PROPERTIES IMPORTED_LOCATION ${HB_TETGEN_LIB}
  INTERFACE_INCLUDE_DIRECTORIES ${HB_TETGEN_INCLUDE} INTERFACE_COMPILE_DEFINITIONS TETLIBRARY)

# Gmsh: the public API (gmsh.h) for the CLI and tests, the private headers for the plugin.
find_path(HB_GMSH_API_INCLUDE gmsh.h)
find_library(HB_GMSH_LIB NAMES gmsh libgmsh.so.4.8)
if(NOT HB_GMSH_API_INCLUDE OR NOT HB_GMSH_LIB)
  hb_missing("Gmsh SDK (gmsh.h, libgmsh)" "libgmsh-dev")
endif()
add_library(HB::gmsh UNKNOWN IMPORTED)
set_target_properties(HB::gmsh PROPERTIES IMPORTED_LOCATION ${HB_GMSH_LIB}
  INTERFACE_INCLUDE_DIRECTORIES ${HB_GMSH_API_INCLUDE})
find_program(HB_GMSH_EXE gmsh)
if(HB_BUILD_PLUGIN)
  find_path(HB_GMSH_PRIVATE_INCLUDE GmshConfig.h PATH_SUFFIXES gmsh)
  if(NOT HB_GMSH_PRIVATE_INCLUDE OR NOT EXISTS ${HB_GMSH_PRIVATE_INCLUDE}/Plugin.h)
    hb_missing("Gmsh private headers (gmsh/Plugin.h)" "libgmsh-private-headers-dev")
  endif()
  if(NOT HB_GMSH_EXE)
    hb_missing("the gmsh program" "gmsh")
  endif()
endif()

if(HB_BUILD_TESTS)
  find_package(cmocka QUIET CONFIG)
  find_path(HB_CMOCKA_INCLUDE cmocka.h)
  find_library(HB_CMOCKA_LIB cmocka)
  if(NOT HB_CMOCKA_INCLUDE OR NOT HB_CMOCKA_LIB)
    hb_missing("CMocka" "libcmocka-dev")
  endif()
  add_library(HB::cmocka UNKNOWN IMPORTED)
  set_target_properties(HB::cmocka PROPERTIES IMPORTED_LOCATION ${HB_CMOCKA_LIB}
    INTERFACE_INCLUDE_DIRECTORIES ${HB_CMOCKA_INCLUDE})
endif()

if(HB_BUILD_FORTRAN)
  include(CheckLanguage)
  check_language(Fortran)
  if(NOT CMAKE_Fortran_COMPILER)
    hb_missing("a Fortran compiler" "gfortran")
  endif()
  enable_language(Fortran)
endif()
