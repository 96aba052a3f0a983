# CTest registration of the hexblocks tool's tests (names cli_*). Each runs the tool through
# check_run.cmake in its own directory under the build tree.
set(_cli_check ${CMAKE_CURRENT_LIST_DIR}/check_run.cmake)
set(_cli_data ${CMAKE_CURRENT_LIST_DIR}/data)
set(_cli_work ${CMAKE_BINARY_DIR}/cli_tests)

# hb_cli_test(NAME ARGS <a@@b> RC <0@@3> [more -D settings])
function(hb_cli_test name)
  cmake_parse_arguments(T "" "ARGS;RC" "DEFS" ${ARGN})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND}
    -DEXE=$<TARGET_FILE:hexblocks_cli> "-DARGS=${T_ARGS}" "-DEXPECT_RC=${T_RC}"
    -DWORKDIR=${_cli_work}/${name} ${T_DEFS} -P ${_cli_check})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" TIMEOUT 900)
endfunction()

hb_cli_test(cli_help ARGS "--help" RC 0
  DEFS "-DSTDOUT_MATCH=--stage.*default.*--init.*--feature-angle.*--iterations.*--tolerance.*--hex-size.*--intervals-per-turn.*default 48.*--block-method.*default auto.*--threads.*--size.*--tets.*--output.*--vtk.*--json.*--png.*--quiet.*--verbose")
