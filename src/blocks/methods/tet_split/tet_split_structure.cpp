#include "blocks/methods/tet_split/tet_split_structure.h"

#include "blocks/methods/tet_split/interface_points.h"
#include "blocks/methods/tet_split/smooth_boundary_points.h"

namespace hb {

namespace {

EntityRef node_entity(const TetMesh &mesh, Index v) {
  switch (mesh.node_kind[size_t(v)]) {
    case NodeKind::Surface: return {NodeKind::Surface, mesh.node_surface[size_t(v)]};
    case NodeKind::Curve: return {NodeKind::Curve, mesh.node_curve[size_t(v)]};
    case NodeKind::Corner: return {NodeKind::Corner, v};
    default: return {};
  }
}

// A tet edge lies on a feature curve, on a surface (both its boundary triangles are on one
// surface) or inside.
EntityRef edge_entity(const TetMesh &mesh, Index e) {
  if (mesh.edge_curve[size_t(e)] >= 0) return {NodeKind::Curve, mesh.edge_curve[size_t(e)]};
  const Index t = mesh.edge_boundary_tris[size_t(e)][0];
  if (t >= 0) return {NodeKind::Surface, mesh.boundary_tri_surface[size_t(t)]};
  return {};
}

class TetSplit {
 public:
  TetSplit(const TetMesh &mesh, const std::vector<char> &lift_at)
      : mesh_(mesh), lift_at_(lift_at), node_corner_(size_t(mesh.num_nodes()), -1) {}

  BlockStructure run() {
    add_corners();
    place_interface_points();
    const std::vector<Index> face_tri = boundary_tri_of_faces();
    for (Index e = 0; e < mesh_.num_edges(); ++e) {
      const EntityRef on = edge_entity(mesh_, e);
      if (on.kind == NodeKind::Inner) continue;
      for (Index v : mesh_.edges[size_t(e)]) s_.boundary_edges[sorted({node_corner_[size_t(v)], edge_corner(e)})] = on;
    }
    for (Index f = 0; f < mesh_.num_faces(); ++f)
      if (face_tri[size_t(f)] >= 0) add_boundary_face(f, face_tri[size_t(f)]);
    for (Index t = 0; t < mesh_.num_tets(); ++t) add_blocks(t);
    return std::move(s_);
  }

 private:
  static std::array<Index, 2> sorted(std::array<Index, 2> k) {
    if (k[0] > k[1]) std::swap(k[0], k[1]);
    return k;
  }
  Index edge_corner(Index e) const { return first_edge_ + e; }
  Index face_corner(Index f) const { return first_face_ + f; }
  Index tet_corner(Index t) const { return first_tet_ + t; }
  Index edge(Index a, Index b) const { return edge_corner(mesh_.find_edge(a, b)); }
  Index face(Index a, Index b, Index c) const { return face_corner(mesh_.find_face(a, b, c)); }

  bool lifted(Index v) const { return size_t(v) < lift_at_.size() && lift_at_[size_t(v)]; }

  void add_corner(const Vec3 &x, const EntityRef &on) {
    s_.corners.push_back(x);
    s_.corner_on.push_back(on);
  }

  void add_corners() {
    for (const auto &t : mesh_.tets)
      for (Index v : t) node_corner_[size_t(v)] = 0;
    for (Index v = 0; v < mesh_.num_nodes(); ++v)
      if (node_corner_[size_t(v)] == 0) {
        node_corner_[size_t(v)] = s_.num_corners();
        add_corner(mesh_.points[size_t(v)], node_entity(mesh_, v));
      }
    first_edge_ = s_.num_corners();
    for (Index e = 0; e < mesh_.num_edges(); ++e) {
      const auto &ab = mesh_.edges[size_t(e)];
      const EntityRef on = edge_entity(mesh_, e);
      add_corner(on.kind != NodeKind::Inner && lifted(ab[0]) && lifted(ab[1]) ? boundary_edge_midpoint(mesh_, e)
                                                      : 0.5 * (mesh_.points[size_t(ab[0])] + mesh_.points[size_t(ab[1])]),
                 on);
    }
    first_face_ = s_.num_corners();
    for (Index f = 0; f < mesh_.num_faces(); ++f) {
      const auto &abc = mesh_.faces[size_t(f)];
      const Vec3 c = (mesh_.points[size_t(abc[0])] + mesh_.points[size_t(abc[1])] + mesh_.points[size_t(abc[2])]) / 3.0;
      add_corner(c, EntityRef{});  // a boundary face's surface is set in add_boundary_face
    }
    first_tet_ = s_.num_corners();
    for (const auto &t : mesh_.tets) {
      Vec3 c = Vec3::Zero();
      for (Index v : t) c += mesh_.points[size_t(v)];
      add_corner(c / 4.0, EntityRef{});
    }
  }

