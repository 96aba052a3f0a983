# cli_output_paths: the tool's outputs never overwrite the input, are renamed into place whole,
# leave no file of an earlier run, and `-o dir/` names files inside dir (cli/output_paths.cpp).
#   cmake -DEXE=hexblocks -DGMSH=gmsh -DGEO=examples/box.geo -DWORKDIR=... -P check_output_paths.cmake
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR}/out)
function(run_tool expect_rc)
  execute_process(COMMAND ${EXE} ${ARGN} WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "${expect_rc}")
    message(FATAL_ERROR "hexblocks ${ARGN}: exit ${rc}, expected ${expect_rc}\n${out}\n${err}")
  endif()
  set(last_err "${err}" PARENT_SCOPE)
endfunction()
function(expect_file path)
  if(NOT EXISTS ${WORKDIR}/${path})
    message(FATAL_ERROR "${path} was not written")
  endif()
endfunction()
function(expect_no_file path)
  if(EXISTS ${WORKDIR}/${path})
    message(FATAL_ERROR "${path} should not exist")
  endif()
endfunction()

# A tet mesh in MSH 4.1, the tool's own output format: box41.msh -> box41.msh.
execute_process(COMMAND ${GMSH} -3 ${GEO} -clmax 0.3 -format msh41 -o ${WORKDIR}/box41.msh
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gmsh could not mesh ${GEO}")
endif()
file(MD5 ${WORKDIR}/box41.msh input_md5)

# 1. The default prefix would be the input: renamed, and said.
run_tool(0 box41.msh)
file(MD5 ${WORKDIR}/box41.msh md5)
if(NOT md5 STREQUAL input_md5)
  message(FATAL_ERROR "the input box41.msh was overwritten")
endif()
expect_file(box41_hex.msh)
if(NOT last_err MATCHES "box41.msh is the input: the outputs are box41_hex")
  message(FATAL_ERROR "no notice of the renamed outputs: ${last_err}")
endif()

# 2. A given prefix that is the input: refused (exit 2), the input intact.
run_tool(2 box41.msh -o box41 --quiet)
if(NOT last_err MATCHES "would overwrite the input")
  message(FATAL_ERROR "unexpected message: ${last_err}")
endif()
file(MD5 ${WORKDIR}/box41.msh md5)
if(NOT md5 STREQUAL input_md5)
  message(FATAL_ERROR "-o box41 overwrote the input")
endif()

# 3. Renamed into place: a hard link to the previous result keeps the previous content (a
#    write in place would change both names' content).
file(WRITE ${WORKDIR}/sentinel.txt "previous result\n")
file(REMOVE ${WORKDIR}/box41_hex.msh)
file(CREATE_LINK ${WORKDIR}/sentinel.txt ${WORKDIR}/box41_hex.msh)
run_tool(0 box41.msh --quiet)
file(READ ${WORKDIR}/sentinel.txt sentinel)
if(NOT sentinel STREQUAL "previous result\n")
  message(FATAL_ERROR "box41_hex.msh was written in place, not renamed into place")
endif()
file(READ ${WORKDIR}/box41_hex.msh head LIMIT 12)
if(NOT head MATCHES "^\\$MeshFormat")
  message(FATAL_ERROR "box41_hex.msh is not the new mesh")
endif()

# 4. A run that makes no hex mesh leaves no earlier one behind.
run_tool(0 box41.msh --stage graph --quiet)
expect_no_file(box41_hex.msh)
expect_file(sentinel.txt)

# 5. -o dir/: files named after the input inside dir, no hidden dir/.msh; a missing folder is
#    a usage error.
run_tool(0 box41.msh -o out/ --json --quiet)
expect_file(out/box41.msh)
expect_file(out/box41.json)
expect_no_file(out/.msh)
expect_no_file(out/.json)
run_tool(2 box41.msh -o no_such_dir/ --quiet)
if(NOT last_err MATCHES "the folder no_such_dir does not exist")
  message(FATAL_ERROR "unexpected message: ${last_err}")
endif()

# 6. Nothing staged is left over.
file(GLOB leftovers ${WORKDIR}/.hexblocks-* ${WORKDIR}/out/.hexblocks-*)
if(leftovers)
  message(FATAL_ERROR "staged files left: ${leftovers}")
endif()
