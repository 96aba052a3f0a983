#include "blocks/sweep_blocks.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "blocks/hex_quality.h"
#include "blocks/sweep_cap_graph.h"
#include "blocks/sweep_extrusion.h"
#include "blocks/sweep_quads.h"
#include "core/error.h"
#include "graph/boundary_lines.h"
#include "mesh/spatial_grid.h"

namespace hb {

namespace {

[[noreturn]] void not_implemented(const SingularityGraph &graph, const std::string &why) {
  fail(Status::NotImplemented, "block structures around singular lines are not implemented yet (" +
                                   std::to_string(graph.num_singular_faces) + " singular faces): " + why);
}

// Every inner singular line runs from one cap to the other, nearly along the axis.
std::string check_inner_lines(const SingularityGraph &graph, const Extrusion &ex, double tol, int &count) {
  count = 0;
  for (size_t i = 0; i < graph.lines.size(); ++i) {
    const GraphLine &l = graph.lines[i];
    if (l.kind != LineKind::Inner) continue;
    ++count;
    if (l.closed || l.polyline.size() < 2) return "inner singular line " + std::to_string(i) + " is closed";
    const Vec3 &a = l.polyline.front(), &b = l.polyline.back();
    const double la = ex.level(a), lb = ex.level(b);
    const bool cap_to_cap = (std::abs(la) < tol && std::abs(lb - ex.height) < tol) ||
                            (std::abs(lb) < tol && std::abs(la - ex.height) < tol);
    if (!cap_to_cap) return "inner singular line " + std::to_string(i) + " does not run from cap to cap";
    // Nearly along the axis: within 20 degrees of it everywhere along the chord.
    const Vec2 a2 = ex.to2d(a), b2 = ex.to2d(b);
    for (const Vec3 &p : l.polyline) {
      const double t = std::clamp(ex.level(p) / ex.height, 0.0, 1.0);
      const Vec2 on_axis = (std::abs(la) < tol) ? (1 - t) * a2 + t * b2 : t * a2 + (1 - t) * b2;
      if ((ex.to2d(p) - on_axis).norm() > std::tan(20.0 * 3.14159265358979 / 180.0) * ex.height)
        return "inner singular line " + std::to_string(i) + " is not parallel to the axis";
    }
  }
  return count == 0 ? "no inner singular line" : "";
}

double point_triangle_closest(const Vec3 &p, const Vec3 &a, const Vec3 &b, const Vec3 &c, Vec3 &q) {
  // Ericson, Real-Time Collision Detection, 5.1.5.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - (q = a)).norm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - (q = b)).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (q = a + ab * (d1 / (d1 - d3)))).norm();
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - (q = c)).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (q = a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (p - (q = b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  const double den = 1.0 / (va + vb + vc);
  return (p - (q = a + ab * (vb * den) + ac * (vc * den))).norm();
}

// Projects side-surface nodes onto the tet mesh's side triangles: the swept outline is a
// polygon through a curved section, the side triangles are another; the nearest triangle is
// among those around the nearest side node and their neighbours.
class SideProjector {
 public:
  SideProjector(const TetMesh &mesh, const Extrusion &ex) : mesh_(mesh) {
    std::vector<char> is_side(mesh.boundary_tris.size(), 0);
    for (Index t : ex.lateral_tris) is_side[size_t(t)] = 1;
    for (Index t : ex.lateral_tris)
      for (Index v : mesh.boundary_tris[size_t(t)]) nodes_.push_back(v);
    std::sort(nodes_.begin(), nodes_.end());
    nodes_.erase(std::unique(nodes_.begin(), nodes_.end()), nodes_.end());
    std::vector<Vec3> pts;
    for (Index v : nodes_) pts.push_back(mesh.points[size_t(v)]);
    grid_.build(pts, mesh.mean_edge_length);
    is_side_ = std::move(is_side);
  }
  Vec3 project(const Vec3 &p) const {
    const Index k = grid_.nearest(p);
    if (k < 0) return p;
    const Index v = nodes_[size_t(k)];
    std::vector<Index> ring{v};
    for (Index i = mesh_.node_btri_offsets[size_t(v)]; i < mesh_.node_btri_offsets[size_t(v) + 1]; ++i)
      for (Index w : mesh_.boundary_tris[size_t(mesh_.node_btris[size_t(i)])]) ring.push_back(w);
    double best = 1e300;
    Vec3 out = p;
    for (Index w : ring)
      for (Index i = mesh_.node_btri_offsets[size_t(w)]; i < mesh_.node_btri_offsets[size_t(w) + 1]; ++i) {
        const Index t = mesh_.node_btris[size_t(i)];
        if (!is_side_[size_t(t)]) continue;
        const auto &f = mesh_.boundary_tris[size_t(t)];
        Vec3 q;
        const double d = point_triangle_closest(p, mesh_.points[size_t(f[0])], mesh_.points[size_t(f[1])],
                                                mesh_.points[size_t(f[2])], q);
        if (d < best) {
          best = d;
          out = q;
        }
      }
    return out;
  }

 private:
  const TetMesh &mesh_;
  std::vector<Index> nodes_;
  std::vector<char> is_side_;
  SpatialGrid grid_;
};

}  // namespace

BlockMeshResult mesh_swept_blocks(const TetMesh &mesh, const SingularityGraph &graph, const Params &params,
                                  const Progress &progress) {
  if (mesh.num_components != 1)
    not_implemented(graph, "the mesh has " + std::to_string(mesh.num_components) + " connected components");
  BlockMeshResult out;
  out.hex_size = effective_hex_size(mesh, params);
  if (!(out.hex_size > 0)) fail(Status::InvalidArgument, "mesh_blocks: the hex size must be positive");
  progress.report(0.0, "extrusion");
  Extrusion ex;
  std::string why = detect_extrusion(mesh, ex);
  if (!why.empty()) not_implemented(graph, why);
  int num_inner = 0;
  why = check_inner_lines(graph, ex, 1e-3 * mesh.bbox_diagonal, num_inner);
  if (!why.empty()) not_implemented(graph, why);

  progress.report(0.1, "cap block structure");
  const double reconnect = params.reconnect_distance * out.hex_size;
  // Either cap can be the base of the sweep: both when both give a block structure (then they
  // must agree), else the one that does (a separatrix lost in tracing spoils only one cap).
  CapGraph cap[2];
  std::string cap_why[2];
  for (int c = 0; c < 2; ++c) cap_why[c] = build_cap_graph(mesh, graph, ex, c, reconnect, out.hex_size, cap[c]);
  if (!cap_why[0].empty() && !cap_why[1].empty()) not_implemented(graph, cap_why[0] + "; " + cap_why[1]);
  if (cap_why[0].empty() && cap_why[1].empty() &&
      (cap[0].vertices.size() != cap[1].vertices.size() || cap[0].edges.size() != cap[1].edges.size() ||
       cap[0].faces.size() != cap[1].faces.size() || cap[0].num_singular != cap[1].num_singular))
    not_implemented(graph, "the block structures of the two caps differ (" + std::to_string(cap[0].faces.size()) +
                               " and " + std::to_string(cap[1].faces.size()) + " 2D blocks)");
  if (!cap_why[0].empty()) {
    // Sweep from the top: the extrusion seen along -d, whose bottom cap is the old top.
    const Vec3 up = -ex.d;
    why = extrusion_along(mesh, up, ex);
    if (!why.empty()) fail(Status::Internal, "mesh_blocks: the flipped extrusion fails: " + why);
    why = build_cap_graph(mesh, graph, ex, 0, reconnect, out.hex_size, cap[0]);
    if (!why.empty()) fail(Status::Internal, "mesh_blocks: the flipped cap fails: " + why);
  }
  if (cap[0].num_singular != num_inner)
    not_implemented(graph, std::to_string(num_inner) + " inner singular lines but " +
                               std::to_string(cap[0].num_singular) + " singular points on the cap");

  progress.report(0.3, "cap quad mesh");
  CapQuadMesh quads;
  why = build_cap_quads(cap[0], out.hex_size, quads);
  if (!why.empty()) not_implemented(graph, why);

  progress.report(0.6, "sweep");
  const int layers = std::max(1, int(std::lround(ex.height / out.hex_size)));
  const size_t nq = quads.nodes.size();
  const SideProjector side(mesh, ex);
  for (int k = 0; k <= layers; ++k) {
    const bool on_cap = k == 0 || k == layers;
    const double w = k == layers ? ex.height : ex.height * k / layers;
    for (size_t q = 0; q < nq; ++q) {
      Vec3 p = ex.to3d(quads.nodes[q], w);
      HexNodeClass cls;
      if (quads.on_outline[q]) {
        // Cap outline nodes lie on the mesh's outline edges already; side nodes are pulled
        // onto the side triangles.
        if (!on_cap) p = side.project(p);
        cls = quads.sharp[q] ? (on_cap ? HexNodeClass::Corner : HexNodeClass::Curve)
                             : (on_cap ? HexNodeClass::Curve : HexNodeClass::Surface);
      } else if (on_cap) {
        cls = HexNodeClass::Surface;
      } else {
        cls = quads.on_side[q] ? HexNodeClass::BlockFace : HexNodeClass::BlockInterior;
      }
      out.nodes.push_back(p);
      out.node_param.emplace_back(quads.nodes[q].x(), quads.nodes[q].y(), w);  // the extrusion frame
      out.node_class.push_back(cls);
    }
  }
  for (size_t f = 0; f < quads.quads.size(); ++f) {
    const auto &qd = quads.quads[f];
    for (int k = 0; k < layers; ++k) {
      std::array<Index, 8> h;
      for (int c = 0; c < 4; ++c) {
        h[size_t(c)] = Index(size_t(k) * nq + size_t(qd[size_t(c)]));
        h[size_t(c + 4)] = Index(size_t(k + 1) * nq + size_t(qd[size_t(c)]));
      }
      // Counter-clockwise about d below, d up: positive. Checked anyway (orientation of e1, e2).
      const Vec3 &o = out.nodes[size_t(h[0])];
      if ((out.nodes[size_t(h[1])] - o).cross(out.nodes[size_t(h[3])] - o).dot(out.nodes[size_t(h[4])] - o) < 0) {
        std::swap(h[1], h[3]);
        std::swap(h[5], h[7]);
      }
      out.hexes.push_back(h);
      out.hex_block.push_back(quads.quad_face[f]);
    }
  }
  out.num_blocks = int(cap[0].faces.size());
  out.num_inner_block_faces = quads.num_inner_sides;
  out.num_boundary_block_faces = 2 * out.num_blocks + quads.num_outline_sides;
  out.num_planes = {{0, 0, 0}};

  progress.report(0.9, "hex quality");
  hex_quality(out, out.min_scaled_jacobian, out.mean_scaled_jacobian);
  out.min_scaled_jacobian_unsmoothed = std::min(out.min_scaled_jacobian, quads.min_quality_unsmoothed);
  if (!(out.min_scaled_jacobian > 0))
    fail(Status::Blocks, "mesh_blocks: the swept hex mesh has inverted hexes (minimum scaled Jacobian " +
                             std::to_string(out.min_scaled_jacobian) + ")");
  progress.report(1.0, "hex mesh");
  return out;
}

}  // namespace hb
