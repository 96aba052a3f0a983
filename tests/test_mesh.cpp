// The mesh module (src/mesh/): validation statuses, topology counts, boundary features,
// normals/tangents, boundary distance, the spatial grid, and the cost at ~1M tets.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <string>

#include "core/timer.h"
#include "mesh/spatial_grid.h"
#include "mesh/tet_mesh.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"

using namespace hb;
using hbtest::mesh_shape;
using hbtest::structured_box_mesh;

// ------------------------------------------------------------------ helpers

static TetMesh build(const MeshInput &in, double angle = 30.0) {
  Params p;
  p.feature_angle_deg = angle;
  return build_tet_mesh(in, p, Progress());
}

static Status status_of(const MeshInput &in, std::string *message = nullptr) {
  try {
    build(in);
  } catch (const Error &e) {
    if (message) *message = e.what();
    return e.status();
  }
  return Status::Ok;
}

static void expect_status(const MeshInput &in, Status s, const char *in_message) {
  std::string msg;
  const Status got = status_of(in, &msg);
  if (got != s || msg.find(in_message) == std::string::npos)
    print_error("expected status %d with '%s', got %d: %s\n", int(s), in_message, int(got), msg.c_str());
  assert_int_equal(int(got), int(s));
  assert_true(msg.find(in_message) != std::string::npos);
}

// Euler characteristics of the volume (V - E + F - T) and of the boundary surface.
static int volume_euler(const TetMesh &m) {
  return m.num_nodes() - m.num_edges() + m.num_faces() - m.num_tets();
}
static int boundary_euler(const TetMesh &m) {
  std::set<Index> v;
  std::set<Index> e;
  for (size_t i = 0; i < m.boundary_tris.size(); ++i) {
    for (Index x : m.boundary_tris[i]) v.insert(x);
    for (Index x : m.face_edges[size_t(m.boundary_faces[i])]) e.insert(x);
  }
  return int(v.size()) - int(e.size()) + int(m.boundary_tris.size());
}

// Concatenates two meshes, merging nodes with identical coordinates.
static MeshInput merge(const MeshInput &a, const MeshInput &b) {
  MeshInput out;
  std::map<std::array<double, 3>, int64_t> ids;
  auto add = [&](const MeshInput &m) {
    std::vector<int64_t> map(size_t(m.num_nodes()));
    for (int64_t i = 0; i < m.num_nodes(); ++i) {
      const std::array<double, 3> p{m.xyz[size_t(3 * i)], m.xyz[size_t(3 * i + 1)], m.xyz[size_t(3 * i + 2)]};
      auto it = ids.find(p);
      if (it == ids.end()) {
        it = ids.emplace(p, out.num_nodes()).first;
        out.xyz.insert(out.xyz.end(), p.begin(), p.end());
      }
      map[size_t(i)] = it->second;
    }
    for (int64_t v : m.tets) out.tets.push_back(map[size_t(v)]);
  };
  add(a);
  add(b);
  return out;
}

static MeshInput translated(MeshInput m, double dx, double dy, double dz) {
  for (size_t i = 0; i < m.xyz.size(); i += 3) {
    m.xyz[i] += dx;
    m.xyz[i + 1] += dy;
    m.xyz[i + 2] += dz;
  }
  return m;
}

static int count_kind(const TetMesh &m, NodeKind k) {
  return int(std::count(m.node_kind.begin(), m.node_kind.end(), k));
}

static int distinct(const std::vector<int32_t> &tags) {
  return int(std::set<int32_t>(tags.begin(), tags.end()).size());
}

// ------------------------------------------------------------------ topology