  // The corners on the interfaces between volumes, off their chords and facets (interface_points.h).
  void place_interface_points() {
    const InterfacePoints p = interface_points(mesh_, [this](Index v) { return lifted(v); });
    for (size_t k = 0; k < p.edges.size(); ++k) s_.corners[size_t(edge_corner(p.edges[k]))] = p.edge_point[k];
    for (size_t k = 0; k < p.faces.size(); ++k) s_.corners[size_t(face_corner(p.faces[k]))] = p.face_point[k];
  }

  std::vector<Index> boundary_tri_of_faces() const {
    std::vector<Index> face_tri(size_t(mesh_.num_faces()), -1);
    for (size_t t = 0; t < mesh_.boundary_faces.size(); ++t) face_tri[size_t(mesh_.boundary_faces[t])] = Index(t);
    return face_tri;
  }

  // The three quads of a boundary triangle, one at each of its vertices, and the three
  // edges from its edges' midpoints to its centroid.
  void add_boundary_face(Index f, Index tri) {
    const EntityRef on{NodeKind::Surface, mesh_.boundary_tri_surface[size_t(tri)]};
    const Index c = face_corner(f);
    s_.corner_on[size_t(c)] = on;
    const auto &v = mesh_.boundary_tris[size_t(tri)];
    if (lifted(v[0]) && lifted(v[1]) && lifted(v[2])) {
      std::array<Vec3, 3> mids;
      for (size_t k = 0; k < 3; ++k) mids[k] = s_.corners[size_t(edge(v[k], v[(k + 1) % 3]))];
      s_.corners[size_t(c)] = boundary_triangle_centre(mesh_, tri, mids);
    }
    const auto &abc = mesh_.faces[size_t(f)];
    for (size_t k = 0; k < 3; ++k) {
      const Index a = abc[k], b = abc[(k + 1) % 3], d = abc[(k + 2) % 3];
      std::array<Index, 4> quad{node_corner_[size_t(a)], edge(a, b), c, edge(a, d)};
      std::sort(quad.begin(), quad.end());
      s_.boundary_faces[quad] = on;
      s_.boundary_edges[sorted({edge(a, b), c})] = on;
    }
  }

  // Tet t = (a, b, c, d), positive: the block at each vertex, from an even permutation that
  // starts there, so that its axes (towards the 2nd, 3rd, 4th vertex) are right-handed.
  void add_blocks(Index t) {
    const auto &v = mesh_.tets[size_t(t)];
    static constexpr int kOrder[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 0, 1, 3}, {3, 0, 2, 1}};
    for (const auto &o : kOrder) {
      const Index a = v[size_t(o[0])], b = v[size_t(o[1])], c = v[size_t(o[2])], d = v[size_t(o[3])];
      s_.blocks.push_back({node_corner_[size_t(a)], edge(a, b), face(a, b, c), edge(a, c), edge(a, d), face(a, b, d),
                           tet_corner(t), face(a, c, d)});
      s_.block_tet.push_back(t);
    }
  }

  const TetMesh &mesh_;
  const std::vector<char> &lift_at_;
  BlockStructure s_;
  std::vector<Index> node_corner_;
  Index first_edge_ = 0, first_face_ = 0, first_tet_ = 0;
};

}  // namespace

BlockStructure tet_split_structure(const TetMesh &mesh, const std::vector<char> &lift_at) {
  return TetSplit(mesh, lift_at).run();
}

BlockStructure tet_split_structure(const TetMesh &mesh, bool lift_boundary) {
  return tet_split_structure(mesh, std::vector<char>(lift_boundary ? size_t(mesh.num_nodes()) : 0, 1));
}

}  // namespace hb
