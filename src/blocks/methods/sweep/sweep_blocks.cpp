#include "blocks/methods/sweep/sweep_blocks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "blocks/structure/blocks_error.h"
#include "blocks/hexing/curvature_intervals.h"
#include "blocks/hexing/hex_quality.h"
#include "blocks/hexing/hex_untangle.h"
#include "blocks/hexing/projection_restore.h"
#include "blocks/planar/sweep_cap_graph.h"
#include "blocks/planar/sweep_extrusion.h"
#include "blocks/methods/sweep/sweep_harmonic.h"
#include "blocks/hexing/sweep_projector.h"
#include "blocks/planar/sweep_quads.h"
#include "core/checked_size.h"
#include "core/clamped_count.h"
#include "core/error.h"
#include "graph/boundary_lines.h"

namespace hb {

namespace {

[[noreturn]] void not_implemented(const SingularityGraph &graph, const std::string &why) {
  fail(Status::NotImplemented, "block structures around singular lines are not implemented yet (" +
                                   std::to_string(graph.num_singular_faces) + " singular faces): " + why);
}

// The inner singular lines of a sweep: each runs from one cap to the other (on_cap(c, p): p is
// on cap c), and, for a straight extrusion, nearly along the axis. A smoothed field may also
// hold pairs of short lines between two points of the side surface, a valence-3 and a
// valence-5 one (a dipole: the smoothing stopped short of the swept field's minimum, seen on
// bends whose wall is two or three tets thick). Those touch no cap, and together they have no
// index: the sweep does not follow them, they are counted in `ignored`. Anything else, or an
// unbalanced set of such lines, is not a sweep. With `ignore_all`, the sweep follows no line:
// every inner line is ignored, and every boundary point with it.
template <class OnCap>
std::string check_inner_lines(const SingularityGraph &graph, const OnCap &on_cap, const Extrusion *straight,
                              bool ignore_all, int &count, int &ignored, std::vector<char> &ignored_points) {
  count = ignored = 0;
  ignored_points.assign(graph.points.size(), 0);
  if (ignore_all) {
    for (const GraphLine &l : graph.lines) ignored += l.kind == LineKind::Inner ? 1 : 0;
    for (size_t p = 0; p < graph.points.size(); ++p) ignored_points[p] = graph.points[p].kind == PointKind::Boundary;
    return "";
  }
  int balance = 0;  // valence-3 minus valence-5 lines among the ignored ones
  for (size_t i = 0; i < graph.lines.size(); ++i) {
    const GraphLine &l = graph.lines[i];
    if (l.kind != LineKind::Inner) continue;
    if (l.closed || l.polyline.size() < 2) return "inner singular line " + std::to_string(i) + " is closed";
    const Vec3 &a = l.polyline.front(), &b = l.polyline.back();
    const bool cap_to_cap = (on_cap(0, a) && on_cap(1, b)) || (on_cap(1, a) && on_cap(0, b));
    if (!cap_to_cap) {
      bool side_to_side = true;
      for (int e = 0; e < 2; ++e) {
        const Vec3 &p = e ? b : a;
        side_to_side = side_to_side && l.end[e] >= 0 && graph.points[size_t(l.end[e])].kind == PointKind::Boundary &&
                       !on_cap(0, p) && !on_cap(1, p);
      }
      if (!side_to_side) return "inner singular line " + std::to_string(i) + " does not run from cap to cap";
      ++ignored;
      balance += l.valence == 3 ? 1 : -1;
      ignored_points[size_t(l.end[0])] = ignored_points[size_t(l.end[1])] = 1;
      continue;
    }
    ++count;
    if (!straight) continue;
    // Nearly along the axis: within 20 degrees of it everywhere along the chord.
    const Extrusion &ex = *straight;
    const bool a_low = on_cap(0, a);
    const Vec2 a2 = ex.to2d(a), b2 = ex.to2d(b);
    for (const Vec3 &p : l.polyline) {
      const double t = std::clamp(ex.level(p) / ex.height, 0.0, 1.0);
      const Vec2 on_axis = a_low ? (1 - t) * a2 + t * b2 : t * a2 + (1 - t) * b2;
      if ((ex.to2d(p) - on_axis).norm() > std::tan(20.0 * 3.14159265358979 / 180.0) * ex.height)
        return "inner singular line " + std::to_string(i) + " is not parallel to the axis";
    }
  }
  if (balance != 0)
    return std::to_string(ignored) + " inner singular lines touch no cap and are no valence-3/valence-5 pairs";
  return "";  // no line at all: a singularity-free section (a ring), cut into blocks on the cap
}

// The base cap's block structure and quad mesh: either cap can be the base; when both give
// one they must agree, and the one whose quads are better is taken (a separatrix lost or traced
// badly spoils only one cap). caps[c] is cap c seen as the bottom of a sweep (its plane frame,
// outline[0] its loops). Returns the base (0 or 1); throws NotImplemented when neither works.
// wanted (0 or 1): that cap, or NotImplemented when it has no structure.
int choose_base_cap(const TetMesh &mesh, const SingularityGraph &graph, const Extrusion caps[2], double reconnect,
                    double hex_size, double max_turn, int num_inner, const std::vector<char> &skip_points,
                    bool midpoint_split, int wanted, CapGraph &base, CapQuadMesh &base_quads) {
  CapGraph cap[2];
  CapQuadMesh quads[2];
  std::string why[2];
  for (int c = 0; c < 2; ++c)
    why[c] = build_cap_graph(mesh, graph, caps[c], 0, reconnect, hex_size, skip_points, midpoint_split, cap[c]);
  if (why[0].empty() && why[1].empty() &&
      (cap[0].vertices.size() != cap[1].vertices.size() || cap[0].edges.size() != cap[1].edges.size() ||
       cap[0].faces.size() != cap[1].faces.size() || cap[0].num_singular != cap[1].num_singular))
    not_implemented(graph, "the block structures of the two caps differ (" + std::to_string(cap[0].faces.size()) +
                               " and " + std::to_string(cap[1].faces.size()) + " 2D blocks)");
  for (int c = 0; c < 2; ++c) {
    if (!why[c].empty()) continue;
    if (cap[c].num_singular != num_inner)
      why[c] = std::to_string(num_inner) + " inner singular lines but " + std::to_string(cap[c].num_singular) +
               " singular points on the cap";
    else
      why[c] = build_cap_quads(cap[c], hex_size, max_turn, quads[c]);
    if (why[c].empty() && !(quads[c].min_quality > 0))
      why[c] = "the quad mesh of cap " + std::to_string(c) + " folds (quality " + std::to_string(quads[c].min_quality) + ")";
  }
  if (!why[0].empty() && !why[1].empty()) not_implemented(graph, why[0] + "; " + why[1]);
  if (wanted >= 0 && !why[wanted].empty()) not_implemented(graph, why[wanted]);
  const int b = wanted >= 0      ? wanted
                : !why[0].empty() ? 1
                : !why[1].empty() ? 0
                : quads[1].min_quality > quads[0].min_quality ? 1 : 0;
  base = std::move(cap[b]);
  base_quads = std::move(quads[b]);
  return b;
}

// Hex nodes (layer by layer, the cap's quad nodes in each), their classes and the hexes, from
// the swept node positions layer[k * nq + q].
void assemble_sweep(const CapQuadMesh &quads, int layers, std::vector<Vec3> layer, BlockMeshResult &out) {
  const size_t nq = quads.nodes.size();
  for (int k = 0; k <= layers; ++k) {
    const bool on_cap = k == 0 || k == layers;
    for (size_t q = 0; q < nq; ++q) {
      HexNodeClass cls;
      if (quads.on_outline[q])
        cls = quads.sharp[q] ? (on_cap ? HexNodeClass::Corner : HexNodeClass::Curve)
                             : (on_cap ? HexNodeClass::Curve : HexNodeClass::Surface);
      else if (on_cap)
        cls = HexNodeClass::Surface;
      else
        cls = quads.on_side[q] ? HexNodeClass::BlockFace : HexNodeClass::BlockInterior;
      out.nodes.push_back(layer[size_t(k) * nq + q]);
      out.node_param.emplace_back(quads.nodes[q].x(), quads.nodes[q].y(), double(k) / layers);
      out.node_class.push_back(cls);
    }
  }
  // The cap's quads all turn one way (their quality is signed), so one orientation fits every
  // hex: the one that makes the mesh's total volume positive. Deciding hex by hex would let a
  // sliver quad's round-off mirror some of its hexes (seen on a plate whose separatrix runs
  // within 1e-3 of a hole).
  auto hex_of = [&](size_t f, int k) {
    std::array<Index, 8> h;
    for (int c = 0; c < 4; ++c) {
      h[size_t(c)] = Index(size_t(k) * nq + size_t(quads.quads[f][size_t(c)]));
      h[size_t(c + 4)] = Index(size_t(k + 1) * nq + size_t(quads.quads[f][size_t(c)]));
    }
    return h;
  };
  double volume = 0;
  for (size_t f = 0; f < quads.quads.size(); ++f)
    for (int k = 0; k < layers; ++k) {
      const std::array<Index, 8> h = hex_of(f, k);
      const Vec3 &o = out.nodes[size_t(h[0])];
      volume += (out.nodes[size_t(h[1])] - o).cross(out.nodes[size_t(h[3])] - o).dot(out.nodes[size_t(h[4])] - o);
    }
  for (size_t f = 0; f < quads.quads.size(); ++f) {
    for (int k = 0; k < layers; ++k) {
      std::array<Index, 8> h = hex_of(f, k);
      if (volume < 0) {
        std::swap(h[1], h[3]);
        std::swap(h[5], h[7]);
      }
      out.hexes.push_back(h);
      out.hex_block.push_back(quads.quad_face[f]);
    }
  }
  // Block corners: the 2D block's corners on the first and the last layer, in the orientation
  // its hexes got.
  out.block_corners.assign(quads.face_corners.size(), {});
  for (size_t b = 0; b < quads.face_corners.size(); ++b) {
    auto &c = out.block_corners[b];
    for (int k = 0; k < 4; ++k) {
      c[size_t(k)] = Index(quads.face_corners[b][size_t(k)]);
      c[size_t(k + 4)] = Index(size_t(layers) * nq + size_t(quads.face_corners[b][size_t(k)]));
    }
    if (volume < 0) {
      std::swap(c[1], c[3]);
      std::swap(c[5], c[7]);
    }
  }
  out.num_inner_block_faces = quads.num_inner_sides;
  out.num_planes = {{0, 0, 0}};
}

// Straight extrusion: the cap's quad nodes translated along the axis, side nodes pulled onto
// the side triangles.
std::vector<Vec3> straight_layers(const TetMesh &mesh, const Extrusion &ex, const CapQuadMesh &quads, int layers,
                                  std::vector<Vec3> &unprojected) {
  const SideProjector side(mesh, ex.lateral_tris);
  std::vector<Vec3> layer;
  unprojected.clear();
  for (int k = 0; k <= layers; ++k) {
    const bool on_cap = k == 0 || k == layers;
    const double w = k == layers ? ex.height : ex.height * k / layers;
    for (size_t q = 0; q < quads.nodes.size(); ++q) {
      Vec3 p = ex.to3d(quads.nodes[q], w);
      unprojected.push_back(p);
      // Cap outline nodes lie on the mesh's outline edges already.
      if (quads.on_outline[q] && !on_cap) p = side.onto_surface(p);
      layer.push_back(p);
    }
  }
  return layer;
}

// Curved sweep: each quad node carried along its streamline of grad t; as many layers as the
// mean streamline length holds hexes, and as the outline's streamlines need to turn by no more
// than max_turn per layer (0: no such bound).
std::vector<Vec3> curved_layers(const TetMesh &mesh, const CurvedSweep &sw, const CapQuadMesh &quads, double hex_size,
                                double max_turn,
                                const Progress &progress, int &layers, std::vector<Vec3> &unprojected,
                                std::string &why) {
  const StreamTracer tracer(mesh, sw);
  const int fine = clamped_count(std::ceil(8 * mesh.bbox_diagonal / hex_size), 64);
  const size_t nq = quads.nodes.size();
  std::vector<std::vector<Vec3>> lines(nq);
  double length = 0;
  int turning = 1;  // the layers the side's streamlines need for their turning (curvature_intervals.h)
  for (size_t q = 0; q < nq; ++q) {
    const int side = quads.on_outline[q] ? (quads.sharp[q] ? 2 : 1) : 0;
    lines[q] = tracer.trace(sw.cap[0].to3d(quads.nodes[q], 0.0), fine, side);
    if (lines[q].empty()) {
      why = "the streamline from (" + std::to_string(quads.nodes[q].x()) + ", " + std::to_string(quads.nodes[q].y()) +
            ") on the base cap does not reach the other cap";
      return {};
    }
    for (size_t i = 1; i < lines[q].size(); ++i) length += (lines[q][i] - lines[q][i - 1]).norm();
    if (quads.on_outline[q]) turning = std::max(turning, curvature_intervals(lines[q], hex_size, max_turn));
    if (q % 256 == 0) progress.report(0.6 + 0.3 * double(q) / double(nq), "sweep");
  }
  layers = std::max(turning, clamped_count(std::round(length / double(nq) / hex_size), 0));
  std::vector<Vec3> layer(checked_size({layers + 1, int64_t(nq)}, 3 * sizeof(Vec3) + 9 * sizeof(Index),
                                       "the swept mesh's nodes (layers x cap nodes)",
                                       "the hex size is too small for this part: choose a larger one"));
  unprojected.assign(layer.size(), Vec3::Zero());
  for (int k = 0; k <= layers; ++k) {
    const double s = double(fine) * k / layers;
    const int i = std::min(fine - 1, int(std::floor(s)));
    const double a = s - i;
    for (size_t q = 0; q < nq; ++q) {
      Vec3 p = (1 - a) * lines[q][size_t(i)] + a * lines[q][size_t(i + 1)];
      unprojected[size_t(k) * nq + q] = p;
      if (quads.on_outline[q] && k > 0 && k < layers)
        p = quads.sharp[q] ? tracer.projector().onto_curve(p) : tracer.projector().onto_surface(p);
      layer[size_t(k) * nq + q] = p;
    }
  }
  return layer;
}

// The sweep, following the field's inner lines or (ignore_lines) none of them.
BlockMeshResult sweep_blocks(const TetMesh &mesh, const SingularityGraph &graph, const Params &params, double hex_size,
                             const Progress &progress, bool ignore_lines, int base_cap) {
  if (mesh.num_components != 1)
    not_implemented(graph, "the mesh has " + std::to_string(mesh.num_components) + " connected components");
  BlockMeshResult out;
  out.hex_size = hex_size;
  const double reconnect = params.reconnect_distance * out.hex_size;
  const double max_turn = max_turn_per_interval(params);
  const double tol = 1e-3 * mesh.bbox_diagonal;
  progress.report(0.0, "extrusion");

  // A straight extrusion first (exact: the layers are planes), then a curved sweep.
  Extrusion ex;
  CurvedSweep sw;
  bool curved = false;
  int num_inner = 0;
  int num_ignored = 0;
  std::vector<char> ignored_points;
  std::string why = detect_extrusion(mesh, ex);
  if (why.empty()) {
    auto on_cap = [&](int c, const Vec3 &p) { return std::abs(ex.level(p) - (c ? ex.height : 0.0)) < tol; };
    why = check_inner_lines(graph, on_cap, &ex, ignore_lines, num_inner, num_ignored, ignored_points);
    if (!why.empty()) not_implemented(graph, why);
  } else {
    std::string curved_why;
    const auto candidates = sweep_cap_candidates(mesh);
    for (const auto &caps : candidates) {
      curved_why = build_curved_sweep(mesh, caps, sw);
      auto on_cap = [&](int c, const Vec3 &p) { return std::abs(sw.cap[c].level(p)) < tol; };
      if (curved_why.empty())
        curved_why = check_inner_lines(graph, on_cap, nullptr, ignore_lines, num_inner, num_ignored, ignored_points);
      if (curved_why.empty()) break;
    }
    if (candidates.empty()) curved_why = "no two planar surfaces that all others join";
    if (!curved_why.empty()) not_implemented(graph, why + "; not a curved sweep: " + curved_why);
    curved = true;
  }

  progress.report(0.1, "cap block structure and quad mesh");
  CapGraph cap;
  Extrusion caps[2];
  if (curved) {
    caps[0] = sw.cap[0];
    caps[1] = sw.cap[1];
  } else {
    caps[0] = ex;
    why = extrusion_along(mesh, -ex.d, caps[1]);  // the top cap as the bottom of the reverse sweep
    if (!why.empty()) fail(Status::Internal, "mesh_blocks: the flipped extrusion fails: " + why);
  }
  CapQuadMesh quads;
  // With no line to follow, the section's own layout may have blocks of 3, 5, 6 corners: they
  // are split at their sides' midpoints (every block, to keep shared sides alike).
  const int base =
      choose_base_cap(mesh, graph, caps, reconnect, out.hex_size, max_turn, num_inner, ignored_points, ignore_lines, base_cap,
                      cap, quads);
  if (base == 1) {
    if (curved) flip_curved_sweep(sw);
    else ex = caps[1];
  }

  progress.report(0.6, "sweep");
  int layers = 0;
  std::vector<Vec3> layer, unprojected;
  if (curved) {
    why.clear();
    layer = curved_layers(mesh, sw, quads, out.hex_size, max_turn, progress, layers, unprojected, why);
    if (!why.empty()) not_implemented(graph, why);
  } else {
    layers = clamped_count(std::round(ex.height / out.hex_size), 1);
    layer = straight_layers(mesh, ex, quads, layers, unprojected);
  }
  assemble_sweep(quads, layers, std::move(layer), out);
  restore_folding_projections(unprojected, out);
  out.num_blocks = int(cap.faces.size());
  out.num_ignored_lines = num_ignored;
  out.num_boundary_block_faces = 2 * out.num_blocks + quads.num_outline_sides;

  progress.report(0.9, "hex quality");
  out.min_scaled_jacobian_unsmoothed = std::min(measure_and_untangle(out), quads.min_quality_unsmoothed);
  if (!(out.min_scaled_jacobian > 0))
    reject_blocks("mesh_blocks: the swept hex mesh has inverted hexes (minimum scaled Jacobian " +
                      std::to_string(out.min_scaled_jacobian) + ")",
                  std::move(out));
  progress.report(1.0, "hex mesh");
  return out;
}

}  // namespace

// A smoothed field may stop in a local minimum whose lines fit no sweep (a cylinder with an
// off-centre hole holds six valence-3/valence-5 pairs meeting inside) while the caps admit a
// structure with no singular line at all (the ring's O-grid, a 4-cornered cap's single block).
// That structure is tried when the lines fail; it is checked like any other (4-cornered 2D
// blocks, no folded quad, no inverted hex), and the lines left out are counted. When it fails
// too, the first reason is the one reported.
BlockMeshResult mesh_swept_blocks(const TetMesh &mesh, const SingularityGraph &graph, const Params &params,
                                  double hex_size, const Progress &progress, SweepLines lines, int base_cap) {
  if (lines != SweepLines::FollowThenNone)
    return sweep_blocks(mesh, graph, params, hex_size, progress, lines == SweepLines::None, base_cap);
  try {
    return sweep_blocks(mesh, graph, params, hex_size, progress, false, base_cap);
  } catch (const Error &e) {
    bool has_lines = false;
    for (const GraphLine &l : graph.lines) has_lines = has_lines || l.kind == LineKind::Inner;
    if (e.status() != Status::NotImplemented || !has_lines) throw;
    // The first reason is the one reported: the sweep with no line is the fallback.
    try {
      return sweep_blocks(mesh, graph, params, hex_size, progress, true, base_cap);
    } catch (const Error &f) {
      if (f.status() != Status::NotImplemented) throw;
      throw e;
    }
  }
}

}  // namespace hb