static void structured_box_topology_counts(void **) {
  const TetMesh m = build(structured_box_mesh(2, 3, 4, 1, 1, 1));
  assert_int_equal(m.num_nodes(), 3 * 4 * 5);
  assert_int_equal(m.num_tets(), 6 * 24);
  assert_int_equal(m.num_reoriented, 0);
  assert_int_equal(m.num_components, 1);
  assert_int_equal(volume_euler(m), 1);
  assert_int_equal(boundary_euler(m), 2);
  // Each of the 2*(2*3 + 3*4 + 2*4) boundary squares is split into 2 triangles.
  assert_int_equal(int(m.boundary_tris.size()), 2 * 2 * (6 + 12 + 8));
  // Sortedness and the CSR.
  assert_true(std::is_sorted(m.edges.begin(), m.edges.end()));
  assert_true(std::is_sorted(m.faces.begin(), m.faces.end()));
  for (Index v = 0; v < m.num_nodes(); ++v)
    for (Index k = m.node_edge_offsets[size_t(v)]; k < m.node_edge_offsets[size_t(v) + 1]; ++k) {
      const auto &e = m.edges[size_t(m.node_edges[size_t(k)])];
      assert_true(e[0] == v || e[1] == v);
      if (k > m.node_edge_offsets[size_t(v)]) assert_true(m.node_edges[size_t(k)] > m.node_edges[size_t(k) - 1]);
    }
  assert_int_equal(m.node_edge_offsets.back(), 2 * m.num_edges());
  for (Index f = 0; f < m.num_faces(); ++f) {
    const auto &t = m.faces[size_t(f)];
    const auto &fe = m.face_edges[size_t(f)];
    assert_true(m.edges[size_t(fe[0])] == (std::array<Index, 2>{t[0], t[1]}));
    assert_true(m.edges[size_t(fe[1])] == (std::array<Index, 2>{t[1], t[2]}));
    assert_true(m.edges[size_t(fe[2])] == (std::array<Index, 2>{t[0], t[2]}));
    assert_int_equal(m.find_face(t[2], t[0], t[1]), f);
  }
  for (Index t = 0; t < m.num_tets(); ++t)
    for (int k = 0; k < 4; ++k) {
      const Index f = m.tet_faces[size_t(t)][size_t(k)];
      assert_true(m.face_tets[size_t(f)][0] == t || m.face_tets[size_t(f)][1] == t);
      for (Index v : m.faces[size_t(f)]) assert_true(v != m.tets[size_t(t)][size_t(k)]);
    }
  // Outward boundary orientation: the normal points away from the box centre.
  const Vec3 c(0.5, 0.5, 0.5);
  for (const auto &t : m.boundary_tris) {
    const Vec3 n = (m.points[size_t(t[1])] - m.points[size_t(t[0])]).cross(m.points[size_t(t[2])] - m.points[size_t(t[0])]);
    assert_true(n.dot(m.points[size_t(t[0])] - c) > 0);
  }
  assert_true(std::abs(m.bbox_diagonal - std::sqrt(3.0)) < 1e-14);
}

static void gmsh_ball_and_torus_euler(void **) {
  for (const char *name : {"sphere", "box", "notch"}) {
    const TetMesh m = build(mesh_shape(name, 0.15));
    assert_int_equal(volume_euler(m), 1);
    assert_int_equal(boundary_euler(m), 2);
    assert_int_equal(m.num_components, 1);
    assert_int_equal(m.num_reoriented, 0);
  }
  for (const char *name : {"torus", "pipe", "box_hole", "quarter_bend"}) {  // genus 1 solids
    const TetMesh m = build(mesh_shape(name, 0.12));
    assert_int_equal(volume_euler(m), 0);
    assert_int_equal(boundary_euler(m), 0);
  }
}

static void inverted_tets_are_reoriented_and_counted(void **) {
  const MeshInput good = structured_box_mesh(3, 3, 3, 1, 1, 1);
  MeshInput bad = good;
  int flipped = 0;
  for (int64_t t = 0; t < bad.num_tets(); t += 3, ++flipped) std::swap(bad.tets[size_t(4 * t + 2)], bad.tets[size_t(4 * t + 3)]);
  const TetMesh a = build(good), b = build(bad);
  assert_int_equal(b.num_reoriented, flipped);
  assert_int_equal(a.num_reoriented, 0);
  assert_true(a.edges == b.edges && a.faces == b.faces && a.boundary_tris.size() == b.boundary_tris.size());
  for (const auto &q : b.tets) {
    const Vec3 &p0 = b.points[size_t(q[0])];
    assert_true((b.points[size_t(q[1])] - p0).dot((b.points[size_t(q[2])] - p0).cross(b.points[size_t(q[3])] - p0)) > 0);
  }
  assert_int_equal(b.num_surfaces, 6);
}

