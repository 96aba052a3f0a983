# Hand-registered check of the engine's code rules (included by tests/CMakeLists.txt):
#  engine_rules: no getenv, no stderr prints, no function over 120 lines in src/
#  (tests/scripts/check_engine_rules.py says how functions are measured).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME engine_rules
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_engine_rules.py ${PROJECT_SOURCE_DIR}/src)
endif()
