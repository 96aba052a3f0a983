# Every bench/bench_*.cpp is one benchmark executable against the engine (not a CTest test:
# run them by hand, in a Release or RelWithDebInfo build).
file(GLOB HB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(_src ${HB_BENCH_SOURCES})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE hexblocks_engine)
  if(TARGET hb_test_support)
    target_link_libraries(${_name} PRIVATE hb_test_support)
  endif()
  target_compile_options(${_name} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
endforeach()