hb_cli_test(cli_bad_option ARGS "--no-such-option" RC 2
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=unknown option --no-such-option")
hb_cli_test(cli_bad_value ARGS "--stage@@nowhere" RC 2 DEFS "-DSTDERR_LINES=1")
# The curvature bound reaches the engine, which checks its range before any meshing.
hb_cli_test(cli_intervals_per_turn_range ARGS "${_cli_data}/cube.stl@@--intervals-per-turn@@1001@@--quiet" RC 2
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=--intervals-per-turn 1001: .*'intervals_per_turn' = 1001 is outside \\[0, 1000\\]")
hb_cli_test(cli_block_method_name ARGS "${_cli_data}/cube.stl@@--block-method@@nowhere@@--quiet" RC 2
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=--block-method: 'nowhere' is not one of auto, sweep, ring")
# A forced method that does not fit stops the blocks stage with its reason (NotImplemented).
hb_cli_test(cli_block_method_refused ARGS "${_cli_data}/cube.stl@@--block-method@@ring@@--stage@@blocks@@--verbose@@-o@@cube" RC 3
  DEFS "-DSTDERR_MATCH=block method 'ring' \\(forced by block_method\\) does not fit: not a closed ring")
# A forced method that cannot keep its blocks inside each of two volumes: the advice is to drop
# the forced method, not to change the tets.
hb_cli_test(cli_block_method_two_volumes ARGS "${_cli_data}/two_boxes.geo@@--block-method@@polycube@@--quiet@@-o@@twoforced"
  RC 3 DEFS "-DSTDERR_MATCH=the forced --block-method does not fit it: try --block-method auto")
hb_cli_test(cli_no_argument ARGS "--quiet" RC 0
  DEFS "-DEXPECT_FILES=cylinder.json@@cylinder_field.vtk"
       "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_json.py" "-DPY_ARGS=cylinder.json")
hb_cli_test(cli_no_argument_says ARGS "" RC 0 DEFS "-DSTDOUT_MATCH=bundled example.*wrote +cylinder")
hb_cli_test(cli_missing_file ARGS "${_cli_data}/does_not_exist.msh" RC 1
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=cannot open")
hb_cli_test(cli_corrupt_msh ARGS "${_cli_data}/corrupt.msh" RC 1 DEFS "-DSTDERR_LINES=1")
hb_cli_test(cli_msh2_undefined_node ARGS "${_cli_data}/bad_node_v2.msh" RC 1 DEFS "-DSTDERR_LINES=1")
hb_cli_test(cli_truncated_stl ARGS "${_cli_data}/truncated.stl" RC 1
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=truncated")
hb_cli_test(cli_truncated_binary_stl ARGS "${_cli_data}/truncated_binary.stl" RC 1
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=truncated")
hb_cli_test(cli_empty_off ARGS "${_cli_data}/empty.off" RC 1 DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=empty")
hb_cli_test(cli_open_surface_off ARGS "${_cli_data}/open_box.off" RC 1
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=not a closed manifold")
hb_cli_test(cli_stl_cube_field ARGS "${_cli_data}/cube.stl@@--stage@@field@@--json@@--vtk@@--quiet@@-o@@cube" RC "0@@3"
  DEFS "-DRC_3_STDERR=no hex mesh: the (mesh|field) stage cannot handle this model yet" "-DEXPECT_FILES=cube.json"
       "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_json.py" "-DPY_ARGS=cube.json@@field")
# TetGen's own formats, features from the dihedral angle, through to hexes.
foreach(_fmt poly smesh)
  hb_cli_test(cli_${_fmt}_cube_hexes ARGS "${_cli_data}/cube.${_fmt}@@--json@@--quiet@@--threads@@1@@-o@@cube_${_fmt}" RC 0
    DEFS "-DEXPECT_FILES=cube_${_fmt}.json@@cube_${_fmt}.msh" "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_json.py"
         "-DPY_ARGS=cube_${_fmt}.json@@hexes@@ball")
  # TetGen is loaded with RTLD_DEEPBIND, which AddressSanitizer refuses: not in the ASan run.
  set_tests_properties(cli_${_fmt}_cube_hexes PROPERTIES LABELS no_asan)
endforeach()
# A CAD file whose own sizes give 10 tets is meshed at the part's default sizes instead, says so,
# and meshes.
hb_cli_test(cli_coarse_cad_remeshed ARGS "${_cli_data}/coarse_prism.geo@@--json@@--quiet@@-o@@coarse" RC 0
  DEFS "-DEXPECT_FILES=coarse.json@@coarse.msh" "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_json.py"
       "-DPY_ARGS=coarse.json@@remeshed@@hexes@@ball")
# A .geo whose own sizes give far too many tets: no 3D mesh is made at those sizes, and the
# warning says too many (it said "too few" from the count of the 3D mesh never made).
hb_cli_test(cli_fine_cad_remeshed ARGS "${_cli_data}/box_fine_own_sizes.geo@@--stage@@field@@-o@@fine" RC "0@@3"
  DEFS "-DSTDERR_MATCH=own mesh sizes give about [0-9]+ tets, more than the default's range")
# Gmsh fails on this tube with the first algorithms (a PLC error): the third attempt meshes it
# and the summary says so.
hb_cli_test(cli_gmsh_retry ARGS "${_cli_data}/thin_tube.geo@@--size@@1@@--stage@@field@@--iterations@@1" RC "0@@3"
  DEFS "-DSTDOUT_MATCH=meshing +uniform size 1: [0-9]+ tets .Delaunay 2D, Delaunay 3D, attempt 3; the first failed: PLC Error: +A segment and a facet intersect at point.\nmesh +ok")
# When every attempt fails, the error is Gmsh's own message (one line, exit status 1).
hb_cli_test(cli_gmsh_all_attempts_fail ARGS "${_cli_data}/thinner_tube.geo@@--size@@0.5@@--quiet" RC 1
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=Gmsh could not tet-mesh it: PLC Error: +A segment and a facet intersect at point .nor with the other 25 choices of Gmsh's algorithms and sizes tried; the last said: HXT 3D mesh failed.")
# A size whose tets this machine cannot hold is refused before Gmsh meshes, with the limit.
hb_cli_test(cli_size_beyond_memory ARGS "${_cli_data}/cylinder.geo@@--size@@1e-4@@--quiet" RC 1
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=--size 0.0001 would give about 1.07e.13 tets, more than this machine's .* GB of memory holds")
# A Gmsh mesh with a zero-volume sliver on a face: removed with a warning, then hexes.
hb_cli_test(cli_sliver_hexes ARGS "${_cli_data}/box_sliver.msh@@--json@@-o@@sliver" RC 0
  DEFS "-DSTDERR_MATCH=warning: 1 zero-volume tets between boundary faces .flat slivers from the mesher. were removed"
       "-DEXPECT_FILES=sliver.json@@sliver.msh" "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_json.py"
       "-DPY_ARGS=sliver.json@@hexes@@ball")
# The hexes' boundary nodes on the CAD (Gmsh's closest points) and their volume the CAD's, at
# the default size.
find_program(HB_CLI_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)  # python3-gmsh's
if(HB_CLI_SYSTEM_PYTHON)
  foreach(_shape cylinder torus sphere)
    hb_cli_test(cli_cad_fit_${_shape} ARGS "${_cli_data}/${_shape}.geo@@--json@@--threads@@2@@-o@@${_shape}" RC 0
      DEFS "-DSTDOUT_MATCH=volume error [0-9.e-]+ against the CAD" "-DEXPECT_FILES=${_shape}.json@@${_shape}.msh"
           "-DPY_EXE=${HB_CLI_SYSTEM_PYTHON}" "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_cad_fit.py"
           "-DPY_ARGS=${_cli_data}/${_shape}.geo@@${_shape}.json@@${_shape}.msh")
  endforeach()
  # A box with a cubic cavity (volume 0.875) stays hollow: from the nesting of the STL's shells,
  # from the hole list of the .poly. Not in the ASan run (TetGen: RTLD_DEEPBIND).
  foreach(_fmt stl poly)
    hb_cli_test(cli_cavity_${_fmt} ARGS "${_cli_data}/box_cavity.${_fmt}@@--json@@--threads@@2@@-o@@cavity" RC 0
      DEFS "-DSTDOUT_MATCH=1 cavity left empty" "-DEXPECT_FILES=cavity.json@@cavity.msh"
           "-DPY_EXE=${HB_CLI_SYSTEM_PYTHON}" "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_cavity.py"
           "-DPY_ARGS=cavity.json@@cavity.msh@@0.875@@2")
    set_tests_properties(cli_cavity_${_fmt} PROPERTIES LABELS no_asan)
  endforeach()
endif()
# Inputs found by the reader fuzz targets (tests/fuzz/, docs/reliability.md): each must end in
# one line and exit status 1, never a crash.
hb_cli_test(cli_fuzz_poly_index_overflow ARGS "${_cli_data}/fuzz_poly_index_overflow.poly" RC 1
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=first node index must be 0 or 1")
hb_cli_test(cli_fuzz_ply_vertex_without_xyz ARGS "${_cli_data}/fuzz_ply_vertex_without_xyz.ply" RC 1
  DEFS "-DSTDERR_LINES=1")
hb_cli_test(cli_fuzz_ply_face_index_huge ARGS "${_cli_data}/fuzz_ply_face_index_huge.ply" RC 1
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=PLY face refers to vertex 3e.119 out of range")
hb_cli_test(cli_fuzz_msh41_bad_alloc ARGS "${_cli_data}/fuzz_msh41_bad_alloc.msh" RC 1
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=file type 4; only 0 .ASCII. and 1 .binary. exist")
hb_cli_test(cli_fuzz_msh2_binary_huge_alloc ARGS "${_cli_data}/fuzz_msh2_binary_huge_alloc.msh" RC 1
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=cannot read")
# TetGen 1.5 segfaults on these (self-intersecting after the mutation); it runs in a child
# process (cli/isolated.h), so the tool reports it. Not in the ASan run: TetGen cannot be
# loaded there (RTLD_DEEPBIND).
foreach(_i 1 2)
  hb_cli_test(cli_fuzz_tetgen_crash_${_i} ARGS "${_cli_data}/fuzz_tetgen_crash_${_i}.ply" RC 1
    DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=TetGen could not tetrahedralize the surface .does it intersect itself..: TetGen crashed on it")
  set_tests_properties(cli_fuzz_tetgen_crash_${_i} PROPERTIES LABELS no_asan)
endforeach()
# The block structure file: the L is 3 blocks, 16 block faces (3 squares on top and below,
# 10 sides), 2 of them inner.
hb_cli_test(cli_lshape_blocks_vtk ARGS "${CMAKE_SOURCE_DIR}/examples/lshape.geo@@--vtk@@--quiet@@-o@@lshape" RC 0
  DEFS "-DEXPECT_FILES=lshape_blocks.vtk@@lshape_hex.vtk" "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_blocks_vtk.py"
       "-DPY_ARGS=lshape_blocks.vtk@@3@@16@@2")
# A refused block structure (the sweep forced: its hexes invert; in auto mode the tet split
# meshes the bend) is written for inspection, and said so.
hb_cli_test(cli_rejected_blocks_vtk ARGS "${_cli_data}/quarter_bend_coarse.geo@@--size@@0.25@@--block-method@@sweep@@--quiet@@-o@@bend" RC 1
  DEFS "-DEXPECT_FILES=bend_rejected.vtk" "-DSTDERR_LINES=2"
       "-DSTDERR_MATCH=stage blocks failed: .*inverted hexes.*the rejected block structure .4 blocks. is in bend_rejected.vtk")
hb_cli_test(cli_geo_box_json ARGS "${CMAKE_SOURCE_DIR}/examples/box.geo@@--json@@--quiet@@--stage@@field" RC "0@@3"
  DEFS "-DEXPECT_FILES=box.json" "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_json.py" "-DPY_ARGS=box.json")

# The writers alone, read back by Gmsh and by python3's json.
add_executable(cli_writers_check ${CMAKE_CURRENT_LIST_DIR}/writers_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../write_msh.cpp ${CMAKE_CURRENT_LIST_DIR}/../write_vtk.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../hex_quality.cpp ${CMAKE_CURRENT_LIST_DIR}/../json_writer.cpp)
target_include_directories(cli_writers_check PRIVATE ${CMAKE_CURRENT_LIST_DIR}/..)
target_link_libraries(cli_writers_check PRIVATE HB::gmsh)
target_compile_options(cli_writers_check PRIVATE -Wall -Wextra)
file(MAKE_DIRECTORY ${_cli_work})
add_test(NAME cli_writers COMMAND cli_writers_check ${_cli_work})
add_test(NAME cli_writers_json COMMAND python3 -c
  "import json,sys; d=json.load(open(sys.argv[1])); assert d['nan'] is None and d['empty']==[]; print(d)"
  ${_cli_work}/writers_check.json)
set_tests_properties(cli_writers_json PROPERTIES DEPENDS cli_writers)

# The picture, where xvfb-run and gmsh exist.
find_program(HB_XVFB_RUN xvfb-run)
if(HB_XVFB_RUN AND HB_GMSH_EXE)
  hb_cli_test(cli_png ARGS "${CMAKE_SOURCE_DIR}/examples/box.geo@@--stage@@field@@--vtk@@--png@@--quiet" RC "0@@3"
    DEFS "-DEXPECT_FILES=box.png@@box_field.vtk")
  # A tall model, framed whole in the oblique view.
  hb_cli_test(cli_png_tall_framed ARGS "${_cli_data}/tall_column.geo@@--png@@--quiet@@-o@@tall" RC 0
    DEFS "-DEXPECT_FILES=tall.png@@tall.msh" "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_png_framed.py"
         "-DPY_ARGS=tall.png")
endif()
# A picture asked for and not made is an error a script sees (exit 1), the mesh still written:
# without xvfb-run on the PATH there is no renderer.
hb_cli_test(cli_png_unmade ARGS "${CMAKE_SOURCE_DIR}/examples/box.geo@@--png@@--quiet@@-o@@nopng" RC 1
  DEFS "-DEXPECT_FILES=nopng.msh" "-DSTDERR_MATCH=error: --png: no picture: xvfb-run is not installed")
set_tests_properties(cli_png_unmade PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2;PATH=/nonexistent")
# The .msh a solver can use: -o NAME.msh names the file, the hexes in the input's volume and the
# boundary quads on each of its 6 surfaces, each with a physical group.
hb_cli_test(cli_msh_surfaces ARGS "${CMAKE_SOURCE_DIR}/examples/box.geo@@--quiet@@-o@@box_out.msh" RC 0
  DEFS "-DEXPECT_FILES=box_out.msh" "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_msh_surfaces.py"
       "-DPY_ARGS=box_out.msh@@6@@1")
# The input's physical groups are the .msh's: "solid" on the volume, "bottom" on one surface,
# "walls" on the other seven, instead of one group per entity.
hb_cli_test(cli_msh_input_groups ARGS "${_cli_data}/part_groups.geo@@--quiet@@-o@@grouped" RC 0
  DEFS "-DEXPECT_FILES=grouped.msh" "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_msh_groups.py"
       "-DPY_ARGS=grouped.msh@@solid=3:1@@bottom=2:1@@walls=2:7")
# A model of two volumes: one conforming hex mesh, the hexes of each volume in its own entity
# and group, the quads of the shared face between the two volumes' hexes, no node duplicated.
hb_cli_test(cli_two_volumes ARGS "${_cli_data}/two_boxes.geo@@--quiet@@-o@@two.msh" RC 0
  DEFS "-DEXPECT_FILES=two.msh" "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_msh_volumes.py"
       "-DPY_ARGS=two.msh@@1,2@@1")
# A ball inside a box: the interface is a sphere, its nodes go onto the CAD with the boundary's,
# and the ball's hexes fill its volume within 2% (measured 0.11198 of 0.113097).
hb_cli_test(cli_ball_in_box ARGS "${_cli_data}/ball_in_box.geo@@--quiet@@-o@@ball" RC 0
  DEFS "-DEXPECT_FILES=ball.msh" "-DPY_CHECK=${CMAKE_CURRENT_LIST_DIR}/check_msh_volumes.py"
       "-DPY_ARGS=ball.msh@@2,3@@1@@2:0.113097")

# Output safety and the Gmsh child (issue 21): scripts of their own, several runs each.
if(HB_GMSH_EXE)
  add_test(NAME cli_output_paths COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:hexblocks_cli> -DGMSH=${HB_GMSH_EXE}
    -DGEO=${CMAKE_SOURCE_DIR}/examples/box.geo -DWORKDIR=${_cli_work}/cli_output_paths
    -P ${CMAKE_CURRENT_LIST_DIR}/check_output_paths.cmake)
  set_tests_properties(cli_output_paths PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" TIMEOUT 300)
endif()
add_test(NAME cli_gmsh_child_dies_with_parent COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_child_dies.sh
  $<TARGET_FILE:hexblocks_cli> ${CMAKE_SOURCE_DIR}/examples/box.geo ${_cli_work}/cli_gmsh_child_dies_with_parent)
set_tests_properties(cli_gmsh_child_dies_with_parent PROPERTIES TIMEOUT 120)
# Every HexMe CAD file reaches the engine at the default size (the field stage runs); skipped
# (77) without ../shared.
get_filename_component(_cli_hexme ${CMAKE_SOURCE_DIR}/../shared/data/hexme ABSOLUTE)
add_test(NAME cli_hexme_reach_engine COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_hexme_reach_engine.sh
  $<TARGET_FILE:hexblocks_cli> ${_cli_hexme} ${_cli_work}/cli_hexme_reach_engine)
set_tests_properties(cli_hexme_reach_engine PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS no_asan)
# SIGTERM and SIGINT while a large output is written: no staged file left, the old one whole.
add_test(NAME cli_signal_mid_write COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_signal_mid_write.sh
  $<TARGET_FILE:hexblocks_cli> ${_cli_work}/cli_signal_mid_write)
set_tests_properties(cli_signal_mid_write PROPERTIES TIMEOUT 300 LABELS no_asan)
# A .geo is a program: the tool says so before Gmsh runs it.
hb_cli_test(cli_geo_is_trusted_code ARGS "${CMAKE_SOURCE_DIR}/examples/box.geo@@--stage@@field@@-o@@trusted" RC "0@@3"
  DEFS "-DSTDERR_MATCH=box.geo is a Gmsh script: it runs as a program with your rights")
# The same under an upper-case extension (Gmsh runs x.GEO as a script too).
hb_cli_test(cli_geo_upper_case_is_trusted_code
  ARGS "${_cli_data}/box_upper_case.GEO@@--stage@@field@@-o@@trusted_upper" RC "0@@3"
  DEFS "-DSTDERR_MATCH=box_upper_case.GEO is a Gmsh script: it runs as a program with your rights")
# Work estimated before it starts (cli/work_limits.h), and the hex grid that used to overflow.
hb_cli_test(cli_tets_over_limit ARGS "${_cli_data}/cube.stl@@--tets@@9223372036854775807@@--quiet" RC 2
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=--tets asks for about 9.22e\\+18 tetrahedra.*--no-work-limit")
hb_cli_test(cli_size_over_limit ARGS "${CMAKE_SOURCE_DIR}/examples/box.geo@@--size@@1e-4@@--quiet" RC 1
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=--size 0.0001 would give about .* tets, more than this machine.s .* memory holds.*--no-work-limit")
hb_cli_test(cli_hex_size_over_limit ARGS "${_cli_data}/cube.stl@@--hex-size@@0.001@@--quiet" RC 2
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=--hex-size asks for about 1e\\+09 hexahedra.*--no-work-limit")
# Below the work limit's check too: the count (1e+960) overflows a double, and said "about inf".
hb_cli_test(cli_hex_size_subnormal_estimate ARGS "${_cli_data}/cube.stl@@--hex-size@@1e-320@@--quiet" RC 2
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=--hex-size asks for about [0-9.]+e\\+9[0-9][0-9] hexahedra; this machine")
hb_cli_test(cli_hex_size_subnormal ARGS "${_cli_data}/cube.stl@@--hex-size@@1e-320@@--no-work-limit@@--quiet" RC 1
  DEFS "-DSTDERR_LINES=1" "-DSTDERR_MATCH=out of memory: the hex grid's nodes would need .* the hex size is too small")
# .msh files that contradict themselves (a node id twice, an $Elements count short): refused
# with the line (cli/msh_self_check.cpp).
if(HB_GMSH_EXE)
  add_test(NAME cli_msh_self_check COMMAND python3 ${CMAKE_CURRENT_LIST_DIR}/check_msh_self.py
    $<TARGET_FILE:hexblocks_cli> ${HB_GMSH_EXE} ${CMAKE_SOURCE_DIR}/examples/box.geo ${_cli_work}/cli_msh_self_check)
  set_tests_properties(cli_msh_self_check PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" TIMEOUT 300)
endif()
# Progress while Gmsh meshes: a line counting the seconds on a terminal (script(1) gives one).
find_program(HB_SCRIPT_EXE script)
if(HB_SCRIPT_EXE)
  add_test(NAME cli_gmsh_heartbeat COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_heartbeat.sh
    $<TARGET_FILE:hexblocks_cli> ${CMAKE_SOURCE_DIR}/examples/box.geo ${_cli_work}/cli_gmsh_heartbeat)
  set_tests_properties(cli_gmsh_heartbeat PROPERTIES TIMEOUT 60)
endif()

# These read an STL through TetGen, loaded with RTLD_DEEPBIND, which AddressSanitizer refuses:
# not in the ASan run (they run in build/).
set_tests_properties(cli_block_method_refused cli_hex_size_over_limit cli_hex_size_subnormal
  cli_hex_size_subnormal_estimate PROPERTIES LABELS no_asan)
