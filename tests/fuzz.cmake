# Adds the libFuzzer targets when -DHB_BUILD_FUZZ=ON: fuzz/ (fuzz_mesh_abi, the fuzz_smoke
# test; see fuzz/CMakeLists.txt) and tests/fuzz/ (one target per CLI reader family, the
# fuzz_read_* tests; see tests/fuzz/CMakeLists.txt). Here because the top-level CMakeLists.txt
# does not list fuzz/ among its client folders; fuzz/CMakeLists.txt adds itself once only, so
# listing it there as well is safe.
if(HB_BUILD_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/fuzz ${CMAKE_BINARY_DIR}/fuzz_from_tests)
endif()
# fuzz/CMakeLists.txt says (a warning) when the compiler is not clang; then nothing here either.
if(HB_BUILD_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_subdirectory(${CMAKE_CURRENT_LIST_DIR}/fuzz ${CMAKE_BINARY_DIR}/fuzz_readers)
endif()
