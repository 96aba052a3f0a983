# libFuzzer targets (clang only), built when -DHB_BUILD_FUZZ=ON:
#
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DHB_BUILD_FUZZ=ON \
#       -DHB_SANITIZE="address;undefined" -DHB_BUILD_PLUGIN=OFF -DHB_BUILD_FORTRAN=OFF -DHB_BUILD_BENCH=OFF
#   cmake --build build-fuzz -j2 --target fuzz_mesh_abi
#   build-fuzz/fuzz/fuzz_mesh_abi -max_total_time=600 NEW_CORPUS_DIR fuzz/corpus/mesh_abi
# (scripts/fuzz.sh does all of this, 10 minutes per target by default.)
#
# HB_SANITIZE (top-level) puts the sanitizers on everything; here -fsanitize=fuzzer goes on the
# fuzz targets only, and the engine gets the coverage instrumentation without libFuzzer's main
# (-fsanitize=fuzzer-no-link) so that libFuzzer is guided by the engine's code, not only the
# harness'. A fuzz target links the C ABI's sources and the engine statically: the same code as
# libhexblocks.so, without the shared object's sanitizer-runtime link questions.
#
# Tests: fuzz_smoke runs fuzz_mesh_abi for 20 s on the seed corpus; fuzz_cli_smoke (when the CLI
# is built) runs fuzz/fuzz_cli_inputs.sh on 40 mutated files. The CLI readers live only in the
# hexblocks executable (cli/CMakeLists.txt builds no library of them), so they are fuzzed
# through the real program by fuzz_cli_inputs.sh rather than by in-process libFuzzer targets.
option(HB_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(NOT HB_BUILD_FUZZ)
  return()
endif()
# Added at most once (tests/fuzz.cmake adds this folder while the top level does not list it).
get_property(_hb_fuzz_added GLOBAL PROPERTY HB_FUZZ_ADDED)
if(_hb_fuzz_added)
  return()
endif()
set_property(GLOBAL PROPERTY HB_FUZZ_ADDED TRUE)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "HB_BUILD_FUZZ=ON needs clang (libFuzzer): configure with CC=clang CXX=clang++; "
                  "no fuzz target is built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

option(HB_FUZZ_INSTRUMENT_ENGINE "Coverage-instrument the engine for libFuzzer" ON)
if(HB_FUZZ_INSTRUMENT_ENGINE)
  set_property(TARGET hexblocks_engine APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()

set(HB_FUZZ_SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(HB_FUZZ_TIME 20 CACHE STRING "Seconds per fuzz target in the fuzz_smoke test")

# ---------------------------------------------------------------- fuzz_mesh_abi
file(GLOB _hb_fuzz_capi CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/capi/*.cpp)
add_executable(fuzz_mesh_abi fuzz_mesh_abi.cpp ${_hb_fuzz_capi})
target_include_directories(fuzz_mesh_abi PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR})
target_compile_definitions(fuzz_mesh_abi PRIVATE HB_BUILDING_LIBRARY)
target_link_libraries(fuzz_mesh_abi PRIVATE hexblocks_engine)
target_compile_options(fuzz_mesh_abi PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_mesh_abi PRIVATE -fsanitize=fuzzer)

set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${_work}/corpus_mesh_abi ${_work}/artifacts)
# New inputs go to the build tree's corpus (first directory); the seeds are only read.
add_test(NAME fuzz_smoke
  COMMAND fuzz_mesh_abi -max_total_time=${HB_FUZZ_TIME} -timeout=30 -rss_limit_mb=3072
          -print_final_stats=1 -artifact_prefix=${_work}/artifacts/
          ${_work}/corpus_mesh_abi ${HB_FUZZ_SEEDS}/mesh_abi)
set_tests_properties(fuzz_smoke PROPERTIES TIMEOUT 300
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")

# ---------------------------------------------------------------- the CLI readers
if(TARGET hexblocks_cli)
  find_program(HB_PYTHON3 python3)
  if(HB_PYTHON3)
    add_test(NAME fuzz_cli_smoke
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_cli_inputs.sh $<TARGET_FILE:hexblocks_cli> 40
              ${_work}/cli)
    set_tests_properties(fuzz_cli_smoke PROPERTIES TIMEOUT 1500
      ENVIRONMENT "HB_FUZZ_SEED=1")
  endif()
endif()
