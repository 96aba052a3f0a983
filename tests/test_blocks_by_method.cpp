// One table of every shape the block suites mesh: through the dispatcher (mesh_blocks), with
// the method chosen (auto) or forced (Params::block_method, HB_PARAM_BLOCK_METHOD), the method
// that made the blocks, their number and a lower bound on the minimum scaled Jacobian (the
// value measured when the row was written, rounded down to 1e-3: a change of the structure or a
// loss of quality beyond round-off fails). Each result also passes the independent checks
// (hex_checks.h): conforming hexes, valid blocks, the engine's minimum equal to Verdict's.
// Shapes are meshed at the coarsest size their suite uses, and the field is made once per shape
// for all its rows. Forced methods that do not fit give NotImplemented with their reason.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "blocks/block_mesh.h"
#include "field/frame_field.h"
#include "graph/singularity_graph.h"
#include "hex_checks.h"
#include "smooth/smooth_field.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

namespace {

struct Expect {
  BlockMethod forced;  // None: auto
  BlockMethod method;  // the method that made the blocks
  int blocks;
  double min_sj;       // lower bound
};

// A forced method that does not fit: NotImplemented, its reason in the message.
struct Refused {
  BlockMethod forced;
  const char *reason;
};

struct Row {
  const char *shape;  // a test_shapes.h name, or "hexme:<model>" (skipped when absent)
  double h;
  std::vector<Expect> expect;
  std::vector<Refused> refused;
  // Bounds every result of the row meets besides (the suites' own): the hexes' volume within
  // this share of the tets', their mean scaled Jacobian above this.
  double max_volume_error = 0.01, min_mean_sj = 0.0;
};

const BlockMethod kAuto = BlockMethod::None;

// The rows: shape, size -> method, blocks, min SJ bound.
const std::vector<Row> &rows() {
  static const std::vector<Row> table = {
      // test_blocks.cpp: singularity-free fields, the polycube.
      {"box", 0.15, {{kAuto, BlockMethod::Polycube, 1, 0.999}}, {{BlockMethod::Ring, "not a closed ring"},
                                                                 {BlockMethod::GraphCells, "no singular line"}}},
      {"rotated_box", 0.15, {{kAuto, BlockMethod::Polycube, 1, 0.999}}, {}},
      {"l_prism", 0.15, {{kAuto, BlockMethod::Polycube, 3, 0.999}}, {}},
      {"t_prism", 0.15, {{kAuto, BlockMethod::Polycube, 4, 0.999}}, {}},
      // test_sweep_blocks.cpp: sweeps between two caps, the ring; these rows are that suite's
      // coarsest checks (its check_prism: mean SJ above 0.9), which it runs at the finer sizes.
      {"cylinder", 0.12, {{kAuto, BlockMethod::Sweep, 5, 0.762}}, {{BlockMethod::Polycube, "singular lines"}}, 0.01, 0.9},
      {"tri_prism", 0.12, {{kAuto, BlockMethod::Sweep, 3, 0.844}}, {}, 0.01, 0.9},
      {"pent_prism", 0.12, {{kAuto, BlockMethod::Sweep, 5, 0.935}}, {}, 0.01, 0.9},
      {"box_hole", 0.12, {{kAuto, BlockMethod::Sweep, 12, 0.897}}, {}, 0.01, 0.9},
      {"pipe", 0.12, {{kAuto, BlockMethod::Sweep, 4, 0.973}}, {}, 0.01, 0.9},
      {"quarter_bend", 0.1, {{kAuto, BlockMethod::Sweep, 4, 0.927}}, {}, 0.01, 0.9},
      {"bend_rod", 0.1, {{kAuto, BlockMethod::Sweep, 5, 0.769}}, {}, 0.01, 0.9},
      {"rounded_box", 0.1, {{kAuto, BlockMethod::Sweep, 5, 0.789}}, {}, 0.01, 0.9},
      {"off_hole", 0.1, {{kAuto, BlockMethod::Sweep, 4, 0.913}}, {}, 0.01, 0.9},
      {"l_hole", 0.1, {{kAuto, BlockMethod::Sweep, 16, 0.860}}, {}, 0.01, 0.9},
      {"hex_prism", 0.1, {{kAuto, BlockMethod::Sweep, 6, 0.866}}, {}, 0.01, 0.9},
      {"hex_nut", 0.1, {{kAuto, BlockMethod::Sweep, 18, 0.866}}, {}, 0.01, 0.9},
      {"plate_holes", 0.1, {{kAuto, BlockMethod::Sweep, 21, 0.838}}, {}, 0.01, 0.9},
      {"three_holes", 0.1, {{kAuto, BlockMethod::Sweep, 48, 0.477}}, {}, 0.01, 0.9},
      {"torus", 0.08, {{kAuto, BlockMethod::Ring, 20, 0.651}}, {}, 0.01, 0.9},
      {"torus", 0.1, {{kAuto, BlockMethod::Ring, 20, 0.619}}, {}, 0.01, 0.9},
      {"oval_torus", 0.1, {{kAuto, BlockMethod::Ring, 20, 0.495}}, {}, 0.01, 0.9},
      {"diamond_ring", 0.07, {{kAuto, BlockMethod::Ring, 4, 0.976}}, {}, 0.01, 0.9},
      {"hollow_torus", 0.1, {{kAuto, BlockMethod::Ring, 16, 0.592}}, {}, 0.01, 0.9},
      // test_cell_blocks.cpp: the cubed sphere.
      {"sphere", 0.1, {{kAuto, BlockMethod::GraphCells, 7, 0.295}}, {}},
      {"hexme:s04o_tetrahedron", 0.15, {{kAuto, BlockMethod::GraphCells, 4, 0.532}}, {}},
      // test_stepped_blocks.cpp: stepped extrusions; the slot and the pocket are the polycube's
      // first, the stepped extrusion's when forced. These rows are that suite's h = 0.1 checks
      // (its check_stepped: mean SJ above 0.9), which it runs at 0.07 only.
      {"notch", 0.1, {{kAuto, BlockMethod::Stepped, 13, 0.821}}, {}, 0.01, 0.9},
      {"slot_step", 0.1, {{kAuto, BlockMethod::Polycube, 11, 0.999}, {BlockMethod::Stepped, BlockMethod::Stepped, 11, 0.999}}, {}, 0.01, 0.9},
      {"stepped_shaft", 0.1, {{kAuto, BlockMethod::Stepped, 14, 0.706}}, {}, 0.01, 0.9},
      {"blind_hole", 0.1, {{kAuto, BlockMethod::Stepped, 13, 0.703}}, {}, 0.01, 0.9},
      {"counterbore", 0.1, {{kAuto, BlockMethod::Stepped, 12, 0.947}}, {}, 0.01, 0.9},
      {"boss", 0.1, {{kAuto, BlockMethod::Stepped, 14, 0.588}}, {}, 0.01, 0.9},
      {"flange", 0.1, {{kAuto, BlockMethod::Stepped, 6, 0.707}}, {}, 0.01, 0.9},
      {"blind_holes", 0.1, {{kAuto, BlockMethod::Stepped, 100, 0.706}}, {}, 0.01, 0.9},
      {"pocket", 0.1, {{kAuto, BlockMethod::Polycube, 17, 0.999}, {BlockMethod::Stepped, BlockMethod::Stepped, 17, 0.999}}, {}, 0.01, 0.9},
      // test_boundary_polycube.cpp: the fallback, forced; in auto mode the tet split competes with
      // it and wins (a higher worst hex, or every corner and feature edge kept).
      {"slanted_hole", 0.12, {{kAuto, BlockMethod::TetSplit, 12784, 0.349}, {BlockMethod::BoundaryPolycube, BlockMethod::BoundaryPolycube, 88, 0.014}}, {{BlockMethod::Stepped, "stepped extrusion"}}},
      {"hexme:s05o_cube_sphere", 0.15, {{kAuto, BlockMethod::TetSplit, 54948, 0.349}, {BlockMethod::BoundaryPolycube, BlockMethod::BoundaryPolycube, 10, 0.178}}, {}},
      {"hexme:s06o_dodecahedron", 0.25, {{kAuto, BlockMethod::TetSplit, 18564, 0.349}, {BlockMethod::BoundaryPolycube, BlockMethod::BoundaryPolycube, 1, 0.324}}, {}, 0.02},
      {"hexme:s08o_cross_cyls_dr", 0.075, {{kAuto, BlockMethod::TetSplit, 7984, 0.302}, {BlockMethod::BoundaryPolycube, BlockMethod::BoundaryPolycube, 11, 0.304}}, {}, 0.04},
  };
  return table;
}

// The tet mesh and the smoothed field of one row, made once for all its expectations.
struct Prepared {
  TetMesh mesh;
  FrameField field;
  SingularityGraph graph;
};

bool prepare(const Row &row, Prepared &p) {
  const std::string shape = row.shape;
  MeshInput in;
  if (shape.rfind("hexme:", 0) == 0) {
    const std::string geo = shared_dir() + "/data/hexme/" + shape.substr(6) + ".geo";
    in = mesh_geo_file(geo, row.h);
    if (in.xyz.empty()) {
      print_message("skipped %s: %s not found\n", row.shape, geo.c_str());
      return false;
    }
  } else {
    in = mesh_shape(shape, row.h);
  }
  const Params params;
  p.mesh = build_tet_mesh(in, params, Progress());
  const FrameField init = init_field(p.mesh, params, Progress());
  p.field = smooth_field(p.mesh, init, params, Progress()).frames;
  p.graph = extract_graph(p.mesh, p.field, params, Progress());
  return true;
}

void check_expect(const Row &row, const Prepared &p, const Expect &e, int &failures) {
  Params params;
  params.block_method = int(e.forced);
  BlockMeshResult b;
  try {
    b = mesh_blocks(p.mesh, p.field, p.graph, params, Progress());
  } catch (const Error &err) {
    std::printf("  %-24s h %.3f forced %d: status %d: %s\n", row.shape, row.h, int(e.forced), int(err.status()), err.what());
    ++failures;
    return;
  }
  const HexMeshReport c = check_hex_mesh(b, p.mesh);
  // The node classes agree with the boundary quads; the boundary nodes lie on the tets'
  // boundary (within 1e-3 of the bounding box diagonal), or for the tet split, whose new
  // boundary points lie on the smooth surface through the nodes, within its facets' sagitta
  // (1e-2 of the diagonal on these shapes).
  const double off_boundary = e.method == BlockMethod::TetSplit ? 1e-2 : 1e-3;
  const bool ok = b.method == e.method && b.num_blocks == e.blocks && c.min_sj >= e.min_sj &&
                  std::abs(c.min_sj - b.min_scaled_jacobian) < 1e-9 && c.conformity.empty() && c.blocks.empty() &&
                  c.class_mismatches == 0 && c.boundary_distance < off_boundary && c.volume_error < row.max_volume_error &&
                  c.mean_sj > row.min_mean_sj &&
                  b.num_boundary_block_faces == 6 * b.num_blocks - 2 * b.num_inner_block_faces;
  std::printf("  %-24s h %.3f forced %d: method %d (expected %d)  blocks %d (expected %d)  SJ min %.6f (bound %.3f) "
              "mean %.4f  volume error %.2e  boundary distance %.1e  class mismatches %zu %s%s%s\n",
              row.shape, row.h, int(e.forced), int(b.method), int(e.method), b.num_blocks, e.blocks, c.min_sj,
              e.min_sj, c.mean_sj, c.volume_error, c.boundary_distance, c.class_mismatches, c.conformity.c_str(),
              c.blocks.c_str(), ok ? "" : "  <- FAILS");
  failures += !ok;
}

void check_refused(const Row &row, const Prepared &p, const Refused &r, int &failures) {
  Params params;
  params.block_method = int(r.forced);
  Status status = Status::Ok;
  std::string message;
  try {
    (void)mesh_blocks(p.mesh, p.field, p.graph, params, Progress());
  } catch (const Error &err) {
    status = err.status();
    message = err.what();
  }
  const bool ok = status == Status::NotImplemented && message.find(r.reason) != std::string::npos &&
                  message.find("forced by block_method") != std::string::npos;
  std::printf("  %-24s h %.3f forced %d: status %d: %.200s%s\n", row.shape, row.h, int(r.forced), int(status),
              message.c_str(), ok ? "" : "  <- FAILS");
  failures += !ok;
}

void every_shape_keeps_its_method_blocks_and_quality(void **) {
  int failures = 0;
  for (const Row &row : rows()) {
    Prepared p;
    if (!prepare(row, p)) continue;
    for (const Expect &e : row.expect) check_expect(row, p, e, failures);
    for (const Refused &r : row.refused) check_refused(row, p, r, failures);
  }
  assert_int_equal(failures, 0);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(every_shape_keeps_its_method_blocks_and_quality),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
