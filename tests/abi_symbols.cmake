# Hand-registered ABI checks on the built libhexblocks.so (included by tests/CMakeLists.txt).
#  abi_symbols:  only hb_* symbols are exported, and exactly the functions of the header;
#  abi_soname:   the soname is libhexblocks.so.<HB_ABI_VERSION> (libhexblocks.so.1);
#  abi_fortran_bindings: the Fortran module binds every function and enum value of the header.
find_program(HB_NM NAMES nm)
find_program(HB_READELF NAMES readelf)
set(_hb_header ${PROJECT_SOURCE_DIR}/include/hexblocks/hexblocks.h)
if(HB_NM)
  add_test(NAME abi_symbols
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_symbols.sh $<TARGET_FILE:hexblocks> ${_hb_header})
  set_tests_properties(abi_symbols PROPERTIES ENVIRONMENT "NM=${HB_NM}")
endif()
if(HB_READELF)
  add_test(NAME abi_soname
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_soname.sh $<TARGET_FILE:hexblocks> ${_hb_header})
  set_tests_properties(abi_soname PROPERTIES ENVIRONMENT "READELF=${HB_READELF}")
endif()
if(HB_BUILD_FORTRAN)
  add_test(NAME abi_fortran_bindings
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_fortran_bindings.sh ${_hb_header}
            ${PROJECT_SOURCE_DIR}/fortran/hexblocks.f90)
endif()
