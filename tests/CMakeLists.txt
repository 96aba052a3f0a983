# Every tests/test_*.c is a CMocka suite against the public ABI (libhexblocks.so, C99);
# every tests/test_*.cpp is a CMocka suite against the engine (may use tests/support/, which
# meshes CAD shapes with the Gmsh API). Each file is one CTest test named after it.
enable_testing()

file(GLOB HB_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
if(HB_TEST_SUPPORT_SOURCES)
  add_library(hb_test_support STATIC ${HB_TEST_SUPPORT_SOURCES})
  target_include_directories(hb_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(hb_test_support PUBLIC hexblocks_engine HB::gmsh)
endif()

# Where the shared data (HexMe models) would be; tests skip cleanly when it is absent.
get_filename_component(HB_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)

file(GLOB HB_C_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(_src ${HB_C_TESTS})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE hexblocks HB::cmocka m)
  set_target_properties(${_name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(${_name} PRIVATE -Wall -Wextra -Wpedantic)
  add_test(NAME ${_name} COMMAND ${_name})
  set_tests_properties(${_name} PROPERTIES ENVIRONMENT "HB_SHARED_DIR=${HB_SHARED_DIR}")
endforeach()

file(GLOB HB_CXX_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(_src ${HB_CXX_TESTS})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE hexblocks_engine HB::cmocka)
  if(TARGET hb_test_support)
    target_link_libraries(${_name} PRIVATE hb_test_support)
  endif()
  target_compile_options(${_name} PRIVATE -Wall -Wextra)
  add_test(NAME ${_name} COMMAND ${_name})
  set_tests_properties(${_name} PROPERTIES ENVIRONMENT "HB_SHARED_DIR=${HB_SHARED_DIR};OMP_NUM_THREADS=2")
endforeach()

# test_abi_rejected meshes a CAD shape with the support code but runs it through the public
# ABI, so it also links the shared library (whose engine copy is hidden behind hb_* symbols).
if(TARGET test_abi_rejected)
  target_link_libraries(test_abi_rejected PRIVATE hexblocks)
endif()

# Extra, hand-registered tests (symbols, installed header, ...) live in cmake snippets here.
file(GLOB HB_TEST_SNIPPETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(_snippet ${HB_TEST_SNIPPETS})
  include(${_snippet})
endforeach()
