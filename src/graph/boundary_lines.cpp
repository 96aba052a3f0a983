#include "graph/boundary_lines.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "core/clamped_count.h"
#include "graph/surface_cross_field.h"

namespace hb {

double effective_hex_size(const TetMesh &mesh, const Params &params) {
  return params.hex_size > 0 ? params.hex_size : mesh.mean_edge_length;
}

namespace {

// The separatrix directions at a singular point p of triangle t: the directions phi along which
// the cross (linearised about p) contains phi itself, i.e. arg z(p + r e^{i phi}) = 4 phi.
std::vector<Vec3> separatrix_directions(const SurfaceCrossField &cf, Index t, const Vec3 &p) {
  const Eigen::Vector3d l0 = cf.barycentric(t, p);
  const double eps = 1e-3 * (cf.corner(t, 1) - cf.corner(t, 0)).norm();
  const std::complex<double> z0 = cf.cross_value(t, l0);
  const std::complex<double> zu = (cf.cross_value(t, cf.barycentric(t, p + eps * cf.axis_u(t))) - z0) / eps;
  const std::complex<double> zv = (cf.cross_value(t, cf.barycentric(t, p + eps * cf.axis_v(t))) - z0) / eps;
  const int samples = 720;
  auto mismatch = [&](double phi) {
    const std::complex<double> z = std::cos(phi) * zu + std::sin(phi) * zv;
    return std::remainder(std::arg(z) - 4.0 * phi, 2 * M_PI);
  };
  std::vector<Vec3> dirs;
  double prev = mismatch(0.0);
  for (int s = 1; s <= samples; ++s) {
    const double phi = 2 * M_PI * s / samples;
    const double cur = mismatch(phi);
    // A root is a sign change through 0, not the wrap-around through +-pi.
    if ((prev < 0) != (cur < 0) && std::abs(cur - prev) < M_PI) {
      const double a = phi - 2 * M_PI / samples, b = phi;
      const double root = a + (b - a) * (-prev) / (cur - prev);
      dirs.push_back(cf.vector_at(t, root));
    }
    prev = cur;
  }
  return dirs;
}

struct TraceEnd {
  int64_t point = -1;  // graph point reached, -1 for none
  Vec3 position;
  bool on_curve = false;
};

class Tracer {
 public:
  // target_normals: per target, the outward normal of its triangle (zero for corners).
  Tracer(const SurfaceCrossField &cf, const SingularityGraph &graph, const std::vector<int64_t> &targets,
         const std::vector<Vec3> &target_normals, double step, double reconnect, double max_length)
      : cf_(cf), graph_(graph), targets_(targets), target_normals_(target_normals), step_(step),
        reconnect_(reconnect), max_length_(max_length) {}

  // Follows the cross field from p (in triangle t) along d. Returns the polyline and its end.
  std::vector<Vec3> trace(int64_t from, Index t, Vec3 x, Vec3 dir, TraceEnd &end) const {
    std::vector<Vec3> poly{x};
    double length = 0.0;
    // Also at most 16 steps per boundary triangle (4 per edge length, each triangle crossed up
    // to 4 times): a degenerate mesh (a huge box, a tiny mean edge) would ask for billions.
    const double per_triangle = 16.0 * double(cf_.num_triangles());
    const int max_steps = clamped_count(std::min(4.0 * max_length_ / step_, per_triangle), 0, 1 << 20) + 16;
    for (int it = 0; it < max_steps && length < max_length_; ++it) {
      auto field = [&](const Vec3 &y, const Vec3 &ref) { return cf_.direction_near(t, cf_.barycentric(t, y), ref); };
      // The first step leaves along the separatrix direction itself: at the singular point the
      // cross is no guide (5 separatrices 72 degrees apart share 4 arms 90 degrees apart, so two
      // of them took the same arm and the same path: a hex nut's point lost the one to its hole).
      const Vec3 k1 = it == 0 ? dir : field(x, dir);
      const Vec3 k2 = field(x + 0.5 * step_ * k1, k1);
      const Vec3 k3 = field(x + 0.5 * step_ * k2, k2);
      const Vec3 k4 = field(x + step_ * k3, k3);
      Vec3 move = step_ / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      if (move.norm() < 1e-14) break;
      move -= move.dot(cf_.normal(t)) * cf_.normal(t);
      const Vec3 next = x + move;
      // Where the step leaves the triangle (smallest s at which a barycentric coordinate hits 0).
      const Eigen::Vector3d l0 = cf_.barycentric(t, x), l1 = cf_.barycentric(t, next);
      double s_exit = 2.0;
      int exit_edge = -1;
      for (int k = 0; k < 3; ++k)
        if (l1[k] < 0 && l0[k] > l1[k]) {
          const double s = std::max(0.0, l0[k] / (l0[k] - l1[k]));
          if (s < s_exit) {
            s_exit = s;
            exit_edge = (k + 1) % 3;  // lambda_k = 0 is the edge of corners k+1, k+2
          }
        }
      const Vec3 new_dir = move.normalized();
      if (exit_edge < 0) {
        x = next;
        dir = new_dir;
        length += move.norm();
      } else {
        x = x + s_exit * move;
        length += s_exit * move.norm();
        const Index u = cf_.neighbour(t, exit_edge);
        if (u < 0) break;
        // Unfold the direction onto the next triangle about the shared edge.
        const Vec3 unfolded = Quat::FromTwoVectors(cf_.normal(t), cf_.normal(u)) * new_dir;
        const bool feature = cf_.is_feature_edge(t, exit_edge);
        t = u;
        dir = cf_.direction_near(t, cf_.barycentric(t, x), unfolded);
        if (feature) {
          // Across a curve the line goes on along the cross direction nearest to its heading;
          // when that runs along the curve, the line ends on the curve.
          const Vec3 edge = (cf_.corner(u, 0) - cf_.corner(u, 1)).normalized();
          if (std::abs(dir.dot(edge)) > 0.9) {
            poly.push_back(x);
            end.on_curve = true;
            end.position = x;
            return poly;
          }
        }
        // Nudge into the new triangle so that the next step starts inside it.
        x += 1e-9 * step_ * dir;
      }
      poly.push_back(x);
      const int64_t hit = nearby_target(x, from, length, cf_.normal(t));
      if (hit >= 0) {
        poly.push_back(graph_.points[hit].position);
        end.point = hit;
        end.position = graph_.points[hit].position;
        return poly;
      }
    }
    end.position = x;
    return poly;
  }

