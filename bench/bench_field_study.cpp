// The comparisons the issues ask for, as tables (a benchmark, not a test):
//  1. smoothing variables: absolute vs relative Euler angles (final energy, iterations, singular tets);
//  2. the paper's claim: iterations and final energy after the advancing front vs nearest-boundary init;
//  3. the paper's Fig. 5: singular tets, lines and the smallest distance between two lines, AF vs NB;
//  4. convergence under refinement: lines and singular tets of the cylinder and the notch at ~5k/50k/175k tets;
//  5. single-level vs multilevel smoothing (seconds, iterations, final energy), issue 22;
//  6. the iteration study: iterations and seconds to reach the single-level energy within 1% for
//     stop tolerances, L-BFGS memories and the degree scaling of the unknowns, issue 22.
// HexMe models are read from $HB_SHARED_DIR/data/hexme (skipped when absent).
//   bench_field_study [table ...] [tets ...]   tables: surfaces vars init fig5 refine levels iters
//   (default: all); numbers are cylinder sizes in tets for tables 5-6 (default 100000)
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "core/timer.h"
#include "smooth_study.h"
#include "field/frame_field.h"
#include "graph/singularity_graph.h"
#include "mesh/tet_mesh.h"
#include "smooth/smooth_field.h"
#include "test_shapes.h"

using namespace hb;

struct Domain {
  std::string name;
  MeshInput input;
};

static MeshInput load(const std::string &name, double h) {
  if (name.rfind("s0", 0) == 0) {
    static const char *files[] = {"s01o_cube", "s02o_prism", "s03o_pentagon", "s04o_tetrahedron",
                                  "s05o_cube_sphere", "s06o_dodecahedron", "s07o_notch", "s08o_cross_cyls_dr"};
    const int k = name[2] - '1';
    return hbtest::mesh_geo_file(hbtest::shared_dir() + "/data/hexme/" + files[k] + ".geo", h);
  }
  return hbtest::mesh_shape(name, h);
}

struct Outcome {
  int tets = 0, iterations = 0;
  double e_init = 0, e_final = 0, seconds = 0;
  size_t singular_tets = 0, lines = 0, lines3 = 0, lines5 = 0;
  long long improper = 0, dangling = 0;
  double min_line_distance = 0;
  std::string closest;  // the two lines at that distance
  long long improper_in_points = 0, turning = 0;
};

static double polyline_distance(const GraphLine &a, const GraphLine &b) {
  double best = 1e300;
  for (const Vec3 &p : a.polyline)
    for (size_t k = 0; k + 1 < b.polyline.size(); ++k) {
      const Vec3 d = b.polyline[k + 1] - b.polyline[k];
      const double s = d.squaredNorm() > 0 ? std::min(1.0, std::max(0.0, (p - b.polyline[k]).dot(d) / d.squaredNorm())) : 0;
      best = std::min(best, (b.polyline[k] + s * d - p).norm());
    }
  return best;
}

