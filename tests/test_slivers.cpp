// Zero-volume slivers in the input (Gmsh leaves a flat tet on a planar boundary patch now and
// then): one between two boundary faces is removed, its classified triangles pass their surface
// to the faces it exposed, and the whole pipeline still makes a valid hex mesh of the right
// volume; a flat tet that cannot be removed keeps the clear refusal.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "mesh/tet_mesh.h"
#include "hex_checks.h"
#include "pipeline_run.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using hb::Index;

namespace {

// Two classified boundary triangles (a, b, c) and (a, c, d) of one planar surface: the sliver
// (a, b, c, d) glued on them makes (a, b, d) and (b, c, d) the boundary there, as Gmsh's mesh
// with that sliver would have it. Returns the sliver's tet number.
int64_t glue_sliver(hb::MeshInput &in) {
  std::map<std::array<int64_t, 2>, size_t> first_with_edge;
  const size_t nt = in.tri_tag.size();
  for (size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      int64_t p = in.tri[3 * t + size_t(k)], q = in.tri[3 * t + size_t((k + 1) % 3)];
      auto it = first_with_edge.find({std::min(p, q), std::max(p, q)});
      if (it == first_with_edge.end()) {
        first_with_edge[{std::min(p, q), std::max(p, q)}] = t;
        continue;
      }
      const size_t u = it->second;
      if (in.tri_tag[u] != in.tri_tag[t]) continue;
      auto other = [&](size_t tri) {
        for (int j = 0; j < 3; ++j)
          if (in.tri[3 * tri + size_t(j)] != p && in.tri[3 * tri + size_t(j)] != q) return in.tri[3 * tri + size_t(j)];
        return int64_t(-1);
      };
      const int64_t b = other(t), d = other(u);  // triangles (p, q, b) and (q, p, d)
      in.tets.insert(in.tets.end(), {p, b, q, d});
      in.tri[3 * t] = p, in.tri[3 * t + 1] = b, in.tri[3 * t + 2] = d;
      in.tri[3 * u] = q, in.tri[3 * u + 1] = d, in.tri[3 * u + 2] = b;
      return in.num_tets() - 1;
    }
  return -1;
}

double tet_volume_sum(const hb::TetMesh &m) {
  double v = 0;
  for (const auto &q : m.tets) {
    const hb::Vec3 a = m.points[size_t(q[0])];
    v += (m.points[size_t(q[1])] - a).dot((m.points[size_t(q[2])] - a).cross(m.points[size_t(q[3])] - a)) / 6;
  }
  return v;
}

}  // namespace

static void sliver_on_a_face_is_removed_and_meshed(void **) {
  hb::MeshInput in = hbtest::mesh_shape("box", 0.2);
  const int64_t original = in.num_tets();
  const int64_t sliver = glue_sliver(in);
  assert_true(sliver == original);
  const hbtest::PipelineRun r = hbtest::run_pipeline(in);
  if (r.status != hb::Status::Ok) std::printf("  status %d: %s\n", int(r.status), r.message.c_str());
  assert_int_equal(int(r.status), int(hb::Status::Ok));
  assert_int_equal(r.mesh.removed_tets.size(), 1);
  assert_int_equal(r.mesh.removed_tets[0], sliver);
  assert_int_equal(r.mesh.num_tets(), original);
  assert_int_equal(r.mesh.num_surfaces, 6);  // the classification passed to the exposed faces
  assert_true(std::fabs(tet_volume_sum(r.mesh) - 1.0) < 1e-12);
  assert_true(!r.blocks.hexes.empty());
  const double err = hbtest::relative_volume_error(r.blocks.nodes, r.blocks.hexes, r.mesh);
  std::printf("  box h=0.2 with a sliver: %zu hexes, volume error %.2e\n", r.blocks.hexes.size(), err);
  assert_true(err < 1e-3);
}

// Without a classification (features from the angles) as well.
static void sliver_without_classification(void **) {
  hb::MeshInput in = hbtest::mesh_shape("box", 0.25);
  glue_sliver(in);
  in.node_dim.clear(), in.node_tag.clear(), in.tri.clear(), in.tri_tag.clear(), in.seg.clear(), in.seg_tag.clear();
  const hbtest::PipelineRun r = hbtest::run_pipeline(in);
  assert_int_equal(int(r.status), int(hb::Status::Ok));
  assert_int_equal(r.mesh.removed_tets.size(), 1);
  assert_int_equal(r.mesh.num_surfaces, 6);
  assert_true(!r.blocks.hexes.empty());
}

// A flat tet that is not between two boundary faces (here a fin in the plane z = 0 hung on the
// box's edge from (1, 0, 0) to (1, 0.5, 0)) cannot go without changing the boundary's topology:
// refused, naming the tet.
static void flat_fin_is_refused(void **) {
  hb::MeshInput in = hbtest::structured_box_mesh(2, 2, 2, 1, 1, 1);
  const int64_t n = in.num_nodes();
  in.xyz.insert(in.xyz.end(), {1.5, 0.0, 0.0, 1.5, 0.5, 0.0});
  in.tets.insert(in.tets.end(), {2, 2 + 3, n, n + 1});  // node (i, j, 0) is i + 3 j
  try {
    hb::build_tet_mesh(in, hb::Params(), hb::Progress());
    assert_true(false);  // refused above
  } catch (const hb::Error &e) {
    const std::string message = e.what();
    std::printf("  %s\n", message.c_str());
    assert_int_equal(int(e.status()), int(hb::Status::MeshDegenerate));
    assert_true(message.find("tetrahedron 48 (2, 5, 27, 28) has zero volume") != std::string::npos);
    assert_true(message.find("not a sliver between two boundary faces") != std::string::npos);
  }
}

int main() {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(sliver_on_a_face_is_removed_and_meshed),
      cmocka_unit_test(sliver_without_classification),
      cmocka_unit_test(flat_fin_is_refused),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