static void extreme_scales_behave_alike(void **) {
  for (double s : {1e12, 1e-12}) {
    const TetMesh m = build(structured_box_mesh(4, 4, 4, s, s, s));
    assert_int_equal(m.num_reoriented, 0);
    assert_int_equal(volume_euler(m), 1);
    assert_int_equal(m.num_surfaces, 6);
    assert_int_equal(m.num_curves, 12);
    assert_int_equal(m.num_corners, 8);
    assert_true(std::abs(m.mean_edge_length / s - 0.25 * (3 + 3 * std::sqrt(2.0) + std::sqrt(3.0)) / 7) < 0.05);
    const Index centre = 2 + 5 * (2 + 5 * 2);
    assert_true(std::abs(m.boundary_distance[size_t(centre)] / s - 0.5) < 1e-12);
  }
}

static void two_components_are_counted(void **) {
  const MeshInput a = structured_box_mesh(2, 2, 2, 1, 1, 1);
  const TetMesh m = build(merge(a, translated(a, 3, 0, 0)));
  assert_int_equal(m.num_components, 2);
  assert_int_equal(m.num_surfaces, 12);
  assert_int_equal(m.num_curves, 24);
  assert_int_equal(m.num_corners, 16);
  assert_int_equal(volume_euler(m), 2);
}

// ------------------------------------------------------------------ bad input

static void bad_inputs_give_their_status(void **) {
  const MeshInput good = structured_box_mesh(2, 2, 2, 1, 1, 1);
  expect_status(MeshInput(), Status::MeshEmpty, "0 nodes");
  {
    MeshInput m = good;
    m.tets.clear();
    expect_status(m, Status::MeshEmpty, "0 tetrahedra");
  }
  {
    MeshInput m = good;
    m.xyz.pop_back();
    expect_status(m, Status::InvalidArgument, "multiple of 3");
  }
  {
    MeshInput m = good;
    m.xyz[3 * 5 + 1] = std::nan("");
    expect_status(m, Status::MeshNonFinite, "node 5 ");
    m.xyz[3 * 5 + 1] = HUGE_VAL;
    expect_status(m, Status::MeshNonFinite, "node 5 ");
  }
  {
    MeshInput m = good;
    m.tets[4 * 7 + 2] = 27;
    expect_status(m, Status::MeshIndex, "tetrahedron 7 refers to node 27");
    m.tets[4 * 7 + 2] = -1;
    expect_status(m, Status::MeshIndex, "tetrahedron 7 refers to node -1");
  }
  {
    MeshInput m = good;
    m.tets[4 * 9 + 3] = m.tets[4 * 9 + 1];
    expect_status(m, Status::MeshDegenerate, "tetrahedron 9");
  }
  {
    // Four coplanar nodes, at several scales: flat whatever the unit.
    for (double s : {1.0, 1e12, 1e-12}) {
      MeshInput m;
      m.xyz = {0, 0, 0, s, 0, 0, 0, s, 0, s, s, 0, 0, 0, s};
      m.tets = {0, 1, 2, 4, 1, 2, 3, 0};
      expect_status(m, Status::MeshDegenerate, "tetrahedron 1 (1, 2, 3, 0) has zero volume");
      // A genuine but thin tet (relative height 1e-6) is fine: below the face it shares with
      // tet 0, not above it, where the two would overlap (a fold).
      m.xyz[11] = -1e-6 * s;
      assert_int_equal(int(status_of(m)), int(Status::Ok));
    }
  }
}

static void non_manifold_inputs_are_rejected(void **) {
  const MeshInput cube = structured_box_mesh(1, 1, 1, 1, 1, 1);
  expect_status(merge(cube, translated(cube, 1, 1, 0)), Status::MeshNonManifold, "boundary edge");
  expect_status(merge(cube, translated(cube, 1, 1, 1)), Status::MeshNonManifold, "boundary node");
  // Three tets on one face.
  MeshInput m;
  m.xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 1, 0.3, 0.2, 2, 0.2, 0.2, -1};
  m.tets = {0, 1, 2, 3, 0, 1, 2, 4, 0, 2, 1, 5};
  expect_status(m, Status::MeshNonManifold, "face (0, 1, 2) is shared by more than two tetrahedra (0, 1, 2)");
}