static Outcome run(const TetMesh &mesh, const Params &p) {
  Outcome o;
  Timer t;
  const FrameField f = init_field(mesh, p, Progress());
  o.e_init = field_energy(mesh, f, p.num_threads);
  const SmoothResult s = smooth_field(mesh, f, p, Progress());
  o.iterations = s.iterations;
  o.e_final = s.energy_history.back();
  const SingularityGraph g = extract_graph(mesh, s.frames, p, Progress());
  o.seconds = t.seconds();
  o.tets = mesh.num_tets();
  o.singular_tets = g.singular_tets.size();
  o.improper = g.num_improper_faces;
  o.improper_in_points = g.num_improper_faces_in_points;
  o.turning = g.num_turning_points;
  o.dangling = (long long)g.dangling_ends.size();
  std::vector<const GraphLine *> inner;
  for (const auto &l : g.lines)
    if (l.kind == LineKind::Inner) {
      inner.push_back(&l);
      o.lines3 += l.valence == 3;
      o.lines5 += l.valence == 5;
    }
  o.lines = inner.size();
  o.min_line_distance = inner.size() < 2 ? NAN : 1e300;
  // Lines sharing an end point meet by construction: the distance that matters is between
  // lines that do not touch.
  for (size_t i = 0; i < inner.size(); ++i)
    for (size_t j = i + 1; j < inner.size(); ++j) {
      const auto *a = inner[i], *b = inner[j];
      bool touch = false;
      for (int x = 0; x < 2; ++x)
        for (int y = 0; y < 2; ++y) touch = touch || (a->end[x] >= 0 && a->end[x] == b->end[y]);
      if (touch) continue;
      const double d = std::min(polyline_distance(*a, *b), polyline_distance(*b, *a));
      if (d < o.min_line_distance) {
        o.min_line_distance = d;
        char buf[256];
        std::snprintf(buf, sizeof buf, "v%d %zu pts, ends %lld-%lld / v%d %zu pts, ends %lld-%lld", a->valence,
                      a->polyline.size(), (long long)a->end[0], (long long)a->end[1], b->valence, b->polyline.size(),
                      (long long)b->end[0], (long long)b->end[1]);
        o.closest = buf;
      }
    }
  if (o.min_line_distance > 1e299) o.min_line_distance = NAN;
  return o;
}

static bool want(int argc, char **argv, const char *table) {
  bool any = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], table)) return true;
    any = any || std::atof(argv[i]) == 0.0;
  }
  return !any;
}

