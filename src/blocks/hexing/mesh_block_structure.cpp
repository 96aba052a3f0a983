#include "blocks/hexing/mesh_block_structure.h"

#include <cmath>
#include <memory>
#include <optional>

#include "blocks/hexing/hex_quality.h"
#include "blocks/kernels/pn_surface.h"
#include "blocks/hexing/optimize_hex_shapes.h"
#include "blocks/hexing/raise_worst_hexes.h"
#include "blocks/hexing/structure_grid.h"
#include "blocks/hexing/structure_intervals.h"
#include "blocks/hexing/sweep_projector.h"

namespace hb {

namespace {

// Hexes below this scaled Jacobian get their nodes moved to raise them: published all-hex
// meshes report minima about 0.2-0.3, and each hex raised this way can lower its neighbours'
// mean, so the pass is kept to the hexes that set the minimum (on the tet split of a torus,
// 0.5 instead gives the same minimum, 0.348 against 0.334, a lower mean and 4 times the time).
constexpr double kRaiseBelow = 0.35;
// At most this many passes of it; each stops being worth its time once the worst hex and the
// count below the threshold stay (raise_worst_hexes stops there). On the tet splits of the
// slanted hole, HexMe s05, s06 the minimum goes 0.31-0.34 after 4 passes to 0.350 after 12.
constexpr int kRaisePasses = 12;
// L-BFGS iterations of the shape optimisation: on the tet split of a torus (15k hexes) the mean
// scaled Jacobian is 0.540 before, 0.558 after 20 iterations, 0.564 after 50, 0.566 after 200.
constexpr int kShapeIterations = 30;

// One projector per surface that has hex nodes: a node slides on its own surface only, so
// that it never crosses a feature curve onto the neighbouring surface. On a plane the facets
// are the surface; on a curved one the facets cut under it by their sagitta, so the node goes
// from its nearest facet point onto that facet's PN patch, the smooth surface the structure's
// boundary points were placed on (kernels/pn_surface.h).
bool is_plane(const TetMesh &mesh, const std::vector<Index> &tris);

class SurfacePull {
 public:
  SurfacePull(const TetMesh &mesh, const std::vector<EntityRef> &node_entity)
      : mesh_(mesh), node_entity_(node_entity), projectors_(size_t(mesh.num_surfaces)),
        plane_(size_t(mesh.num_surfaces), 0) {
    std::vector<std::vector<Index>> tris(size_t(mesh.num_surfaces));
    for (size_t t = 0; t < mesh.boundary_tris.size(); ++t)
      tris[size_t(mesh.boundary_tri_surface[t])].push_back(Index(t));
    std::vector<char> used(size_t(mesh.num_surfaces), 0);
    for (const EntityRef &e : node_entity)
      if (e.kind == NodeKind::Surface && e.id >= 0 && e.id < mesh.num_surfaces) used[size_t(e.id)] = 1;
    for (size_t s = 0; s < tris.size(); ++s)
      if (used[s] && !tris[s].empty()) {
        projectors_[s] = std::make_unique<SideProjector>(mesh, tris[s]);
        plane_[s] = is_plane(mesh, tris[s]);
      }
  }

  bool operator()(size_t v, Vec3 &target) const {
    const EntityRef &e = node_entity_[v];
    if (e.kind != NodeKind::Surface || e.id < 0 || size_t(e.id) >= projectors_.size() || !projectors_[size_t(e.id)])
      return false;
    const SideProjector &side = *projectors_[size_t(e.id)];
    if (plane_[size_t(e.id)]) {
      target = side.onto_surface(target);
      return true;
    }
    Index tri;
    Vec3 bary;
    if (!side.nearest_facet(target, tri, bary)) return false;
    target = pn_surface_point(mesh_, tri, bary);
    return true;
  }

 private:
  const TetMesh &mesh_;
  const std::vector<EntityRef> &node_entity_;
  std::vector<std::unique_ptr<SideProjector>> projectors_;
  std::vector<char> plane_;
};

// Whether the triangles lie in one plane: every node within 1e-9 of the mesh's size from the
// plane of the largest triangle.
bool is_plane(const TetMesh &mesh, const std::vector<Index> &tris) {
  Vec3 normal = Vec3::Zero(), origin = Vec3::Zero();
  for (Index t : tris) {
    const auto &v = mesh.boundary_tris[size_t(t)];
    const Vec3 n = (mesh.points[size_t(v[1])] - mesh.points[size_t(v[0])]).cross(mesh.points[size_t(v[2])] - mesh.points[size_t(v[0])]);
    if (n.squaredNorm() > normal.squaredNorm()) normal = n, origin = mesh.points[size_t(v[0])];
  }
  if (!(normal.norm() > 0)) return false;
  normal.normalize();
  for (Index t : tris)
    for (Index v : mesh.boundary_tris[size_t(t)])
      if (std::abs((mesh.points[size_t(v)] - origin).dot(normal)) > 1e-9 * mesh.bbox_diagonal) return false;
  return true;
}

}  // namespace

void mesh_block_structure(const TetMesh &mesh, const BlockStructure &s, double hex_size, bool slide_on_surfaces,
                          const Progress &progress, BlockMeshResult &out) {
  progress.report(0.0, "interval assignment");
  const StructureEdges edges = assign_intervals(s, hex_size, kMaxHexNodes);
  out.hex_size = hex_size;
  progress.report(0.2, "hex grid of the blocks");
  std::vector<EntityRef> node_entity;
  build_structure_grid(s, edges, out, node_entity);
  progress.report(0.5, "hex smoothing");
  std::optional<SurfacePull> surface_pull;
  if (slide_on_surfaces) surface_pull.emplace(mesh, node_entity);
  const BoundaryPull pull = [&](size_t v, Vec3 &target) { return surface_pull && (*surface_pull)(v, target); };
  smooth_and_measure(out, 10, "hex mesh of the block structure", pull);
  progress.report(0.6, "hex shape optimisation");
  optimize_hex_shapes(out, kShapeIterations);
  progress.report(0.8, "raising the worst hexes");
  raise_worst_hexes(out, kRaiseBelow, kRaisePasses, pull);
  hex_quality(out, out.min_scaled_jacobian, out.mean_scaled_jacobian);
  progress.report(1.0, "hex mesh");
}

}  // namespace hb
