// libFuzzer target: the tet-mesh formats the CLI reads through Gmsh (.msh 2 and 4, ASCII or
// binary; .mesh; .vtk), by hbcli::read_with_gmsh: the MSH 2 guard (msh2_check.cpp), Gmsh in its
// child process (isolated.h), then the checks and the assembly of the mesh and its
// classification (compact_nodes, reconcile_classification) in this process.
// The extension comes from the content, so that mutants of every seed reach their reader.
// A Gmsh crash is an InputError here ("Gmsh crashed on it"): the CLI rejects such a file. With
// HB_CLI_IN_PROCESS=1 Gmsh runs in this process and its crashes are findings (scripts/fuzz.sh
// does that in its manual runs to find them).
#include <cstring>

#include "fuzz_reader_common.h"

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
  hbfuzz::init();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  auto starts = [&](const char *s) { return size >= std::strlen(s) && std::memcmp(data, s, std::strlen(s)) == 0; };
  const char *ext = starts("MeshVersionFormatted") ? ".mesh" : starts("# vtk") ? ".vtk" : ".msh";
  const std::string path = hbfuzz::write_input(data, size, ext);
  hbcli::MeshingOptions mo;
  hbfuzz::run([&] { hbcli::read_with_gmsh(path, false, mo); });
  return 0;
}
