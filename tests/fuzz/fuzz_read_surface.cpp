// libFuzzer target: one of the surface formats the CLI reads itself (cli/read_surface.cpp:
// .stl ASCII and binary, .off, .ply ASCII and binary, TetGen's .poly and .smesh), chosen at
// compile time by HB_FUZZ_EXT, through hbcli::read_surface_and_tetrahedralize: the reader,
// clean_and_validate, and TetGen in its child process on what passes the checks (small: about
// 300 tets), then compact_nodes.
#include "fuzz_reader_common.h"

#ifndef HB_FUZZ_EXT
#error "HB_FUZZ_EXT (\".stl\", \".off\", ...) must be defined"
#endif

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
  hbfuzz::init();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const std::string path = hbfuzz::write_input(data, size, HB_FUZZ_EXT);
  hbcli::MeshingOptions mo;
  mo.tets = 300;
  hbfuzz::run([&] { hbcli::read_surface_and_tetrahedralize(path, mo); });
  return 0;
}