static void bad_classifications_are_rejected(void **) {
  const MeshInput good = mesh_shape("box", 0.5);
  assert_int_equal(int(status_of(good)), int(Status::Ok));
  {
    MeshInput m = good;  // open: one boundary face unclassified
    m.tri.resize(m.tri.size() - 3);
    m.tri_tag.pop_back();
    expect_status(m, Status::Classification, "is in no classified triangle");
  }
  {
    MeshInput m = good;  // the same face twice
    std::copy(m.tri.begin(), m.tri.begin() + 3, m.tri.end() - 3);
    expect_status(m, Status::Classification, "classified twice");
  }
  {
    MeshInput m = good;
    m.node_dim.pop_back();
    expect_status(m, Status::Classification, "node dimensions");
  }
  {
    MeshInput m = good;
    m.tri[4] = 1 << 20;
    expect_status(m, Status::Classification, "classified triangle 1 refers to node");
  }
  {
    MeshInput m = good;  // a tet face that is not on the boundary
    const TetMesh t = build(good);
    Index inner = 0;
    while (t.face_tets[size_t(inner)][1] < 0) ++inner;
    for (int k = 0; k < 3; ++k) m.tri[size_t(k)] = t.faces[size_t(inner)][size_t(k)];
    expect_status(m, Status::Classification, "inner face");
  }
  const TetMesh t = build(good);
  {
    MeshInput m = good;  // an inner node claimed by a surface
    Index v = 0;
    while (t.node_kind[size_t(v)] != NodeKind::Inner) ++v;
    m.node_dim[size_t(v)] = 2;
    expect_status(m, Status::Classification, "is not on the boundary");
  }
  {
    MeshInput m = good;  // a boundary node claimed by the volume
    Index v = 0;
    while (t.node_kind[size_t(v)] != NodeKind::Surface) ++v;
    m.node_dim[size_t(v)] = 3;
    expect_status(m, Status::Classification, "is on the boundary");
  }
  {
    MeshInput m = good;  // a curve edge that is not a segment
    m.seg.resize(m.seg.size() - 2);
    m.seg_tag.pop_back();
    expect_status(m, Status::Classification, "in no classified segment");
  }
}

// ------------------------------------------------------------------ features

static void check_box_features(const TetMesh &m) {
  assert_int_equal(m.num_surfaces, 6);
  assert_int_equal(m.num_curves, 12);
  assert_int_equal(m.num_corners, 8);
  assert_int_equal(int(m.corner_nodes.size()), 8);
  for (Index v = 0; v < m.num_nodes(); ++v) {
    const Vec3 &p = m.points[size_t(v)];
    int on_faces = 0;
    for (int k = 0; k < 3; ++k) on_faces += (std::abs(p[k]) < 1e-12 || std::abs(p[k] - 1) < 1e-12) ? 1 : 0;
    const NodeKind expected[4] = {NodeKind::Inner, NodeKind::Surface, NodeKind::Curve, NodeKind::Corner};
    assert_int_equal(int(m.node_kind[size_t(v)]), int(expected[on_faces]));
    if (on_faces == 1) {  // the normal is the face's axis, outward
      const Vec3 &n = m.node_normal[size_t(v)];
      int axis = 0;
      n.cwiseAbs().maxCoeff(&axis);
      assert_true(std::abs(std::abs(n[axis]) - 1) < 1e-12);
      assert_true((n[axis] > 0) == (p[axis] > 0.5));
    }
    if (on_faces == 2) {  // tangent along the free axis, side normals the two face axes
      const Vec3 &t = m.node_tangent[size_t(v)];
      int axis = 0;
      t.cwiseAbs().maxCoeff(&axis);
      assert_true(std::abs(std::abs(t[axis]) - 1) < 1e-12);
      assert_true(std::abs(p[axis]) > 1e-12 && std::abs(p[axis] - 1) > 1e-12);
      const auto &sn = m.node_side_normals[size_t(v)];
      assert_true(std::abs(sn[0].dot(sn[1])) < 1e-12);
      assert_true(std::abs(sn[0].dot(t)) < 1e-12 && std::abs(sn[1].dot(t)) < 1e-12);
      assert_true(std::abs(sn[0].norm() - 1) < 1e-12 && std::abs(sn[1].norm() - 1) < 1e-12);
      // Left side (0) x right side (1) points along the tangent for an outward convex edge.
      assert_true(sn[1].cross(sn[0]).dot(t) > 0.99 || sn[0].cross(sn[1]).dot(t) > 0.99);
    }
  }
}

