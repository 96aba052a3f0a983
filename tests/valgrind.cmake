# valgrind_c_example: tests/valgrind_example.c (a C client of the ABI: pipeline, misuse,
# cancelling, teardown) under valgrind memcheck. Fails on any memory error or definite leak.
# Not in sanitizer builds (valgrind cannot run ASan/TSan binaries).
if(NOT HB_SANITIZE)
  find_program(HB_VALGRIND valgrind)
  if(HB_VALGRIND)
    add_executable(valgrind_example ${CMAKE_CURRENT_SOURCE_DIR}/valgrind_example.c)
    target_link_libraries(valgrind_example PRIVATE hexblocks)
    set_target_properties(valgrind_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_compile_options(valgrind_example PRIVATE -Wall -Wextra -Wpedantic)
    add_test(NAME valgrind_c_example
      COMMAND ${HB_VALGRIND} --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite
              --show-leak-kinds=definite --track-origins=yes --quiet $<TARGET_FILE:valgrind_example>)
    set_tests_properties(valgrind_c_example PROPERTIES TIMEOUT 900)
  endif()
endif()
