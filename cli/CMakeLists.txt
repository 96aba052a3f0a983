# The hexblocks command-line tool: a client of the public C ABI (libhexblocks.so) only.
if(HB_BUILD_CLI)
  file(GLOB HB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_executable(hexblocks_cli ${HB_CLI_SOURCES})
  set_target_properties(hexblocks_cli PROPERTIES
    OUTPUT_NAME hexblocks
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
    INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  # TetGen: its header only; libtet is loaded at run time with RTLD_DEEPBIND (see
  # tetgen_mesh.cpp: libgmsh holds clashing copies of TetGen's symbols).
  target_link_libraries(hexblocks_cli PRIVATE hexblocks HB::gmsh ${CMAKE_DL_LIBS})
  target_include_directories(hexblocks_cli PRIVATE $<TARGET_PROPERTY:HB::tetgen,INTERFACE_INCLUDE_DIRECTORIES>)
  get_filename_component(_tetgen_real ${HB_TETGEN_LIB} REALPATH)
  target_compile_definitions(hexblocks_cli PRIVATE TETLIBRARY HB_CLI_TETGEN_LIBRARY="${_tetgen_real}")
  target_compile_options(hexblocks_cli PRIVATE -Wall -Wextra)

  # The bundled example: in the source tree, and installed relative to the executable.
  set(HB_CLI_EXAMPLES_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/hexblocks/examples)
  file(RELATIVE_PATH _examples_from_bin ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
       ${CMAKE_INSTALL_PREFIX}/${HB_CLI_EXAMPLES_INSTALL_DIR})
  target_compile_definitions(hexblocks_cli PRIVATE
    HB_CLI_SOURCE_EXAMPLES="${CMAKE_SOURCE_DIR}/examples"
    HB_CLI_EXAMPLES_FROM_BIN="${_examples_from_bin}")

  install(TARGETS hexblocks_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${CMAKE_SOURCE_DIR}/examples/cylinder.geo DESTINATION ${HB_CLI_EXAMPLES_INSTALL_DIR})

  include(${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_tests.cmake)
endif()