// Tangents and side normals are consistently oriented along every curve.
static void check_orientation_along_curves(const TetMesh &m) {
  for (Index e = 0; e < m.num_edges(); ++e) {
    const Index c = m.edge_curve[size_t(e)];
    if (c < 0) continue;
    const Index a = m.edges[size_t(e)][0], b = m.edges[size_t(e)][1];
    if (m.node_kind[size_t(a)] != NodeKind::Curve || m.node_kind[size_t(b)] != NodeKind::Curve) continue;
    assert_int_equal(m.node_curve[size_t(a)], c);
    assert_true(m.node_tangent[size_t(a)].dot(m.node_tangent[size_t(b)]) > 0.5);
    assert_true(m.node_side_normals[size_t(a)][0].dot(m.node_side_normals[size_t(b)][0]) > 0.5);
    assert_true(m.node_side_normals[size_t(a)][1].dot(m.node_side_normals[size_t(b)][1]) > 0.5);
  }
}

static void box_features_derived_and_classified(void **) {
  const TetMesh s = build(structured_box_mesh(4, 5, 6, 1, 1, 1));
  check_box_features(s);
  check_orientation_along_curves(s);
  const MeshInput g = mesh_shape("box", 0.2);
  const TetMesh c = build(g);
  check_box_features(c);
  check_orientation_along_curves(c);
  assert_int_equal(distinct(c.surface_cad_tag), 6);
  std::vector<int32_t> tags(c.surface_cad_tag);
  assert_true(std::is_sorted(tags.begin(), tags.end()));
  MeshInput plain = g;
  plain.node_dim.clear();
  plain.node_tag.clear();
  check_box_features(build(plain));
  // Node tags without triangles: surfaces from the nodes' CAD surfaces.
  MeshInput tags_only = g;
  tags_only.tri.clear();
  tags_only.tri_tag.clear();
  const TetMesh t = build(tags_only);
  check_box_features(t);
  assert_true(t.surface_cad_tag == c.surface_cad_tag);
}

// Corner sharpness: every corner of a box is sharp, classified or not (unclassified corners
// come from feature curves meeting at an angle); the rounded box's CAD vertices (the fillets'
// tangent ends, 8 per cap) are none.
static void sharp_corners_are_geometric_corners(void **) {
  auto count_sharp = [](const TetMesh &m) {
    int n = 0;
    for (Index v : m.corner_nodes) n += m.node_sharp_corner[size_t(v)] ? 1 : 0;
    return n;
  };
  const TetMesh box = build(mesh_shape("box", 0.25));
  assert_int_equal(box.num_corners, 8);
  assert_int_equal(count_sharp(box), 8);
  MeshInput plain = mesh_shape("box", 0.25);
  plain.node_dim.clear();
  plain.node_tag.clear();
  assert_int_equal(count_sharp(build(plain)), 8);
  const TetMesh rounded = build(mesh_shape("rounded_box", 0.1));
  assert_int_equal(rounded.num_corners, 16);
  assert_int_equal(count_sharp(rounded), 0);
  // The L-prism's re-entrant edge ends are corners too (three curves, at right angles).
  const TetMesh l = build(mesh_shape("l_prism", 0.2));
  assert_int_equal(count_sharp(l), l.num_corners);
  assert_int_equal(l.num_corners, 12);
}