 private:
  // A point on a surface facing this one (the far side of a thin wall, the other side of a cut
  // along a section) is no end of the line, however close.
  int64_t nearby_target(const Vec3 &x, int64_t from, double length, const Vec3 &normal) const {
    for (size_t i = 0; i < targets_.size(); ++i) {
      const int64_t q = targets_[i];
      if (q == from && length < 4 * reconnect_) continue;  // just left it
      if (target_normals_[i].dot(normal) < -0.5) continue;
      if ((graph_.points[q].position - x).norm() < reconnect_) return q;
    }
    return -1;
  }

  const SurfaceCrossField &cf_;
  const SingularityGraph &graph_;
  const std::vector<int64_t> &targets_;
  const std::vector<Vec3> &target_normals_;
  double step_, reconnect_, max_length_;
};

std::vector<Vec3> resample(const std::vector<Vec3> &p, int n) {
  std::vector<double> s(p.size(), 0.0);
  for (size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  std::vector<Vec3> out;
  size_t j = 0;
  for (int k = 0; k < n; ++k) {
    const double target = s.back() * k / (n - 1);
    while (j + 2 < p.size() && s[j + 1] < target) ++j;
    const double seg = s[j + 1] - s[j];
    const double a = seg > 0 ? (target - s[j]) / seg : 0.0;
    out.push_back((1 - a) * p[j] + a * p[j + 1]);
  }
  return out;
}

// Lines traced from both of their ends are blended into one (Fig. 7): each line from a to b
// with a line from b to a lying close to it (mean gap within 2 reconnection distances), the
// closest pairs first; merged[j]: line j went into another.
void blend_traced_pairs(std::vector<GraphLine> &traced, double reconnect, std::vector<char> &merged) {
  // Two points can share several separatrices: a valence-5 point by a
  // 120-degree prism edge sends one onto each side next to the edge, both up to the same point
  // on the other cap, within 2 reconnection distances of each other at h 0.1 (the hex nut);
  // taking the first partner within reach blended each with the other's twin, into a line
  // through the edge's inside.
  struct Pair {
    double gap;
    size_t i, j;
  };
  std::vector<Pair> pairs;
  for (size_t i = 0; i < traced.size(); ++i)
    for (size_t j = i + 1; j < traced.size(); ++j) {
      const GraphLine &li = traced[i], &lj = traced[j];
      if (!(lj.end[0] == li.end[1] && lj.end[1] == li.end[0])) continue;
      const int n = int(std::max(li.polyline.size(), lj.polyline.size()));
      if (n < 2) continue;
      const std::vector<Vec3> a = resample(li.polyline, n);
      std::vector<Vec3> b = resample(lj.polyline, n);
      std::reverse(b.begin(), b.end());
      double mean_gap = 0.0;
      for (int k = 0; k < n; ++k) mean_gap += (a[k] - b[k]).norm() / n;
      if (mean_gap <= 2.0 * reconnect) pairs.push_back({mean_gap, i, j});
    }
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair &x, const Pair &y) { return x.gap < y.gap; });
  std::vector<char> blended(traced.size(), 0);
  for (const Pair &pr : pairs) {
    if (blended[pr.i] || blended[pr.j]) continue;
    GraphLine &li = traced[pr.i];
    const GraphLine &lj = traced[pr.j];
    const int n = int(std::max(li.polyline.size(), lj.polyline.size()));
    std::vector<Vec3> a = resample(li.polyline, n), b = resample(lj.polyline, n);
    std::reverse(b.begin(), b.end());
    for (int k = 0; k < n; ++k) a[k] = 0.5 * (a[k] + b[k]);
    li.polyline = std::move(a);
    blended[pr.i] = blended[pr.j] = 1;
    merged[pr.j] = 1;
  }
}

}  // namespace

