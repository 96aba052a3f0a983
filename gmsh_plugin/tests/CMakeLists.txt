# Tests that run the real gmsh (the wrapper, the Python and C++ APIs, the GUI under Xvfb).
# Names start with gmsh_. Each runs in its own directory under the build tree, where its
# outputs (meshes, views, the GUI screenshot) stay as artefacts.
find_program(HB_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)  # the one python3-gmsh serves
find_program(HB_XVFB_RUN xvfb-run)
if(NOT HB_SYSTEM_PYTHON)
  message(WARNING "HexBlocks: /usr/bin/python3 not found, the Gmsh plugin tests are not registered")
  return()
endif()

set(HB_GMSH_WRAPPER ${CMAKE_BINARY_DIR}/bin/hexblocks-gmsh)
set(HB_GMSH_LOADER_FILE $<TARGET_FILE:hexblocks_gmsh_loader>)
set(HB_PLUGIN_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR})
set(_src ${CMAKE_CURRENT_SOURCE_DIR})

# A stand-in for libhexblocks implementing the whole pipeline with synthetic results, so that the
# hex path of the plugin (new volume, views, KeepTets, failure after a successful stage) can be
# tested before the real blocks stage exists. Its own plugin build goes in its own directory.
add_library(hexblocks_fake SHARED fake_hexblocks.cpp)
target_include_directories(hexblocks_fake PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_options(hexblocks_fake PRIVATE ${HB_PLUGIN_WARNINGS})
set_target_properties(hexblocks_fake PROPERTIES CXX_VISIBILITY_PRESET hidden)
set(HB_FAKE_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/fake_plugins)
hb_add_gmsh_plugin(hexblocks_gmsh_plugin_fake hexblocks_fake ${HB_FAKE_PLUGIN_DIR})

# C++ API client: links the loader before libgmsh, so its addPlugin() is the one Gmsh calls.
add_executable(gmsh_cpp_api_client test_cpp_api.cpp)
target_link_libraries(gmsh_cpp_api_client PRIVATE hexblocks_gmsh_loader HB::gmsh)
target_link_options(gmsh_cpp_api_client PRIVATE -Wl,--no-as-needed)
target_compile_options(gmsh_cpp_api_client PRIVATE ${HB_PLUGIN_WARNINGS})

set(_env "HB_GMSH_WRAPPER=${HB_GMSH_WRAPPER}" "HB_GMSH_LOADER=${HB_GMSH_LOADER_FILE}"
         "HB_TEST_SRC=${_src}" "HB_EXAMPLES=${PROJECT_SOURCE_DIR}/examples" "OMP_NUM_THREADS=2")
set(_env_real "GMSHPLUGINSHOME=${HB_GMSH_PLUGIN_DIR}" ${_env})
set(_env_fake "GMSHPLUGINSHOME=${HB_FAKE_PLUGIN_DIR}" ${_env})

function(hb_gmsh_test name)
  cmake_parse_arguments(T "" "" "COMMAND;ENV" ${ARGN})
  set(_dir ${HB_PLUGIN_TEST_DIR}/${name})
  file(MAKE_DIRECTORY ${_dir})
  add_test(NAME ${name} COMMAND ${T_COMMAND} WORKING_DIRECTORY ${_dir})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${T_ENV}" SKIP_RETURN_CODE 77 TIMEOUT 600
                                          LABELS gmsh)
endfunction()

# (1) the wrapper and a .geo script: Stage=2 on a meshed box
hb_gmsh_test(gmsh_geo_script ENV ${_env_real}
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/check_geo.py ${_src}/stage2.geo)
# examples/plugin_*.geo run through the wrapper, each must end without error
foreach(_ex box lshape cylinder)
  hb_gmsh_test(gmsh_example_${_ex} ENV ${_env_real}
    COMMAND ${HB_SYSTEM_PYTHON} ${_src}/check_geo.py ${PROJECT_SOURCE_DIR}/examples/plugin_${_ex}.geo
            --example ${PROJECT_SOURCE_DIR}/examples/${_ex}.geo)
endforeach()
# (1b) the whole pipeline in a .geo script: the saved file holds real hexes
hb_gmsh_test(gmsh_geo_hexes ENV ${_env_real}
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/check_hexes.py ${_src}/hexes.geo)
# (2) the Python and C++ APIs
hb_gmsh_test(gmsh_python_api ENV ${_env_real}
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/test_python_api.py)
hb_gmsh_test(gmsh_cpp_api ENV ${_env_real} COMMAND $<TARGET_FILE:gmsh_cpp_api_client>)
# (3) failures leave the model untouched
hb_gmsh_test(gmsh_failure ENV ${_env_real}
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/test_failure.py)
# (3c) a mesh with a zero-volume sliver: the engine removes it, the plugin warns with the count
hb_gmsh_test(gmsh_sliver_warning ENV ${_env_real}
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/test_slivers.py ${PROJECT_SOURCE_DIR}/cli/tests/data/box_sliver.msh)
# (3b) the same in a .geo run by the stock gmsh, also after the hexahedra were made and projected
hb_gmsh_test(gmsh_revert ENV ${_env_real}
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/test_revert.py)
# (4) the GUI under Xvfb, with a screenshot kept as an artefact (skipped without xvfb-run)
hb_gmsh_test(gmsh_gui_screenshot ENV ${_env_real} "HB_XVFB_RUN=${HB_XVFB_RUN}"
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/test_gui.py)
# (5) the hex path with the stand-in engine
hb_gmsh_test(gmsh_fake_hex ENV ${_env_fake}
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/test_fake_hex.py)
# (6) the loader's routes and the plugin's registration checks
hb_gmsh_test(gmsh_loader ENV ${_env_real}
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/test_loader.py)
# (7) the hex boundary nodes projected onto the exact CAD (the cylinder), and Ctrl-C cancelling
hb_gmsh_test(gmsh_cad_projection ENV ${_env_real}
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/test_cad_projection.py)
hb_gmsh_test(gmsh_sigint_cancel ENV ${_env_real}
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/test_sigint.py)
# (10) a hex mesh a solver can use: batch (.msh, .inp, a second run, a refused model's exit code)
hb_gmsh_test(gmsh_solver_mesh ENV ${_env_real}
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/test_solver_mesh.py)
# (11) the same through the Python API, Mesh.ElementOrder = 2, the logger recipe for the reason
hb_gmsh_test(gmsh_solver_mesh_api ENV ${_env_real}
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/test_solver_mesh_api.py)
# (12) every plugin option set from a .geo (the names read from PluginOptions.cpp)
hb_gmsh_test(gmsh_geo_options ENV ${_env_real} "HB_PLUGIN_OPTIONS=${PROJECT_SOURCE_DIR}/gmsh_plugin/PluginOptions.cpp"
  COMMAND ${HB_SYSTEM_PYTHON} ${_src}/test_geo_options.py)
