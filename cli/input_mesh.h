// The tetrahedral mesh handed to the engine, with its optional CAD classification.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace hbcli {

// A physical group of the input (Gmsh files): its dimension (2 or 3), tag, name and entities.
struct PhysicalGroup {
  int32_t dim = 0, tag = 0;
  std::string name;
  std::vector<int32_t> entities;
};

struct TetInput {
  std::vector<double> xyz;          // 3 per node
  std::vector<int64_t> tets;        // 4 per tet, 0-based
  std::vector<int32_t> tet_volume;  // input volume tag per tet (1 when unknown)

  // CAD classification; empty when the input has none.
  std::vector<int32_t> node_dim, node_tag;   // per node
  std::vector<int64_t> tris;                 // 3 per boundary triangle
  std::vector<int32_t> tri_surface;
  std::vector<int64_t> inner_tris;           // 3 per triangle of a surface between two volumes
  std::vector<int32_t> inner_tri_surface;    // (not given to the engine: inside the tet mesh)
  std::vector<int64_t> segs;                 // 2 per feature segment
  std::vector<int32_t> seg_curve;

  std::vector<PhysicalGroup> groups;  // of surfaces and volumes; empty: none given

  std::string kind;        // "cad", "tet mesh", "surface"
  std::string mesher;      // "gmsh", "tetgen", "none"
  int num_input_volumes = 1;
  int64_t num_surface_triangles = 0;  // of the input surface (surface inputs)
  double mesh_size = 0;    // the target edge length used (0: the file's own)
  std::string meshing;     // CAD: how the sizes were chosen and which Gmsh attempt meshed it
  double seconds = 0;      // reading and tetrahedralizing
  std::vector<std::string> warnings;  // shown unless --quiet

  int64_t num_nodes() const { return int64_t(xyz.size() / 3); }
  int64_t num_tets() const { return int64_t(tets.size() / 4); }
  bool classified() const { return !node_dim.empty(); }
};

// An input problem the user must fix: one line, no crash.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Default tet count of surfaces that set no size (CAD files: gmsh_sizes.h).
constexpr double kDefaultTets = 5000;

struct MeshingOptions {
  double size = 0;        // > 0: target edge length
  long long tets = 0;     // > 0: target tet count
  bool verbose = false;
  bool no_work_limit = false;  // past the refusal of a --size that asks for too many tets
};

// Lower-case extension with its dot, "" if none.
std::string file_extension(const std::string &path);

// Any supported input; throws InputError.
TetInput read_input(const std::string &path, const MeshingOptions &mo);

// Gmsh-read formats (CAD and tet meshes); in read_gmsh.cpp.
TetInput read_with_gmsh(const std::string &path, bool is_cad, const MeshingOptions &mo);
// Surface formats tetrahedralized by TetGen; in read_surface.cpp / tetgen_mesh.cpp.
TetInput read_surface_and_tetrahedralize(const std::string &path, const MeshingOptions &mo);

// Keeps only the nodes used by tets (renumbering classification too).
void compact_nodes(TetInput &m);

}  // namespace hbcli
