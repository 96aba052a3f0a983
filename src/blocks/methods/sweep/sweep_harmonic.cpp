#include "blocks/methods/sweep/sweep_harmonic.h"

#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "blocks/kernels/cg_solve.h"
#include "blocks/kernels/p1_gradients.h"

namespace hb {

namespace {

// Gradients of the 4 barycentric functions of tet t, and its volume (p1_gradients.h).
double tet_gradients(const TetMesh &mesh, Index t, std::array<Vec3, 4> &g) {
  const auto &tet = mesh.tets[size_t(t)];
  return p1_gradients(mesh.points[size_t(tet[0])], mesh.points[size_t(tet[1])], mesh.points[size_t(tet[2])],
                      mesh.points[size_t(tet[3])], g);
}

// Surface ids whose triangles all lie in one plane.
std::vector<char> planar_surfaces(const TetMesh &mesh) {
  const size_t ns = size_t(mesh.num_surfaces);
  std::vector<Vec3> mean(ns, Vec3::Zero());
  std::vector<Vec3> unit(mesh.boundary_tris.size());
  for (size_t t = 0; t < unit.size(); ++t) {
    const auto &f = mesh.boundary_tris[t];
    const Vec3 n = (mesh.points[size_t(f[1])] - mesh.points[size_t(f[0])])
                       .cross(mesh.points[size_t(f[2])] - mesh.points[size_t(f[0])]);
    mean[size_t(mesh.boundary_tri_surface[t])] += n;
    unit[t] = n.normalized();
  }
  std::vector<char> planar(ns, 1);
  for (auto &m : mean) m.normalize();
  for (size_t t = 0; t < unit.size(); ++t) {
    const size_t s = size_t(mesh.boundary_tri_surface[t]);
    if (unit[t].dot(mean[s]) < std::cos(1e-3)) planar[s] = 0;
  }
  return planar;
}

std::vector<char> cap_mask(const TetMesh &mesh, Index surface) {
  std::vector<char> in(mesh.boundary_tris.size(), 0);
  for (size_t t = 0; t < in.size(); ++t) in[t] = mesh.boundary_tri_surface[t] == surface;
  return in;
}

}  // namespace

std::vector<std::array<Index, 2>> sweep_cap_candidates(const TetMesh &mesh) {
  const size_t ns = size_t(mesh.num_surfaces);
  const std::vector<char> planar = planar_surfaces(mesh);
  // Surfaces around each node (few), and each surface's centroid.
  std::vector<std::vector<Index>> node_surfaces(mesh.points.size());
  std::vector<Vec3> centroid(ns, Vec3::Zero());
  std::vector<double> count(ns, 0.0);
  for (size_t t = 0; t < mesh.boundary_tris.size(); ++t) {
    const Index s = mesh.boundary_tri_surface[t];
    for (Index v : mesh.boundary_tris[t]) {
      auto &l = node_surfaces[size_t(v)];
      if (std::find(l.begin(), l.end(), s) == l.end()) l.push_back(s);
      centroid[size_t(s)] += mesh.points[size_t(v)];
      count[size_t(s)] += 1;
    }
  }
  for (size_t s = 0; s < ns; ++s) centroid[s] /= std::max(count[s], 1.0);
  // touches[a][b]: surfaces a and b share a node.
  std::vector<std::vector<char>> touches(ns, std::vector<char>(ns, 0));
  for (const auto &l : node_surfaces)
    for (Index a : l)
      for (Index b : l) touches[size_t(a)][size_t(b)] = 1;
  std::vector<std::array<Index, 2>> pairs;
  for (size_t a = 0; a < ns; ++a)
    for (size_t b = a + 1; b < ns; ++b) {
      if (!planar[a] || !planar[b] || touches[a][b]) continue;
      bool ok = true;
      for (size_t s = 0; s < ns && ok; ++s)
        if (s != a && s != b) ok = touches[s][a] && touches[s][b];
      if (ok) pairs.push_back({{Index(a), Index(b)}});
    }
  std::stable_sort(pairs.begin(), pairs.end(), [&](const auto &x, const auto &y) {
    return (centroid[size_t(x[0])] - centroid[size_t(x[1])]).norm() >
           (centroid[size_t(y[0])] - centroid[size_t(y[1])]).norm();
  });
  return pairs;
}

std::string build_curved_sweep(const TetMesh &mesh, const std::array<Index, 2> &caps, CurvedSweep &out) {
  out = CurvedSweep();
  std::vector<char> in_cap[2];
  for (int c = 0; c < 2; ++c) {
    in_cap[c] = cap_mask(mesh, caps[size_t(c)]);
    const std::string why = planar_cap(mesh, in_cap[c], out.cap[c]);
    if (!why.empty()) return why;
  }
  if (out.cap[0].outline[0].size() != out.cap[1].outline[0].size())
    return "the caps have different numbers of outline loops";
  out.periodic = out.cap[0].d.dot(out.cap[1].d) < -1 + 1e-9 &&
                 std::abs(out.cap[1].level(out.cap[0].origin)) < 1e-9 * mesh.bbox_diagonal;
  for (size_t t = 0; t < mesh.boundary_tris.size(); ++t)
    if (!in_cap[0][t] && !in_cap[1][t]) out.side_tris.push_back(Index(t));

  // Laplace's equation, P1 elements: Dirichlet on the cap nodes, natural (no flux) elsewhere.
  const size_t n = mesh.points.size();
  std::vector<double> fixed(n, -1.0);
  for (int c = 0; c < 2; ++c)
    for (size_t t = 0; t < in_cap[c].size(); ++t)
      if (in_cap[c][t])
        for (Index v : mesh.boundary_tris[t]) fixed[size_t(v)] = c;
  std::vector<Index> unknown(n, -1);
  Index nu = 0;
  for (const auto &tet : mesh.tets)
    for (Index v : tet)
      if (fixed[size_t(v)] < 0 && unknown[size_t(v)] < 0) unknown[size_t(v)] = nu++;
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(mesh.tets.size() * 16);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nu);
  std::vector<std::array<Vec3, 4>> grads(mesh.tets.size());
  std::vector<double> volume(mesh.tets.size());
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    volume[t] = tet_gradients(mesh, Index(t), grads[t]);
    const auto &tet = mesh.tets[t];
    for (int i = 0; i < 4; ++i) {
      const Index ui = unknown[size_t(tet[size_t(i)])];
      if (ui < 0) continue;
      for (int j = 0; j < 4; ++j) {
        const double k = volume[t] * grads[t][size_t(i)].dot(grads[t][size_t(j)]);
        const Index uj = unknown[size_t(tet[size_t(j)])];
        if (uj >= 0) trip.emplace_back(ui, uj, k);
        else rhs[ui] -= k * fixed[size_t(tet[size_t(j)])];
      }
    }
  }
  out.t = fixed;
  if (nu > 0) {
    Eigen::SparseMatrix<double> a(nu, nu);
    a.setFromTriplets(trip.begin(), trip.end());
    Eigen::VectorXd x;
    if (!cg_solve(a, rhs, nullptr, 1e-10, 0, x).empty()) return "the harmonic sweep coordinate did not converge";
    for (size_t v = 0; v < n; ++v)
      if (unknown[v] >= 0) out.t[v] = x[unknown[v]];
  }
  for (double &t : out.t) t = std::max(t, 0.0);  // nodes of no tet

  // Recovered node gradients: volume-weighted means of the tets' constant gradients, made
  // tangent to the side surface at its nodes (the streamlines of the exact field are).
  out.grad.assign(n, Vec3::Zero());
  std::vector<double> weight(n, 0.0);
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    Vec3 g = Vec3::Zero();
    for (int i = 0; i < 4; ++i) g += out.t[size_t(mesh.tets[t][size_t(i)])] * grads[t][size_t(i)];
    for (Index v : mesh.tets[t]) {
      out.grad[size_t(v)] += volume[t] * g;
      weight[size_t(v)] += volume[t];
    }
  }
  for (size_t v = 0; v < n; ++v) {
    if (weight[v] > 0) out.grad[v] /= weight[v];
    if (mesh.node_kind[v] == NodeKind::Surface && fixed[v] < 0)
      out.grad[v] -= out.grad[v].dot(mesh.node_normal[v]) * mesh.node_normal[v];
  }
  return "";
}