static void cylinder_normals_and_curves(void **) {
  const MeshInput in = mesh_shape("cylinder", 0.08);
  for (int classified = 0; classified < 2; ++classified) {
    MeshInput m_in = in;
    if (!classified) {
      m_in.node_dim.clear();
      m_in.node_tag.clear();
    }
    const TetMesh m = build(m_in);
    assert_int_equal(m.num_surfaces, 3);
    if (classified) {
      assert_int_equal(m.num_curves, distinct(in.seg_tag));
      assert_int_equal(m.num_curves, 3);  // Gmsh/OCC: two circles and the seam line
      // The seam has the lateral surface on both sides: no feature, its ends are no corners.
      assert_int_equal(m.num_corners, 0);
    } else {
      assert_int_equal(m.num_curves, 2);  // the two circles, closed chains
      assert_int_equal(m.num_corners, 0);
    }
    double worst_lateral = 0, sum_lateral = 0, worst_cap = 0, worst_tangent = 0;
    int lateral = 0, caps = 0, circle = 0, seam = 0;
    for (Index v = 0; v < m.num_nodes(); ++v) {
      const Vec3 &p = m.points[size_t(v)];
      const Vec3 radial = Vec3(p[0], p[1], 0).normalized();
      const bool on_cap = std::abs(p[2]) < 1e-9 || std::abs(p[2] - 1) < 1e-9;
      if (m.node_kind[size_t(v)] == NodeKind::Surface) {
        const Vec3 &n = m.node_normal[size_t(v)];
        if (on_cap) {
          worst_cap = std::max(worst_cap, (n - Vec3(0, 0, p[2] > 0.5 ? 1 : -1)).norm());
          ++caps;
        } else {
          worst_lateral = std::max(worst_lateral, (n - radial).norm());
          sum_lateral += (n - radial).norm();
          ++lateral;
        }
      } else if (m.node_kind[size_t(v)] == NodeKind::Curve && on_cap) {
        const Vec3 &t = m.node_tangent[size_t(v)];
        worst_tangent = std::max(worst_tangent, std::abs(t.dot(radial)) + std::abs(t[2]));
        const auto &sn = m.node_side_normals[size_t(v)];
        const Vec3 axial(0, 0, p[2] > 0.5 ? 1 : -1);
        const double fit = std::min((sn[0] - axial).norm() + (sn[1] - radial).norm(),
                                    (sn[1] - axial).norm() + (sn[0] - radial).norm());
        assert_true(fit < 0.1);
        ++circle;
      } else if (m.node_kind[size_t(v)] == NodeKind::Curve) {  // seam: one surface both sides
        const auto &sn = m.node_side_normals[size_t(v)];
        assert_true((sn[0] - sn[1]).norm() < 1e-15);
        assert_true((sn[0] - radial).norm() < 2e-2);
        assert_true(std::abs(std::abs(m.node_tangent[size_t(v)][2]) - 1) < 1e-9);
        ++seam;
      }
    }
    print_message("cylinder h=0.08 %s: %d lateral, %d cap, %d circle, %d seam nodes; normal error lateral mean %.2e worst %.2e, cap %.2e, tangent %.2e\n",
                  classified ? "classified" : "derived", lateral, caps, circle, seam, sum_lateral / lateral,
                  worst_lateral, worst_cap, worst_tangent);
    // Area-weighted normals of a faceted cylinder: O(h^2) on symmetric fans, O(h) on a few
    // lopsided ones (measured at h = 0.08: mean 2.0e-3, worst 1.9e-2).
    assert_true(sum_lateral / lateral < 5e-3);
    assert_true(worst_lateral < 3e-2);
    assert_true(worst_cap < 1e-12);
    assert_true(worst_tangent < 2e-2);
    assert_int_equal(seam, 0);  // seam nodes are surface nodes for the field
    check_orientation_along_curves(m);
  }
}

struct Expected {
  const char *name;
  int surfaces, curves, corners;
};

static void shape_feature_counts(void **) {
  // Derived counts at the default 30 degrees; classified ones are Gmsh's entity counts.
  const Expected cases[] = {{"l_prism", 8, 18, 12},   {"t_prism", 10, 24, 16}, {"tri_prism", 5, 9, 6},
                            {"pent_prism", 7, 15, 10}, {"rotated_box", 6, 12, 8}, {"sphere", 1, 0, 0},
                            {"pipe", 4, 4, 0},         {"box_hole", 7, 14, 8},  {"torus", 1, 0, 0},
                            {"quarter_bend", 4, 4, 0}, {"notch", 8, 18, 12}};
  for (const auto &c : cases) {
    const MeshInput in = mesh_shape(c.name, 0.1);
    MeshInput plain = in;
    plain.node_dim.clear();
    plain.node_tag.clear();
    const TetMesh d = build(plain), k = build(in);
    print_message("%-12s %7d tets: derived %d/%d/%d, classified %d/%d/%d (surfaces/curves/corners)\n", c.name,
                  d.num_tets(), d.num_surfaces, d.num_curves, d.num_corners, k.num_surfaces, k.num_curves,
                  k.num_corners);
    assert_int_equal(d.num_surfaces, c.surfaces);
    assert_int_equal(d.num_curves, c.curves);
    assert_int_equal(d.num_corners, c.corners);
    assert_int_equal(k.num_surfaces, distinct(in.tri_tag));
    assert_int_equal(k.num_curves, distinct(in.seg_tag));
    int points = 0;
    for (size_t v = 0; v < in.node_dim.size(); ++v) points += in.node_dim[v] == 0 ? 1 : 0;
    // CAD points are corners, except the ends of seams (curved shapes' parametric cuts).
    const bool polyhedral = std::string(c.name).find("prism") != std::string::npos ||
                            std::string(c.name) == "rotated_box";
    if (polyhedral) assert_int_equal(k.num_corners, points);
    else assert_true(k.num_corners <= points);
    check_orientation_along_curves(d);
    check_orientation_along_curves(k);
    assert_int_equal(count_kind(k, NodeKind::Corner), k.num_corners);
  }
}