void build_boundary_lines(const TetMesh &mesh, const FrameField &field, const FaceSingularities &,
                          const Params &params, SingularityGraph &graph, const Progress &progress) {
  const SurfaceCrossField cf(mesh, field);
  // Boundary triangle of each mesh boundary face.
  std::map<Index, Index> tri_of_face;
  for (Index t = 0; t < Index(mesh.boundary_faces.size()); ++t) tri_of_face[mesh.boundary_faces[t]] = t;
  // Geometric corners join the graph as points; lines reaching them stop there. A CAD vertex
  // on a smooth outline (a fillet's end) is no target: a separatrix running along the fillet
  // would stop there instead of going on (a rounded box's cap lost its O-grid that way).
  std::vector<int64_t> targets;
  for (int64_t p = 0; p < int64_t(graph.points.size()); ++p)
    if (graph.points[p].kind == PointKind::Boundary) targets.push_back(p);
  for (Index v = 0; v < mesh.num_nodes(); ++v)
    if (mesh.node_kind[v] == NodeKind::Corner && mesh.node_sharp_corner[v]) {
      targets.push_back(int64_t(graph.points.size()));
      graph.points.push_back({mesh.points[v], PointKind::Corner, -1, 0});
    }
  const double hex = effective_hex_size(mesh, params);
  const double reconnect = params.reconnect_distance * hex;
  std::vector<Vec3> target_normals;
  for (int64_t p : targets) {
    const Index f = graph.points[size_t(p)].face;
    target_normals.push_back(f >= 0 ? cf.normal(tri_of_face.at(f)) : Vec3::Zero());
  }
  const Tracer tracer(cf, graph, targets, target_normals, 0.25 * mesh.mean_edge_length, reconnect,
                      3.0 * mesh.bbox_diagonal);

  std::vector<GraphLine> traced;
  const size_t n_points = graph.points.size();
  for (size_t p = 0; p < n_points; ++p) {
    const GraphPoint gp = graph.points[p];
    if (gp.kind != PointKind::Boundary) continue;
    progress.tick(int64_t(p), int64_t(n_points), 8, "boundary lines");
    const Index t = tri_of_face.at(gp.face);
    const std::vector<Vec3> dirs = separatrix_directions(cf, t, gp.position);
    for (const Vec3 &d : dirs) {
      TraceEnd end;
      GraphLine line;
      line.polyline = tracer.trace(int64_t(p), t, gp.position, d, end);
      line.kind = LineKind::Boundary;
      line.valence = gp.valence;
      line.end[0] = int64_t(p);
      if (end.point < 0) {
        // Ends on a curve or runs out: a new point marks where.
        line.end[1] = int64_t(graph.points.size());
        graph.points.push_back({end.position, end.on_curve ? PointKind::Curve : PointKind::Boundary, -1, 0});
      } else {
        line.end[1] = end.point;
      }
      traced.push_back(std::move(line));
    }
  }

  std::vector<char> merged(traced.size(), 0);
  blend_traced_pairs(traced, reconnect, merged);
  // A line that stopped early (on a curve, or ran out) from point p, lying along another line
  // that reached p, is the same separatrix seen from one side only: drop it.
  // Whether most (80%) of polyline a lies within 2 reconnection distances of polyline b.
  auto near_polyline = [&](const std::vector<Vec3> &a, const std::vector<Vec3> &b) {
    size_t far = 0;
    for (const Vec3 &x : a) {
      double best = 1e300;
      for (size_t k = 0; k + 1 < b.size(); ++k) {
        const Vec3 d = b[k + 1] - b[k];
        const double s = d.squaredNorm() > 0 ? std::clamp((x - b[k]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
        best = std::min(best, (b[k] + s * d - x).norm());
      }
      if (best > 2.0 * reconnect) ++far;
    }
    return far <= a.size() / 5;
  };
  for (size_t i = 0; i < traced.size(); ++i) {
    // Only lines whose far end is a point made for them (a curve or a free end).
    if (merged[i] || traced[i].end[1] < int64_t(n_points)) continue;
    for (size_t j = 0; j < traced.size(); ++j) {
      if (j == i || merged[j]) continue;
      if (traced[j].end[1] != traced[i].end[0] && traced[j].end[0] != traced[i].end[0]) continue;
      if (near_polyline(traced[i].polyline, traced[j].polyline)) {
        merged[i] = 1;
        break;
      }
    }
  }
  for (size_t i = 0; i < traced.size(); ++i)
    if (!merged[i]) {
      graph.lines.push_back(std::move(traced[i]));
      ++graph.num_boundary_lines;
    }
}

}  // namespace hb