int main(int argc, char **argv) {
  Params base;
  base.num_threads = 1;
  const double h = 0.06;
  if (want(argc, argv, "vars") || want(argc, argv, "init")) {
    const char *names[] = {"cylinder", "sphere", "s02", "s03", "s04", "s05", "s06", "s07", "torus"};
    std::printf("\n# Table 1-2: smoothing variables and initialization (h = %.2f; torus at h/1.5 as the larger domain)\n", h);
    std::printf("%-9s %7s | %-22s | %-22s | %-22s\n", "domain", "tets", "AF + absolute: E it st", "AF + relative: E it st",
                "NB + relative: E it st");
    for (const char *name : names) {
      const MeshInput in = load(name, std::string(name) == "torus" ? h / 1.5 : h);
      if (in.xyz.empty()) {
        std::printf("%-9s (no shared data)\n", name);
        continue;
      }
      const TetMesh mesh = build_tet_mesh(in, base, Progress());
      Params abs_p = base, rel_p = base, nb_p = base;
      abs_p.smooth_variables = SmoothVariables::AbsoluteEuler;
      nb_p.init_method = InitMethod::NearestBoundary;
      const Outcome a = run(mesh, abs_p), r = run(mesh, rel_p), n = run(mesh, nb_p);
      std::printf("%-9s %7d | %8.1f %4d %6zu   | %8.1f %4d %6zu   | %8.1f %4d %6zu   (E_init AF %.1f, NB %.1f)\n", name,
                  a.tets, a.e_final, a.iterations, a.singular_tets, r.e_final, r.iterations, r.singular_tets, n.e_final,
                  n.iterations, n.singular_tets, r.e_init, n.e_init);
      std::fflush(stdout);
    }
  }
  if (want(argc, argv, "surfaces")) {
    std::printf("\n# Table 0: surfaces filled before the volume or together (h = %.2f)\n", h);
    std::printf("%-9s %7s | %-26s | %-26s\n", "domain", "tets", "surfaces first: E0 E it st", "together: E0 E it st");
    for (const char *name : {"cylinder", "sphere", "s05", "s07", "torus"}) {
      const MeshInput in = load(name, h);
      if (in.xyz.empty()) continue;
      const TetMesh mesh = build_tet_mesh(in, base, Progress());
      Params first = base, together = base;
      together.surfaces_first = false;
      const Outcome a = run(mesh, first), b = run(mesh, together);
      std::printf("%-9s %7d | %7.1f %7.1f %4d %5zu | %7.1f %7.1f %4d %5zu\n", name, a.tets, a.e_init, a.e_final,
                  a.iterations, a.singular_tets, b.e_init, b.e_final, b.iterations, b.singular_tets);
      std::fflush(stdout);
    }
  }
  if (want(argc, argv, "fig5")) {
    std::printf("\n# Table 3: the paper's Fig. 5, after smoothing (h = %.2f)\n", h);
    std::printf("%-9s %-4s %7s %8s %6s %4s %4s %9s %8s %9s  %s\n", "domain", "init", "tets", "sing_tet", "lines", "v3", "v5",
                "min_dist", "improper", "in_points", "closest pair");
    for (const char *name : {"cylinder", "sphere", "s05"}) {
      const MeshInput in = load(name, h);
      if (in.xyz.empty()) continue;
      const TetMesh mesh = build_tet_mesh(in, base, Progress());
      for (int m = 0; m < 2; ++m) {
        Params p = base;
        p.init_method = m ? InitMethod::NearestBoundary : InitMethod::AdvancingFront;
        const Outcome o = run(mesh, p);
        std::printf("%-9s %-4s %7d %8zu %6zu %4zu %4zu %9.3f %8lld %9lld  %s\n", name, m ? "NB" : "AF", o.tets,
                    o.singular_tets, o.lines, o.lines3, o.lines5, o.min_line_distance, o.improper, o.improper_in_points,
                    o.closest.c_str());
        std::fflush(stdout);
      }
    }
  }
  if (want(argc, argv, "refine")) {
    std::printf("\n# Table 4: refinement (the paper's Figs. 10-11)\n");
    std::printf("%-9s %7s %8s %6s %4s %4s %8s %8s %8s %7s\n", "domain", "tets", "sing_tet", "lines", "v3", "v5", "dangling",
                "improper", "turning", "sec");
    for (const char *name : {"cylinder", "s07"}) {
      // ~5k, ~50k, ~175k tets for a domain of volume ~0.8.
      for (double hh : {0.1, 0.047, 0.031}) {
        const MeshInput in = load(name, hh);
        if (in.xyz.empty()) continue;
        const TetMesh mesh = build_tet_mesh(in, base, Progress());
        const Outcome o = run(mesh, base);
        std::printf("%-9s %7d %8zu %6zu %4zu %4zu %8lld %8lld %8lld %7.1f\n", name, o.tets, o.singular_tets, o.lines,
                    o.lines3, o.lines5, o.dangling, o.improper, o.turning, o.seconds);
        std::fflush(stdout);
      }
    }
  }
  if (want(argc, argv, "levels") || want(argc, argv, "iters")) {
    std::vector<double> sizes;
    for (int i = 1; i < argc; ++i)
      if (std::atof(argv[i]) > 0) sizes.push_back(std::atof(argv[i]));
    if (sizes.empty()) sizes = {1e5};
    std::vector<std::pair<std::string, MeshInput>> domains;
    for (double n : sizes) domains.emplace_back("cylinder", hbtest::mesh_shape("cylinder", cylinder_size_for(n)));
    for (const char *name : {"s03", "s05", "s07"}) domains.emplace_back(name, load(name, h));
    for (const auto &d : domains) {
      if (d.second.xyz.empty()) continue;
      const TetMesh mesh = build_tet_mesh(d.second, base, Progress());
      const FrameField f = init_field(mesh, base, Progress());
      if (want(argc, argv, "levels")) levels_table(d.first.c_str(), mesh, f, base);
      // The iteration study on the cylinders and the notch (s05's 195k tets make it minutes long).
      if (want(argc, argv, "iters") && d.first != "s03" && d.first != "s05") iteration_table(d.first.c_str(), mesh, f, base);
    }
  }
  return 0;
}