static void gmsh_output_is_deterministic_and_geo_files_mesh(void **) {
  const MeshInput a = mesh_shape("notch", 0.15), b = mesh_shape("notch", 0.15);
  assert_true(a.xyz == b.xyz && a.tets == b.tets && a.tri == b.tri && a.seg_tag == b.seg_tag);
  const std::string geo = hbtest::shared_dir() + "/data/hexme/s01o_cube.geo";
  const MeshInput c = hbtest::mesh_geo_file(geo, 0.15);
  assert_true(hbtest::mesh_geo_file("/nonexistent.geo", 0.1).xyz.empty());
  if (c.xyz.empty()) {
    print_message("skipped the HexMe part: %s not found\n", geo.c_str());
    return;
  }
  const TetMesh m = build(c);
  print_message("HexMe s01 at h=0.15: %d tets, %d/%d/%d\n", m.num_tets(), m.num_surfaces, m.num_curves,
                m.num_corners);
  assert_int_equal(m.num_surfaces, 6);
  assert_int_equal(m.num_curves, 12);
  assert_int_equal(m.num_corners, 8);
  // h overrides the file's own sizes (0.1 there, lc = 0.5 at the points).
  assert_true(std::abs(m.mean_edge_length - 0.15) < 0.05);
}

static void unused_nodes_are_kept_as_inner(void **) {
  MeshInput in = structured_box_mesh(2, 2, 2, 1, 1, 1);
  in.xyz.insert(in.xyz.end(), {0.5, 0.5, 0.25});
  const TetMesh m = build(in);
  assert_int_equal(m.num_unused_nodes, 1);
  assert_int_equal(int(m.node_kind.back()), int(NodeKind::Inner));
  assert_true(std::abs(m.boundary_distance.back() - 0.25) < 1e-15);
}

static void new_feature_angle_only_redoes_features(void **) {
  TetMesh m = build_topology(mesh_shape("pent_prism", 0.1, false), Progress());
  Params p;
  classify_features(m, MeshInput(), p, Progress());
  assert_int_equal(m.num_surfaces, 7);
  p.feature_angle_deg = 80;  // the 72-degree side edges are no longer sharp
  classify_features(m, MeshInput(), p, Progress());
  assert_int_equal(m.num_surfaces, 3);
  assert_int_equal(m.num_curves, 2);
  assert_int_equal(m.num_corners, 0);
}

// ------------------------------------------------------------------ distance, grid, scale

static void boundary_distance_is_exact_in_a_box(void **) {
  const TetMesh m = build(structured_box_mesh(4, 6, 8, 1, 1.5, 2));
  const Index centre = 2 + 5 * (3 + 7 * 4);
  assert_true(std::abs(m.boundary_distance[size_t(centre)] - 0.5) < 1e-14);
  for (Index v = 0; v < m.num_nodes(); ++v) {
    const Vec3 &p = m.points[size_t(v)];
    const double exact = std::min({p[0], 1 - p[0], p[1], 1.5 - p[1], p[2], 2 - p[2]});
    assert_true(std::abs(m.boundary_distance[size_t(v)] - exact) < 1e-14);
  }
  // A sphere: distance = 0.5 - |p| up to the faceting of the surface.
  const TetMesh s = build(mesh_shape("sphere", 0.1));
  double worst = 0;
  for (Index v = 0; v < s.num_nodes(); ++v)
    worst = std::max(worst, std::abs(s.boundary_distance[size_t(v)] - (0.5 - s.points[size_t(v)].norm())));
  assert_true(worst < 0.01);
}