void flip_curved_sweep(CurvedSweep &sweep) {
  std::swap(sweep.cap[0], sweep.cap[1]);
  for (double &t : sweep.t) t = 1.0 - t;
  for (Vec3 &g : sweep.grad) g = -g;
}

StreamTracer::StreamTracer(const TetMesh &mesh, const CurvedSweep &sweep)
    : mesh_(mesh), sweep_(sweep), locator_(mesh, mesh.points), nodes_(mesh.points, mesh.mean_edge_length),
      side_(mesh, sweep.side_tris) {}

Vec3 StreamTracer::velocity(const Vec3 &x, double *t_here) const {
  const ParamLocation loc = locator_.locate(x);
  Vec3 g = Vec3::Zero();
  double t = 0;
  if (loc.tet >= 0) {
    for (int i = 0; i < 4; ++i) {
      const Index v = mesh_.tets[size_t(loc.tet)][size_t(i)];
      g += loc.bary[size_t(i)] * sweep_.grad[size_t(v)];
      t += loc.bary[size_t(i)] * sweep_.t[size_t(v)];
    }
  } else {
    const Index v = nodes_.nearest(x);
    if (v >= 0) {
      g = sweep_.grad[size_t(v)];
      t = sweep_.t[size_t(v)];
    }
  }
  if (t_here) *t_here = t;
  const double g2 = g.squaredNorm();
  return g2 > 0 ? Vec3(g / g2) : Vec3::Zero();
}

