// Dispatch of an input file to its reader, after the checks every format shares.
#include <sys/stat.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "input_mesh.h"

namespace hbcli {

TetInput read_input(const std::string &path, const MeshingOptions &mo) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0)
    throw InputError("cannot open '" + path + "': " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError("'" + path + "' is a directory, not a file");
  if (st.st_size == 0) throw InputError("'" + path + "' is empty");
  if (FILE *f = std::fopen(path.c_str(), "rb")) std::fclose(f);
  else throw InputError("cannot read '" + path + "': " + std::strerror(errno));

  const std::string ext = file_extension(path);
  const auto t0 = std::chrono::steady_clock::now();
  TetInput m;
  if (ext == ".geo" || ext == ".step" || ext == ".stp" || ext == ".brep" || ext == ".iges" || ext == ".igs")
    m = read_with_gmsh(path, true, mo);
  else if (ext == ".msh" || ext == ".mesh" || ext == ".vtk")
    m = read_with_gmsh(path, false, mo);
  else if (ext == ".stl" || ext == ".off" || ext == ".ply" || ext == ".smesh" || ext == ".poly")
    m = read_surface_and_tetrahedralize(path, mo);
  else
    throw InputError("'" + path + "': unknown format '" + ext +
                     "' (CAD: .geo .step .stp .brep .iges .igs; tets: .msh .mesh .vtk; "
                     "surfaces: .stl .off .ply .smesh .poly)");
  if (m.num_tets() == 0) throw InputError("'" + path + "' gave no tetrahedron");
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

}  // namespace hbcli