static void spatial_grid_matches_brute_force(void **) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int flat = 0; flat < 2; ++flat) {
    std::vector<Vec3> pts(3000);
    for (auto &p : pts) p = Vec3(u(rng), u(rng), flat ? 0.0 : 0.3 * u(rng));
    pts[10] = pts[20];  // a duplicate: nearest() must return the smaller index
    const SpatialGrid g(pts);
    assert_int_equal(g.size(), 3000);
    for (int q = 0; q < 300; ++q) {
      const Vec3 c(1.5 * u(rng), 1.5 * u(rng), u(rng));  // some queries outside the box
      const double r = 0.3 * std::abs(u(rng));
      std::vector<Index> brute;
      Index best = -1;
      double best2 = 1e300;
      for (Index i = 0; i < 3000; ++i) {
        const double d2 = (pts[size_t(i)] - c).squaredNorm();
        if (d2 <= r * r) brute.push_back(i);
        if (d2 < best2) best2 = d2, best = i;
      }
      assert_true(g.in_ball(c, r) == brute);
      double d2 = 0;
      assert_int_equal(g.nearest(c, &d2), best);
      assert_true(d2 == best2);
    }
    assert_int_equal(g.nearest(pts[20]), 10);
  }
  const SpatialGrid empty(std::vector<Vec3>{});
  assert_int_equal(empty.nearest(Vec3::Zero()), -1);
}

static void one_million_tets(void **) {
  const int n = 55;  // 6 * 55^3 = 998250 tets
  const MeshInput in = structured_box_mesh(n, n, n, 1, 1, 1);
  Timer t;
  const TetMesh topo = build_topology(in, Progress());
  const double t_topo = t.seconds();
  Timer t2;
  const TetMesh m = build(in);
  const double t_all = t2.seconds();
  print_message("1M tets: %d nodes, %d edges, %d faces, %d tets; build_topology %.2f s, build_tet_mesh %.2f s\n",
                m.num_nodes(), m.num_edges(), m.num_faces(), m.num_tets(), t_topo, t_all);
  assert_int_equal(topo.num_tets(), 6 * n * n * n);
  assert_int_equal(m.num_nodes(), (n + 1) * (n + 1) * (n + 1));
  assert_int_equal(volume_euler(m), 1);
  assert_int_equal(m.num_surfaces, 6);
  assert_int_equal(m.num_curves, 12);
  assert_int_equal(m.num_corners, 8);
  const Index centre = 27 + 56 * (27 + 56 * 27);
  assert_true(std::abs(m.boundary_distance[size_t(centre)] - 27.0 / 55) < 1e-14);
  // Several threads give bit-identical results.
  Params p1;
  p1.num_threads = 1;
  const TetMesh s = build_tet_mesh(in, p1, Progress());
  assert_true(s.edges == m.edges && s.faces == m.faces && s.boundary_distance == m.boundary_distance &&
              s.boundary_tri_surface == m.boundary_tri_surface && s.edge_curve == m.edge_curve);
}

static void progress_is_reported_and_can_cancel(void **) {
  const MeshInput in = structured_box_mesh(3, 3, 3, 1, 1, 1);
  std::vector<double> fractions;
  Progress p([&](int, double f, const char *) { fractions.push_back(f); return true; }, 1);
  build_tet_mesh(in, Params(), p);
  assert_true(fractions.size() >= 8);
  assert_true(std::is_sorted(fractions.begin(), fractions.end()));
  assert_true(fractions.back() == 1.0);
  Progress stop([](int, double f, const char *) { return f < 0.5; }, 1);
  Status s = Status::Ok;
  try {
    build_tet_mesh(in, Params(), stop);
  } catch (const Error &e) {
    s = e.status();
  }
  assert_int_equal(int(s), int(Status::Cancelled));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(structured_box_topology_counts),
      cmocka_unit_test(gmsh_ball_and_torus_euler),
      cmocka_unit_test(inverted_tets_are_reoriented_and_counted),
      cmocka_unit_test(extreme_scales_behave_alike),
      cmocka_unit_test(two_components_are_counted),
      cmocka_unit_test(bad_inputs_give_their_status),
      cmocka_unit_test(non_manifold_inputs_are_rejected),
      cmocka_unit_test(bad_classifications_are_rejected),
      cmocka_unit_test(box_features_derived_and_classified),
      cmocka_unit_test(cylinder_normals_and_curves),
      cmocka_unit_test(sharp_corners_are_geometric_corners),
      cmocka_unit_test(shape_feature_counts),
      cmocka_unit_test(new_feature_angle_only_redoes_features),
      cmocka_unit_test(gmsh_output_is_deterministic_and_geo_files_mesh),
      cmocka_unit_test(unused_nodes_are_kept_as_inner),
      cmocka_unit_test(boundary_distance_is_exact_in_a_box),
      cmocka_unit_test(spatial_grid_matches_brute_force),
      cmocka_unit_test(progress_is_reported_and_can_cancel),
      cmocka_unit_test(one_million_tets),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