std::vector<Vec3> StreamTracer::trace(const Vec3 &start, int steps, int side) const {
  std::vector<Vec3> out{start};
  const double h = 1.0 / steps;
  Vec3 x = start;
  for (int k = 0; k < steps; ++k) {
    const Vec3 k1 = velocity(x, nullptr);
    const Vec3 k2 = velocity(x + 0.5 * h * k1, nullptr);
    const Vec3 k3 = velocity(x + 0.5 * h * k2, nullptr);
    const Vec3 k4 = velocity(x + h * k3, nullptr);
    if (k1.squaredNorm() == 0 || k4.squaredNorm() == 0) return {};  // a stagnation point
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    // Back onto the level t = (k + 1) h of the interpolated t (Newton along the gradient): the
    // recovered gradients are off where the tets around a node see different gradients (the
    // outer wall of a bend), and the error would add up over the steps.
    for (int it = 0; it < 3; ++it) {
      if (side == 1) x = side_.onto_surface(x);
      if (side == 2) x = side_.onto_curve(x);
      double t_here = 0;
      const Vec3 v = velocity(x, &t_here);
      if (sweep_.periodic) t_here += std::round((k + 1) * h - t_here);
      if (it == 2 || std::abs(t_here - (k + 1) * h) < 1e-9) break;
      x += ((k + 1) * h - t_here) * v;
    }
    out.push_back(x);
  }
  // The last point must be on cap 1: t there close to 1 and on its plane.
  double t_end = 0;
  velocity(x, &t_end);
  if (sweep_.periodic) t_end += std::round(1.0 - t_end);
  const double off_plane = std::abs(sweep_.cap[1].level(x));
  if (std::abs(t_end - 1.0) > 0.02 || off_plane > 0.05 * mesh_.bbox_diagonal) return {};
  out.back() = x - sweep_.cap[1].level(x) * sweep_.cap[1].d;
  return out;
}

}  // namespace hb
