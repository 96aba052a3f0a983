// The test shapes' tet meshes (tests/support/test_shapes.cpp) are a function of (shape, h)
// only: whatever Gmsh meshed, subdivided or read before in the same process must not change
// them, or every count the block suites print would depend on the order the tests run in.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "test_shapes.h"

#include "cmocka_cpp.h"

using hb::MeshInput;
using hbtest::mesh_shape;

// Bit-for-bit equality of two vectors (a coordinate that differs in its last bit counts).
template <class T>
static bool same_bits(const std::vector<T> &a, const std::vector<T> &b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Fails with the first differing part, so that a failure says what moved.
static void assert_same_mesh(const MeshInput &a, const MeshInput &b, const char *what) {
  print_message("%s: %zu/%zu nodes, %zu/%zu tets\n", what, a.xyz.size() / 3, b.xyz.size() / 3, a.tets.size() / 4,
                b.tets.size() / 4);
  assert_int_equal(a.xyz.size(), b.xyz.size());
  assert_int_equal(a.tets.size(), b.tets.size());
  assert_true(same_bits(a.xyz, b.xyz));
  assert_true(same_bits(a.tets, b.tets));
  assert_true(same_bits(a.tri, b.tri) && same_bits(a.tri_tag, b.tri_tag));
  assert_true(same_bits(a.seg, b.seg) && same_bits(a.seg_tag, b.seg_tag));
  assert_true(same_bits(a.node_dim, b.node_dim) && same_bits(a.node_tag, b.node_tag));
}

// A .geo file that, like a user's model, sets options of its own: other 2D/3D algorithms,
// sizes from curvature, a larger random perturbation, another geometry tolerance. Gmsh keeps
// them after the file is meshed; none may reach the next shape.
static std::string write_leaky_geo() {
  const std::string path = "test_shape_meshes_options.geo";
  std::ofstream(path) << "SetFactory(\"OpenCASCADE\");\n"
                         "Box(1) = {0, 0, 0, 1, 1, 1};\n"
                         "Mesh.Algorithm = 5;\n"
                         "Mesh.Algorithm3D = 10;\n"
                         "Mesh.CharacteristicLengthFromCurvature = 12;\n"
                         "Mesh.RandomFactor = 1e-3;\n"
                         "Mesh.Optimize = 0;\n"
                         "Geometry.Tolerance = 1e-4;\n";
  return path;
}

// Runs first in this process, so `b_first` is B meshed by a Gmsh that has meshed nothing yet.
// A curved OCC sweep (B) and a boolean with a hole (A), at a coarse size; in between, what the
// bench and the suites do between two shapes: another shape at another size, Gmsh's
// subdivision of the same shape (Mesh.SubdivisionAlgorithm) and a .geo file with its options.
static void meshes_do_not_depend_on_what_was_meshed_before(void **) {
  const double h = 0.2;
  const MeshInput b_first = mesh_shape("quarter_bend", h);
  const MeshInput a_first = mesh_shape("box_hole", h);
  std::vector<double> xyz;
  std::vector<std::array<int32_t, 8>> hexes;
  double volume = 0;
  hbtest::subdivision_hexes("box_hole", h, xyz, hexes, volume);
  assert_true(hexes.size() > 0);
  (void)mesh_shape("torus", 0.15, false);
  const MeshInput b_after = mesh_shape("quarter_bend", h);
  const std::string geo = write_leaky_geo();
  const size_t geo_tets = hbtest::mesh_geo_file(geo, 0.3).tets.size();
  std::remove(geo.c_str());
  assert_true(geo_tets > 0);
  const MeshInput a_after = mesh_shape("box_hole", h);
  assert_true(b_first.tets.size() > 0 && a_first.tets.size() > 0);
  assert_same_mesh(a_first, a_after, "box_hole after quarter_bend / after the others and a .geo");
  assert_same_mesh(b_first, b_after, "quarter_bend first / after box_hole");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(meshes_do_not_depend_on_what_was_meshed_before),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
