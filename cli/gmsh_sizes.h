// The sizes a CAD model is tet-meshed at, chosen and meshed inside Gmsh's child process.
// --size: uniform. --tets: uniform from the volume, corrected once. Default: the part's own
// shape decides (Gmsh's curvature-based size, every CAD point no coarser than half its shortest
// curve, a floor and a ceiling from the volume), with the tet count kept moderate.
#pragma once
#include <cstdint>
#include <string>

#include "gmsh_attempts.h"
#include "input_mesh.h"

namespace hbcli {

// The default's range: above kMaxDefaultTets tets the default is coarsened to about
// kCorrectedTets (the later stages stay fast).
constexpr double kPartTets = 6000;       // uniform-equivalent tets of the default's largest size
constexpr double kMaxDefaultTets = 30000;
constexpr double kCorrectedTets = 20000;
constexpr double kMinOwnTets = 3000;      // a file's own sizes below this give way to the default
constexpr int kCurvatureElementsPerTurn = 12;

struct CadSizes {
  double mesh_size = 0;  // the uniform size, or the default's largest size
  std::string how;       // how the sizes were chosen, with the tet count they gave
  std::string warning;   // the file's own sizes set aside, a count capped
};

// Meshes the current Gmsh model in 3D with the attempt's algorithms and size factor.
// own_sizes: the file may carry sizes of its own (.geo), tried first for the default.
// Throws InputError for a size that would not fit in memory; Gmsh's exceptions pass through.
CadSizes mesh_cad_model(const MeshingOptions &mo, const MeshAttempt &a, bool own_sizes);

// Volume of the current model's OpenCASCADE solids; 0 when it has none (built-in kernel).
double gmsh_occ_volume();

// Tets of the current Gmsh mesh.
int64_t gmsh_tet_count();

// Refuses (InputError naming the option and the limit) a tet count this machine's memory cannot
// hold through the whole pipeline.
void check_fits_in_memory(double tets, const std::string &what);

}  // namespace hbcli
