# Plugin(HexBlocks) for the stock Gmsh 4.8.4, its loader and the hexblocks-gmsh wrapper.
#
#   ${CMAKE_BINARY_DIR}/gmsh_plugins/HexBlocks.so          the plugin ($GMSHPLUGINSHOME)
#   ${CMAKE_BINARY_DIR}/lib/libhexblocks_gmsh_loader.so    the loader (never in the plugin dir)
#   ${CMAKE_BINARY_DIR}/bin/hexblocks-gmsh                 gmsh with both set up
if(NOT HB_BUILD_PLUGIN)
  return()
endif()

set(HB_GMSH_PLUGIN_DIR ${CMAKE_BINARY_DIR}/gmsh_plugins)
set(HB_GMSH_LOADER_DIR ${CMAKE_BINARY_DIR}/lib)
set(HB_INSTALL_GMSH_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/hexblocks/gmsh_plugins)

# Gmsh's private headers: tied to this exact Gmsh build (inline layouts, the plugin vtable).
# They are system headers here, so their own warnings stay out of ours.
add_library(hb_gmsh_private INTERFACE)
target_include_directories(hb_gmsh_private SYSTEM INTERFACE ${HB_GMSH_PRIVATE_INCLUDE})
target_link_libraries(hb_gmsh_private INTERFACE HB::gmsh)
target_compile_options(hb_gmsh_private INTERFACE -Wno-deprecated-declarations)

set(HB_PLUGIN_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-sign-conversion)

# ------------------------------------------------------------------ the plugin
# A client of the public C ABI only: links the `hexblocks` target, never the engine. Its sources
# are every .cpp of this folder (not loader/ nor tests/); re-run cmake after adding one.
file(GLOB HB_GMSH_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
function(hb_add_gmsh_plugin target abi_library output_dir)
  add_library(${target} MODULE ${HB_GMSH_PLUGIN_SOURCES})
  target_link_libraries(${target} PRIVATE ${abi_library} hb_gmsh_private)
  target_compile_options(${target} PRIVATE ${HB_PLUGIN_WARNINGS})
  target_link_options(${target} PRIVATE -Wl,--no-undefined)
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME HexBlocks
    LIBRARY_OUTPUT_DIRECTORY ${output_dir}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endfunction()

hb_add_gmsh_plugin(hexblocks_gmsh_plugin hexblocks ${HB_GMSH_PLUGIN_DIR})
set_target_properties(hexblocks_gmsh_plugin PROPERTIES
  INSTALL_RPATH "$ORIGIN/../..")  # lib/hexblocks/gmsh_plugins -> lib (libhexblocks.so.1)

# ------------------------------------------------------------------ the loader
add_library(hexblocks_gmsh_loader SHARED ${CMAKE_CURRENT_SOURCE_DIR}/loader/GmshPluginLoader.cpp)
target_link_libraries(hexblocks_gmsh_loader PRIVATE hb_gmsh_private ${CMAKE_DL_LIBS})
# Keep libgmsh as a dependency: Python's `import gmsh` after loading the loader needs it.
target_link_options(hexblocks_gmsh_loader PRIVATE -Wl,--no-as-needed)
target_compile_options(hexblocks_gmsh_loader PRIVATE ${HB_PLUGIN_WARNINGS})
set_target_properties(hexblocks_gmsh_loader PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${HB_GMSH_LOADER_DIR})

# ------------------------------------------------------------------ the wrapper
set(HB_WRAPPER_GMSH ${HB_GMSH_EXE})
set(HB_WRAPPER_PLUGIN_DIR ${HB_GMSH_PLUGIN_DIR})
set(HB_WRAPPER_LOADER ${HB_GMSH_LOADER_DIR}/libhexblocks_gmsh_loader.so)
configure_file(hexblocks-gmsh.in ${CMAKE_BINARY_DIR}/bin/hexblocks-gmsh @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                   WORLD_READ WORLD_EXECUTE)
file(RELATIVE_PATH _bin_to_lib ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set(HB_WRAPPER_PLUGIN_DIR "$here/${_bin_to_lib}/hexblocks/gmsh_plugins")
set(HB_WRAPPER_LOADER "$here/${_bin_to_lib}/libhexblocks_gmsh_loader.so")
configure_file(hexblocks-gmsh.in ${CMAKE_CURRENT_BINARY_DIR}/install/hexblocks-gmsh @ONLY)

install(TARGETS hexblocks_gmsh_plugin LIBRARY DESTINATION ${HB_INSTALL_GMSH_PLUGIN_DIR})
install(TARGETS hexblocks_gmsh_loader LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/install/hexblocks-gmsh
  DESTINATION ${CMAKE_INSTALL_BINDIR})

# ------------------------------------------------------------------ tests
if(NOT HB_BUILD_TESTS)
  return()
endif()
add_subdirectory(tests)
