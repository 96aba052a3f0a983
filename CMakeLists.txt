cmake_minimum_required(VERSION 3.18)
project(HexBlocks VERSION 0.1.0 LANGUAGES C CXX)

# ---------------------------------------------------------------- options
option(HB_BUILD_TESTS   "Build the CMocka test suites"               ON)
option(HB_BUILD_FORTRAN "Build the Fortran 2003 module and its test" ON)
option(HB_BUILD_PLUGIN  "Build the Gmsh plugin and its loader"       ON)
option(HB_BUILD_CLI     "Build the hexblocks command-line tool"      ON)
option(HB_BUILD_BENCH   "Build the benchmarks"                       ON)
set(HB_SANITIZE "" CACHE STRING "Sanitizers: empty, 'address;undefined' or 'thread'")
set(HB_ABI_VERSION 1)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HexBlocksDependencies)   # finds every Debian package, names the missing one

if(HB_SANITIZE)
  string(REPLACE ";" "," _san "${HB_SANITIZE}")
  add_compile_options(-fsanitize=${_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_san})
endif()

set(HB_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# ------------------------------------------------------------ the engine
# One folder per pipeline stage under src/; every .cpp there is part of the engine.
file(GLOB_RECURSE HB_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hexblocks_engine STATIC ${HB_ENGINE_SOURCES})
target_include_directories(hexblocks_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hexblocks_engine PUBLIC Eigen3::Eigen HB::lbfgspp HB::boost_graph OpenMP::OpenMP_CXX)
target_compile_options(hexblocks_engine PRIVATE ${HB_WARNINGS})
set_target_properties(hexblocks_engine PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# --------------------------------------------------------- the C ABI (.so)
file(GLOB HB_CAPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capi/*.cpp)
add_library(hexblocks SHARED ${HB_CAPI_SOURCES})
target_include_directories(hexblocks PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(hexblocks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexblocks PRIVATE hexblocks_engine)
target_compile_definitions(hexblocks PRIVATE HB_BUILDING_LIBRARY)
target_compile_options(hexblocks PRIVATE ${HB_WARNINGS})
# Only hb_* leaves the library: hidden by default, and a version script for what static
# dependencies (libstdc++ inlines, OpenMP) might otherwise leak.
set_target_properties(hexblocks PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION} SOVERSION ${HB_ABI_VERSION})
target_link_options(hexblocks PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/capi/hexblocks.map -Wl,--no-undefined)
set_property(TARGET hexblocks APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capi/hexblocks.map)

# The build keeps its debug information (RelWithDebInfo); what is installed is stripped, as
# `cmake --install --strip` would (libhexblocks.so is about 105 MB with it). This rule comes
# first, so that it applies to every install rule after it, in this directory and below.
option(HB_INSTALL_STRIP "strip the installed libraries and programs" ON)
if(HB_INSTALL_STRIP)
  install(CODE "set(CMAKE_INSTALL_DO_STRIP TRUE)")
endif()

install(TARGETS hexblocks EXPORT hexblocksTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/hexblocks DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

enable_testing()
# ---------------------------------------------------------------- clients
foreach(_dir fortran gmsh_plugin cli tests bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/HexBlocksInstall.cmake)
  include(HexBlocksInstall)
endif()
