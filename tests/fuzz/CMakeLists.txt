# libFuzzer targets on the CLI's file readers (added by tests/fuzz.cmake when -DHB_BUILD_FUZZ=ON
# and the compiler is clang). One target per reader family:
#   fuzz_read_gmsh                   .msh/.mesh/.vtk through Gmsh (cli/read_gmsh.cpp, msh2_check.cpp)
#   fuzz_read_stl, _off, _ply        the project's own surface readers (cli/read_surface.cpp)
#   fuzz_read_poly, _smesh           TetGen's PLC formats, read by the project (cli/read_surface.cpp)
# the surface ones followed by clean_and_validate and TetGen (cli/tetgen_mesh.cpp). The readers
# are compiled in from cli/ (the CLI builds no library of them), with libFuzzer's coverage.
#
# Tests fuzz_read_<reader> (label fuzz_reader): a FIXED seed and a bounded number of runs on
# the committed seeds (-seed=1 -runs=N -seed_inputs=...), so every CI run executes the same
# inputs; no corpus directory is written. Longer, time-bounded runs that keep their corpus:
# scripts/fuzz.sh. Seeds: tests/fuzz/corpus/<reader>/ (tests/fuzz/make_seeds.sh).
set(_cli ${PROJECT_SOURCE_DIR}/cli)
set(_fuzz_flags -fsanitize=fuzzer-no-link)

# Gmsh's family.
add_library(hb_fuzz_gmsh_reader STATIC ${_cli}/read_gmsh.cpp ${_cli}/msh2_check.cpp
  ${_cli}/classification.cpp ${_cli}/input_mesh.cpp ${_cli}/isolated.cpp
  ${_cli}/gmsh_attempts.cpp ${_cli}/gmsh_sizes.cpp ${_cli}/msh_self_check.cpp)
target_include_directories(hb_fuzz_gmsh_reader PUBLIC ${_cli})
target_compile_options(hb_fuzz_gmsh_reader PRIVATE ${_fuzz_flags} -Wall -Wextra)
target_link_libraries(hb_fuzz_gmsh_reader PUBLIC HB::gmsh)

# The surface readers and TetGen. No libgmsh in these programs, so libtet is dlopen'ed without
# RTLD_DEEPBIND (which the sanitizer runtime refuses); see cli/tetgen_mesh.cpp.
get_filename_component(_tetgen_real ${HB_TETGEN_LIB} REALPATH)
add_library(hb_fuzz_surface_reader STATIC ${_cli}/read_surface.cpp ${_cli}/tetgen_mesh.cpp
  ${_cli}/surface_shells.cpp ${_cli}/input_mesh.cpp ${_cli}/isolated.cpp)
target_include_directories(hb_fuzz_surface_reader PUBLIC ${_cli}
  PRIVATE $<TARGET_PROPERTY:HB::tetgen,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(hb_fuzz_surface_reader PRIVATE TETLIBRARY HB_CLI_TETGEN_NO_DEEPBIND
  HB_CLI_TETGEN_LIBRARY="${_tetgen_real}")
target_compile_options(hb_fuzz_surface_reader PRIVATE ${_fuzz_flags} -Wall -Wextra)
target_link_libraries(hb_fuzz_surface_reader PUBLIC ${CMAKE_DL_LIBS})

# Runs per CI test: each takes at most ~20 s on 2 cores under ASan+UBSan (measured numbers in
# docs/reliability.md).
set(HB_FUZZ_READER_RUNS_gmsh 600 CACHE STRING "libFuzzer -runs for fuzz_read_gmsh in its test")
set(HB_FUZZ_READER_RUNS_surface 3000 CACHE STRING "libFuzzer -runs for each surface reader's test")

# Without address-space randomisation (setarch -R) where it exists: libFuzzer's comparison
# tables record operand values, pointers among them, so with ASLR the same seed would still
# mutate a little differently from run to run.
find_program(HB_SETARCH setarch)
set(_hb_no_aslr "")
if(HB_SETARCH)
  set(_hb_no_aslr ${HB_SETARCH} ${CMAKE_HOST_SYSTEM_PROCESSOR} -R)
endif()
set(_seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${_work})
# hb_reader_fuzzer(<reader> <library> <runs> [compile definitions])
function(hb_reader_fuzzer reader lib runs)
  set(_target fuzz_read_${reader})
  if(reader STREQUAL "gmsh")
    add_executable(${_target} fuzz_read_gmsh.cpp)
  else()
    add_executable(${_target} fuzz_read_surface.cpp)
    target_compile_definitions(${_target} PRIVATE HB_FUZZ_EXT=".${reader}")
  endif()
  target_link_libraries(${_target} PRIVATE ${lib})
  target_compile_options(${_target} PRIVATE -fsanitize=fuzzer -Wall -Wextra)
  target_link_options(${_target} PRIVATE -fsanitize=fuzzer)
  file(GLOB _files ${_seeds}/${reader}/*)
  list(SORT _files)
  string(REPLACE ";" "," _list "${_files}")
  file(WRITE ${_work}/${reader}.seeds "${_list}")
  file(MAKE_DIRECTORY ${_work}/artifacts_${reader})
  add_test(NAME ${_target}
    COMMAND ${_hb_no_aslr} $<TARGET_FILE:${_target}> -seed=1 -runs=${runs} -timeout=60 -rss_limit_mb=3072 -print_final_stats=1
            -artifact_prefix=${_work}/artifacts_${reader}/ -seed_inputs=@${_work}/${reader}.seeds)
  set_tests_properties(${_target} PROPERTIES TIMEOUT 300 LABELS fuzz_reader
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endfunction()

hb_reader_fuzzer(gmsh hb_fuzz_gmsh_reader ${HB_FUZZ_READER_RUNS_gmsh})
foreach(_r stl off ply poly smesh)
  hb_reader_fuzzer(${_r} hb_fuzz_surface_reader ${HB_FUZZ_READER_RUNS_surface})
endforeach()
add_custom_target(fuzz_readers DEPENDS fuzz_read_gmsh fuzz_read_stl fuzz_read_off fuzz_read_ply
                                       fuzz_read_poly fuzz_read_smesh)
