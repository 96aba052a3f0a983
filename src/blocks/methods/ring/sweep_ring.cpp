#include "blocks/methods/ring/sweep_ring.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>

#include "blocks/hexing/hex_quality.h"
#include "blocks/hexing/hex_untangle.h"
#include "blocks/methods/ring/ring_cut.h"
#include "blocks/methods/sweep/sweep_blocks.h"
#include "blocks/methods/sweep/sweep_harmonic.h"
#include "blocks/hexing/sweep_projector.h"
#include "blocks/structure/blocks_error.h"
#include "core/error.h"
#include "graph/boundary_lines.h"
#include "smooth/smooth_field.h"

namespace hb {

namespace {

[[noreturn]] void not_a_ring(const std::string &why) {
  fail(Status::NotImplemented, "not a closed ring sweep: " + why);
}

// The stages run again on the cut tets report into [from, to] of this stage's progress, so that
// the user can still cancel; the fraction only grows (their own phases each restart from 0).
Progress sub_progress(const Progress &outer, double from, double to) {
  auto reached = std::make_shared<double>(from);
  return Progress(
      [&outer, from, to, reached](int, double f, const char *message) {
        *reached = std::max(*reached, from + (to - from) * std::clamp(f, 0.0, 1.0));
        outer.report(*reached, message);
        return true;
      },
      0);
}

// The frames on the cut tets: the boundary ones constrained by the cut's surfaces (the caps are
// new surfaces), the inner ones the given field's at the node they come from; smoothed again.
FrameField cut_frames(const TetMesh &cut, const RingCut &rc, const FrameField &field, const Params &params,
                      const Progress &init_progress, const Progress &smooth_progress) {
  FrameField init = init_field(cut, params, init_progress);
  for (size_t v = 0; v < init.size(); ++v)
    if (cut.node_kind[v] == NodeKind::Inner) init[v] = field[size_t(rc.source_node[v])];
  return smooth_field(cut, init, params, smooth_progress).frames;
}

// Closes the sweep of the cut ring: its last layer lies on the first (the two sides of the
// cut). The sweep's nodes are layer by layer (layer k has parameter w = k / layers), so layer
// 0 is the first nq nodes. Nodes moved by the closing go back onto the ring's boundary.
BlockMeshResult close_ring(const TetMesh &mesh, const BlockMeshResult &s) {
  size_t nq = 0;
  while (nq < s.node_param.size() && s.node_param[nq].z() == 0.0) ++nq;
  if (nq == 0 || s.nodes.size() % nq != 0) fail(Status::Internal, "mesh_blocks: the ring's sweep has no layers");
  const int layers = int(s.nodes.size() / nq) - 1;
  if (layers < kRingSegments)
    not_a_ring("the ring holds " + std::to_string(layers) + " hex layers, fewer than its " +
               std::to_string(kRingSegments) + " segments");
  const size_t last = size_t(layers) * nq;
  double worst = 0;
  for (size_t q = 0; q < nq; ++q) worst = std::max(worst, (s.nodes[q] - s.nodes[last + q]).norm());
  // Within a hex, node q came back to its own place (the cap's block structure is the same on
  // both sides); spread over the layers, that is a shear of a hex over the whole loop.
  if (worst > s.hex_size)
    not_a_ring("the sweep around the ring does not close: a streamline returns " + std::to_string(worst / s.hex_size) +
               " hex sizes away from where it started");

  BlockMeshResult out = s;
  out.nodes.resize(last);
  out.node_param.resize(last);
  out.node_class.resize(last);
  // What each streamline misses, spread over the layers.
  for (int k = 1; k < layers; ++k)
    for (size_t q = 0; q < nq; ++q)
      out.nodes[size_t(k) * nq + q] += (double(k) / layers) * (s.nodes[q] - s.nodes[last + q]);
  // The caps are inside now; the segment ends are block faces.
  for (size_t q = 0; q < nq; ++q) {
    HexNodeClass &c = out.node_class[q];
    c = c == HexNodeClass::Corner ? HexNodeClass::Curve
        : c == HexNodeClass::Curve ? HexNodeClass::Surface
                                   : HexNodeClass::BlockFace;
  }
  // The first layer too: the cut moved the ring's nodes near its plane onto it, off the ring's
  // boundary (by up to a thousandth of the ring's size on a tube 2-3 tets across).
  std::vector<Index> boundary(mesh.boundary_tris.size());
  std::iota(boundary.begin(), boundary.end(), Index(0));
  const SideProjector side(mesh, boundary);
  for (size_t v = 0; v < last; ++v) {
    if (out.node_class[v] == HexNodeClass::Surface) out.nodes[v] = side.onto_surface(out.nodes[v]);
    if (out.node_class[v] == HexNodeClass::Curve) out.nodes[v] = side.onto_curve(out.nodes[v]);
  }
  std::vector<int> cut_layer(size_t(kRingSegments) + 1);
  for (int j = 0; j <= kRingSegments; ++j) cut_layer[size_t(j)] = int(std::lround(double(j) * layers / kRingSegments));
  for (int j = 1; j < kRingSegments; ++j)
    for (size_t q = 0; q < nq; ++q) {
      HexNodeClass &c = out.node_class[size_t(cut_layer[size_t(j)]) * nq + q];
      if (c == HexNodeClass::BlockInterior) c = HexNodeClass::BlockFace;
    }

  const int blocks2d = s.num_blocks;
  auto segment = [&](int k) {
    int j = 0;
    while (j + 1 < kRingSegments && k >= cut_layer[size_t(j + 1)]) ++j;
    return j;
  };
  for (size_t h = 0; h < out.hexes.size(); ++h) {
    auto &hex = out.hexes[h];
    const int k = int(*std::min_element(hex.begin(), hex.end()) / Index(nq));
    for (Index &v : hex)
      if (size_t(v) >= last) v -= Index(last);
    out.hex_block[h] = s.hex_block[h] + blocks2d * segment(k);
  }
  out.block_corners.clear();
  for (int j = 0; j < kRingSegments; ++j)
    for (int b = 0; b < blocks2d; ++b) {
      const auto &c = s.block_corners[size_t(b)];
      std::array<Index, 8> n;
      for (int i = 0; i < 4; ++i) {
        n[size_t(i)] = c[size_t(i)] + Index(size_t(cut_layer[size_t(j)]) * nq);
        n[size_t(i + 4)] = Index((size_t(c[size_t(i + 4)]) - last + size_t(cut_layer[size_t(j + 1)]) * nq) % last);
      }
      out.block_corners.push_back(n);
    }
  out.num_blocks = kRingSegments * blocks2d;
  const int outline_sides = s.num_boundary_block_faces - 2 * blocks2d;
  out.num_inner_block_faces = kRingSegments * (s.num_inner_block_faces + blocks2d);
  out.num_boundary_block_faces = kRingSegments * outline_sides;
  out.min_scaled_jacobian_unsmoothed =
      std::min(measure_and_untangle(out), s.min_scaled_jacobian_unsmoothed);
  if (!(out.min_scaled_jacobian > 0))
    reject_blocks("mesh_blocks: the closed ring has inverted hexes (minimum scaled Jacobian " +
                      std::to_string(out.min_scaled_jacobian) + ")",
                  std::move(out));
  return out;
}

// The two caps of the cut ring lie on one plane, so the cap graph (which finds what lies on
// a cap by its position) would see both caps' singular points and separatrices on top of each
// other. The sweep is built from one side of the cut: the points on the other side (the copies)
// no longer count as boundary points, and the separatrices that touch them are dropped.
SingularityGraph one_side_of_cut(const TetMesh &cut, const RingCut &rc, SingularityGraph graph) {
  std::vector<char> copy_surface(size_t(cut.num_surfaces), 0);
  for (size_t t = 0; t < cut.boundary_tris.size(); ++t) {
    bool copies = true;
    for (Index v : cut.boundary_tris[t]) copies = copies && rc.twin[size_t(v)] >= 0 && rc.twin[size_t(v)] < v;
    if (copies) copy_surface[size_t(cut.boundary_tri_surface[t])] = 1;
  }
  std::vector<Index> surface_of_face(cut.faces.size(), -1);
  for (size_t t = 0; t < cut.boundary_faces.size(); ++t)
    surface_of_face[size_t(cut.boundary_faces[t])] = cut.boundary_tri_surface[t];
  std::vector<char> hidden(graph.points.size(), 0);
  for (size_t p = 0; p < graph.points.size(); ++p) {
    GraphPoint &gp = graph.points[p];
    if (gp.kind != PointKind::Boundary || gp.face < 0) continue;
    const Index s = surface_of_face[size_t(gp.face)];
    if (s >= 0 && copy_surface[size_t(s)]) {
      hidden[p] = 1;
      gp.kind = PointKind::Inner;
    }
  }
  std::vector<GraphLine> kept;
  for (GraphLine &l : graph.lines) {
    const bool touches = (l.end[0] >= 0 && hidden[size_t(l.end[0])]) || (l.end[1] >= 0 && hidden[size_t(l.end[1])]);
    if (l.kind == LineKind::Boundary && touches) continue;
    kept.push_back(std::move(l));
  }
  graph.lines = std::move(kept);
  return graph;
}

TetMesh cut_open(const TetMesh &mesh, const Vec3 &origin, const Vec3 &normal, const Params &params, RingCut &rc) {
  const std::string why = cut_ring(mesh, origin, normal, rc);
  if (!why.empty()) not_a_ring(why);
  TetMesh cut;
  try {
    cut = build_tet_mesh(rc.input, params, Progress());
  } catch (const Error &e) {
    not_a_ring(std::string("the ring cut open is no valid tet mesh: ") + e.what());
  }
  if (cut.num_components != 1) not_a_ring("its section separates the domain");
  return cut;
}

// Where to cut. The ring cut open along the first plane has a harmonic coordinate t, whose level
// sets away from that cut are cross-sections of the ring (levels of its periodic angle, the
// first cut's tilt faded); each level set's best-fitting plane (through the points where it
// crosses the mesh edges) is a candidate section. The field decides among them: a cut through a
// point where its singular lines meet or touch the boundary keeps that point on a cap, which no
// sweep follows, so the sections farthest from the graph's inner and boundary points come first.
struct Section {
  Vec3 origin, normal;
  double clearance = 1e300;
};

std::vector<Section> candidate_sections(const TetMesh &mesh, const SingularityGraph &graph, const Params &params,
                                        const Section &rough) {
  std::vector<Section> out;
  RingCut rc;
  const TetMesh cut = cut_open(mesh, rough.origin, rough.normal, params, rc);
  const auto caps = sweep_cap_candidates(cut);
  CurvedSweep sw;
  if (caps.empty() || !build_curved_sweep(cut, caps[0], sw).empty()) return {rough};  // the sweep will say why
  for (double level : {0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875, 0.0}) {
    std::vector<Vec3> points;
    for (const auto &e : cut.edges) {
      const double a = sw.t[size_t(e[0])] - level, b = sw.t[size_t(e[1])] - level;
      if (level == 0.0) {
        if (a == 0.0) points.push_back(cut.points[size_t(e[0])]);
        continue;
      }
      if ((a < 0) == (b < 0)) continue;
      const double f = a / (a - b);
      points.push_back((1 - f) * cut.points[size_t(e[0])] + f * cut.points[size_t(e[1])]);
    }
    if (points.size() < 3) continue;
    Section sec = rough;
    if (level > 0) {
      sec.origin = Vec3::Zero();
      for (const Vec3 &p : points) sec.origin += p / double(points.size());
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (const Vec3 &p : points) cov += (p - sec.origin) * (p - sec.origin).transpose();
      sec.normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0).normalized();
    }
    for (const GraphPoint &gp : graph.points)
      if (gp.kind == PointKind::Inner || gp.kind == PointKind::Boundary)
        for (const Vec3 &p : points) sec.clearance = std::min(sec.clearance, (p - gp.position).norm());
    out.push_back(sec);
  }
  std::stable_sort(out.begin(), out.end(), [](const Section &a, const Section &b) { return a.clearance > b.clearance; });
  return out;
}

// The ring cut open along one section, swept following the re-smoothed field's lines, closed;
// progress in [from, to].
BlockMeshResult sweep_cut_ring(const TetMesh &mesh, const FrameField &field, const Params &params, double hex_size,
                               const Progress &progress, double from, double to, const Section &section) {
  auto at = [&](double a) { return from + a * (to - from); };
  RingCut rc;
  const TetMesh cut = cut_open(mesh, section.origin, section.normal, params, rc);
  const FrameField frames = cut_frames(cut, rc, field, params, sub_progress(progress, at(0.0), at(0.1)),
                                       sub_progress(progress, at(0.1), at(0.5)));
  const SingularityGraph graph =
      one_side_of_cut(cut, rc, extract_graph(cut, frames, params, sub_progress(progress, at(0.5), at(0.6))));
  // The hex size of the ring, not of its cut (whose split tets are smaller).
  return close_ring(mesh, mesh_swept_blocks(cut, graph, params, hex_size, sub_progress(progress, at(0.6), at(1.0)),
                                            SweepLines::Follow));
}

// The ring cut open along one section, its section's own layout (from the cut's geometry: the
// O-grid of a disc, the cuts of an annulus, the corners of a polygon) swept round and closed.
// No field on the cut (nothing to smooth): every inner line of the ring's field is ignored, and
// counted. The two sides of the cut carry the same layout, their quad meshes tie up to
// round-off, yet sweeping round one way or the other closes differently (torus at 0.1: SJ min
// 0.62 one way, 0.54 the other): both ways are swept and the better closed ring kept.
BlockMeshResult sweep_section_layout(const TetMesh &mesh, const SingularityGraph &graph, const Params &params,
                                     double hex_size, const Progress &progress, double from, double to,
                                     const Section &section) {
  RingCut rc;
  const TetMesh cut = cut_open(mesh, section.origin, section.normal, params, rc);
  SingularityGraph no_lines;
  no_lines.num_singular_faces = graph.num_singular_faces;
  BlockMeshResult best;
  std::string why;
  bool found = false;
  for (int base = 0; base < 2; ++base) {
    try {
      const double mid = 0.5 * (from + to);
      BlockMeshResult r = close_ring(mesh, mesh_swept_blocks(cut, no_lines, params, hex_size,
                                                             sub_progress(progress, base ? mid : from, base ? to : mid),
                                                             SweepLines::None, base));
      if (!found || r.min_scaled_jacobian > best.min_scaled_jacobian) best = std::move(r);
      found = true;
    } catch (const Error &e) {
      if (e.status() != Status::NotImplemented && e.status() != Status::Blocks) throw;
      if (why.empty()) why = e.what();
    }
  }
  if (!found) not_a_ring(why);
  for (const GraphLine &l : graph.lines) best.num_ignored_lines += l.kind == LineKind::Inner ? 1 : 0;
  return best;
}

}  // namespace

