#include "blocks/methods/stepped/stepped_blocks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "blocks/hexing/curvature_intervals.h"
#include "blocks/hexing/hex_quality.h"
#include "blocks/hexing/hex_untangle.h"
#include "blocks/hexing/projection_restore.h"
#include "blocks/methods/stepped/stepped_extrusion.h"
#include "blocks/methods/stepped/stepped_overlay.h"
#include "blocks/hexing/sweep_projector.h"
#include "blocks/planar/sweep_quads.h"
#include "core/checked_size.h"
#include "core/clamped_count.h"
#include "core/error.h"
#include "graph/boundary_lines.h"

namespace hb {

namespace {

constexpr const char *kSmallHexSize = "the hex size is too small for this part: choose a larger one";

[[noreturn]] void refuse(const std::string &why) { fail(Status::NotImplemented, "stepped extrusion: " + why); }

// Per quad-mesh node and slab: used by a quad of the slab, on the slab's outline, at one of
// its outline's corners.
struct NodeSlab {
  std::vector<std::vector<char>> used, outline, sharp;
};

NodeSlab node_slabs(const SteppedExtrusion &ex, const SteppedLayout &lay, const CapQuadMesh &quads, double tol) {
  const size_t slabs = ex.sections.size(), nq = quads.nodes.size();
  NodeSlab ns;
  ns.used.assign(slabs, std::vector<char>(nq, 0));
  ns.outline = ns.sharp = ns.used;
  for (size_t f = 0; f < quads.quads.size(); ++f)
    for (size_t s = 0; s < slabs; ++s)
      if (lay.in_slab[size_t(quads.quad_face[f])][s])
        for (int q : quads.quads[f]) ns.used[s][size_t(q)] = 1;
  for (size_t s = 0; s < slabs; ++s)
    for (size_t q = 0; q < nq; ++q) {
      if (!ns.used[s][q] || !quads.on_outline[q]) continue;
      ns.outline[s][q] = distance_to_loops(ex.sections[s], quads.nodes[q]) < tol + 0.1 * ex.max_segment[s];
      for (const Vec2 &c : lay.slab_corners[s]) ns.sharp[s][q] = ns.sharp[s][q] || (c - quads.nodes[q]).norm() < tol;
      ns.sharp[s][q] = ns.sharp[s][q] && ns.outline[s][q];
    }
  return ns;
}

// The class of a node at a level between slabs lo and hi (-1: none), from the slabs that use it:
// on the planar face there where one section holds it, on a curve where one side surface ends.
HexNodeClass level_class(const NodeSlab &ns, int lo, int hi, size_t q, bool on_side) {
  int outlines = 0, sharps = 0;
  bool in[2] = {false, false};
  for (int k = 0; k < 2; ++k) {
    const int s = k ? hi : lo;
    if (s < 0 || !ns.used[size_t(s)][q]) continue;
    in[k] = true;
    outlines += ns.outline[size_t(s)][q];
    sharps += ns.sharp[size_t(s)][q];
  }
  if (outlines == 0) return in[0] && in[1] ? (on_side ? HexNodeClass::BlockFace : HexNodeClass::BlockInterior)
                                           : HexNodeClass::Surface;
  if (outlines == 2) return sharps == 2 ? HexNodeClass::Curve : sharps == 1 ? HexNodeClass::Corner : HexNodeClass::Surface;
  return sharps ? HexNodeClass::Corner : HexNodeClass::Curve;
}

// The extrusion's hex nodes: per layer k of the stack (first[s]: slab s's first layer) and
// quad-mesh node q used by a slab there, id[k * nq + q]; unprojected: where the extrusion put
// each, before the side projection.
struct SteppedNodes {
  std::vector<Index> id;
  std::vector<Vec3> unprojected;
};

// The class of an extruded node: at a level between slabs (lo != hi) from both; inside a slab
// from its outline and corners.
HexNodeClass extruded_class(const NodeSlab &ns, const CapQuadMesh &quads, int lo, int hi, size_t q) {
  if (lo != hi) return level_class(ns, lo, hi, q, quads.on_side[q]);
  if (ns.outline[size_t(lo)][q]) return ns.sharp[size_t(lo)][q] ? HexNodeClass::Curve : HexNodeClass::Surface;
  return quads.on_side[q] ? HexNodeClass::BlockFace : HexNodeClass::BlockInterior;
}

SteppedNodes extrude_nodes(const TetMesh &mesh, const SteppedExtrusion &ex, const CapQuadMesh &quads,
                           const NodeSlab &ns, const std::vector<int> &first, BlockMeshResult &out) {
  const size_t slabs = ex.sections.size(), nq = quads.nodes.size();
  const int layers = first[slabs];
  const SideProjector side(mesh, ex.lateral_tris);
  SteppedNodes sn;
  sn.id.assign(checked_size({layers + 1, int64_t(nq)}, 3 * sizeof(Vec3) + 9 * sizeof(Index),
                            "the stepped mesh's nodes (layers x cap nodes)", kSmallHexSize),
               -1);
  size_t s_of = 0;
  for (int k = 0; k <= layers; ++k) {
    while (s_of + 1 < slabs && k >= first[s_of + 1]) ++s_of;
    // Slabs below and above layer k (the same one inside a slab).
    const int hi = k < layers ? int(s_of) : -1;
    const int lo = k == first[s_of] ? int(s_of) - 1 : int(s_of);
    const size_t ws = k == layers ? slabs - 1 : s_of;
    const double w = k == layers ? ex.frame.height
                                 : ex.levels[ws] + (ex.levels[ws + 1] - ex.levels[ws]) * (k - first[ws]) /
                                                       double(first[ws + 1] - first[ws]);
    for (size_t q = 0; q < nq; ++q) {
      const bool use_lo = lo >= 0 && ns.used[size_t(lo)][q], use_hi = hi >= 0 && ns.used[size_t(hi)][q];
      if (!use_lo && !use_hi) continue;
      Vec3 p = ex.frame.to3d(quads.nodes[q], w);
      sn.unprojected.push_back(p);
      const bool on_outline = (use_lo && ns.outline[size_t(lo)][q]) || (use_hi && ns.outline[size_t(hi)][q]);
      const bool sharp = (use_lo && ns.sharp[size_t(lo)][q]) || (use_hi && ns.sharp[size_t(hi)][q]);
      // The outline polygon cuts a curved side by its sagitta; prism edges are straight along d.
      // At a level the nearest point of the facets may lie off the level's plane (beside a
      // facet's corner, or on a facet just below a shoulder): back on it, the cap or the step's
      // face (a shaft's shoulder) stays planar, within round-off of the side (nearly parallel
      // to d).
      if (on_outline && !sharp) {
        p = side.onto_surface(p);
        if (lo != hi) p += (w - ex.frame.level(p)) * ex.frame.d;
      }
      sn.id[size_t(k) * nq + q] = Index(out.nodes.size());
      out.nodes.push_back(p);
      out.node_param.emplace_back(quads.nodes[q].x(), quads.nodes[q].y(), w);
      out.node_class.push_back(extruded_class(ns, quads, lo, hi, q));
    }
  }
  return sn;
}

// Blocks: a 2D block times a slab whose section holds it (block[f][s], -1: none); their hexes
// and corners. The quads all turn one way (counter-clockwise about d): one orientation for
// every hex, the one that makes the total volume positive (as the plain sweep decides it).
std::vector<std::vector<int>> stepped_hexes(const SteppedExtrusion &ex, const SteppedLayout &lay,
                                            const CapQuadMesh &quads, const std::vector<int> &first,
                                            const SteppedNodes &sn, BlockMeshResult &out) {
  const size_t slabs = ex.sections.size(), nq = quads.nodes.size(), nf = lay.graph.faces.size();
  std::vector<std::vector<int>> block(nf, std::vector<int>(slabs, -1));
  for (size_t f = 0; f < nf; ++f)
    for (size_t s = 0; s < slabs; ++s)
      if (lay.in_slab[f][s]) block[f][s] = out.num_blocks++;
  auto node = [&](int k, int q) {
    const Index v = sn.id[size_t(k) * nq + size_t(q)];
    if (v < 0) fail(Status::Internal, "mesh_stepped_blocks: a hex node was not made");
    return v;
  };
  for (size_t s = 0; s < slabs; ++s)
    for (size_t f = 0; f < quads.quads.size(); ++f) {
      const int b = block[size_t(quads.quad_face[f])][s];
      if (b < 0) continue;
      for (int k = first[s]; k < first[s + 1]; ++k) {
        std::array<Index, 8> h;
        for (int c = 0; c < 4; ++c) {
          h[size_t(c)] = node(k, quads.quads[f][size_t(c)]);
          h[size_t(c + 4)] = node(k + 1, quads.quads[f][size_t(c)]);
        }
        out.hexes.push_back(h);
        out.hex_block.push_back(b);
      }
    }
  out.block_corners.resize(size_t(out.num_blocks));
  for (size_t f = 0; f < nf; ++f)
    for (size_t s = 0; s < slabs; ++s) {
      if (block[f][s] < 0) continue;
      auto &c = out.block_corners[size_t(block[f][s])];
      for (int k = 0; k < 4; ++k) {
        c[size_t(k)] = node(first[s], quads.face_corners[f][size_t(k)]);
        c[size_t(k + 4)] = node(first[s + 1], quads.face_corners[f][size_t(k)]);
      }
    }
  double volume = 0;
  for (const auto &h : out.hexes) {
    const Vec3 &o = out.nodes[size_t(h[0])];
    volume += (out.nodes[size_t(h[1])] - o).cross(out.nodes[size_t(h[3])] - o).dot(out.nodes[size_t(h[4])] - o);
  }
  if (volume < 0) {
    for (auto *list : {&out.hexes, &out.block_corners})
      for (auto &h : *list) {
        std::swap(h[1], h[3]);
        std::swap(h[5], h[7]);
      }
  }
  return block;
}

// Block faces: between slabs where a 2D block continues, and between two 2D blocks sharing a
// side within a slab; the rest of the 6 per block are on the boundary.
void count_stepped_block_faces(const SteppedLayout &lay, const std::vector<std::vector<int>> &block, BlockMeshResult &out) {
  const size_t nf = lay.graph.faces.size(), slabs = block.empty() ? 0 : block[0].size();
  std::map<int, std::vector<int>> edge_faces;
  for (size_t f = 0; f < nf; ++f)
    for (int h : lay.graph.faces[f].half_edges) edge_faces[h / 2].push_back(int(f));
  int inner = 0;
  for (size_t f = 0; f < nf; ++f)
    for (size_t s = 0; s + 1 < slabs; ++s) inner += block[f][s] >= 0 && block[f][s + 1] >= 0;
  for (const auto &kv : edge_faces)
    if (kv.second.size() == 2)
      for (size_t s = 0; s < slabs; ++s)
        inner += block[size_t(kv.second[0])][s] >= 0 && block[size_t(kv.second[1])][s] >= 0;
  out.num_inner_block_faces = inner;
  out.num_boundary_block_faces = 6 * out.num_blocks - 2 * inner;
  out.num_planes = {{0, 0, 0}};
}

}  // namespace

BlockMeshResult mesh_stepped_blocks(const TetMesh &mesh, const Params &params, double hex_size,
                                    const Progress &progress) {
  if (mesh.num_components != 1) refuse("the mesh has " + std::to_string(mesh.num_components) + " connected components");
  BlockMeshResult out;
  out.hex_size = hex_size;
  const double tol = 1e-3 * mesh.bbox_diagonal;
  progress.report(0.0, "stepped extrusion");
  SteppedExtrusion ex;
  std::string why = detect_stepped_extrusion(mesh, ex);
  if (!why.empty()) fail(Status::NotImplemented, why);
  const size_t slabs = ex.sections.size();
  char axis[128];
  std::snprintf(axis, sizeof axis, "along (%.3f, %.3f, %.3f) with %zu slabs: ", ex.frame.d.x(), ex.frame.d.y(),
                ex.frame.d.z(), slabs);

  progress.report(0.1, "overlay block structure and quad mesh");
  SteppedLayout lay;
  why = build_stepped_layout(ex, tol, lay);
  if (!why.empty()) refuse(axis + why);
  CapQuadMesh quads;
  why = build_cap_quads(lay.graph, out.hex_size, max_turn_per_interval(params), quads);
  if (!why.empty()) refuse(axis + why);
  if (!(quads.min_quality > 0)) refuse(axis + std::string("the quad mesh of the overlay folds"));

  // Layers: per slab from its height, at least one; layer k of the whole stack at level w(k),
  // the step levels exact.
  progress.report(0.6, "extrusion");
  std::vector<int> first(slabs + 1, 0);
  for (size_t s = 0; s < slabs; ++s)
    // Each slab's count is at most kMaxCount, their sum is checked before it becomes an int.
    first[s + 1] = int(checked_size({int64_t(first[s]) + clamped_count(std::round((ex.levels[s + 1] - ex.levels[s]) / out.hex_size), 1)},
                                    1, "the stepped mesh's layers", kSmallHexSize));
  const NodeSlab ns = node_slabs(ex, lay, quads, tol);
  const SteppedNodes sn = extrude_nodes(mesh, ex, quads, ns, first, out);
  count_stepped_block_faces(lay, stepped_hexes(ex, lay, quads, first, sn, out), out);

  // As in the sweeps: a hex that the side projection folds keeps its nodes where the extrusion
  // put them (within a sagitta of the side).
  restore_folding_projections(sn.unprojected, out);

  progress.report(0.9, "hex quality");
  out.min_scaled_jacobian_unsmoothed =
      std::min(measure_and_untangle(out), quads.min_quality_unsmoothed);
  if (!(out.min_scaled_jacobian > 0))
    refuse(axis + std::string("the extruded hex mesh has inverted hexes (minimum scaled Jacobian ") +
           std::to_string(out.min_scaled_jacobian) + ")");
  progress.report(1.0, "hex mesh");
  return out;
}

}  // namespace hb
