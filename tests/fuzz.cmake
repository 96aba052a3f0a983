# Adds fuzz/ (libFuzzer targets and the fuzz_smoke test) when -DHB_BUILD_FUZZ=ON; see
# fuzz/CMakeLists.txt. Here because the top-level CMakeLists.txt does not list fuzz/ among its
# client folders; fuzz/CMakeLists.txt adds itself once only, so listing it there as well is safe.
if(HB_BUILD_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/fuzz ${CMAKE_BINARY_DIR}/fuzz_from_tests)
endif()