// The field's lines are followed where they fit a sweep at some section (the structure the
// field chose); only when they fit at none is the section's own layout swept (a coarse tube
// whose re-smoothed field has lines across it, an oval whose lines meet inside). Each attempt
// tries the sections in turn; the reasons of every one are reported when all fail.
BlockMeshResult mesh_ring_blocks(const TetMesh &mesh, const FrameField &field, const SingularityGraph &graph,
                                 const Params &params, double hex_size, const Progress &progress) {
  if (!is_ring(mesh)) not_a_ring("a piece of the boundary is no closed surface of genus 1");
  Section rough;
  const std::string why = rough_section(mesh, rough.origin, rough.normal);
  if (!why.empty()) not_a_ring(why);
  const std::vector<Section> sections = candidate_sections(mesh, graph, params, rough);
  progress.report(0.05, "ring sections");
  std::string reasons;
  const size_t tries = std::min<size_t>(sections.size(), kRingSectionsTried);
  // Progress: the line-following sweeps in [0.05, 0.8] (each re-smooths a field), the
  // section layouts, cheaper, in [0.8, 1].
  for (int layout = 0; layout < 2; ++layout)
    for (size_t i = 0; i < tries; ++i) {
      const double lo = layout ? 0.8 : 0.05, hi = layout ? 1.0 : 0.8;
      const double from = lo + (hi - lo) * double(i) / double(tries), to = lo + (hi - lo) * double(i + 1) / double(tries);
      try {
        return layout ? sweep_section_layout(mesh, graph, params, hex_size, progress, from, to, sections[i])
                      : sweep_cut_ring(mesh, field, params, hex_size, progress, from, to, sections[i]);
      } catch (const Error &e) {
        // A section whose ring is refused (Status::Blocks) is only a bad cut: the next one may
        // do. Its rejected structure goes with it; if no section does, the ring is
        // NotImplemented and the methods after the ring sweep are tried, so no rejected ring
        // ever reaches the user.
        if (e.status() != Status::NotImplemented && e.status() != Status::Blocks) throw;
        reasons += std::string(reasons.empty() ? "" : "; ") + (layout ? "its section's own layout" : "the lines") +
                   " cut open at section " + std::to_string(i + 1) + ": " + e.what();
      }
    }
  not_a_ring(reasons);
}

}  // namespace hb
